//! The stdlib's builtins as Rust functions, registered by the names `stdlib/std/*.atamp` declares
//! (`std/distance`, `std/blocks-route`, …). The `.atamp` files are the one source of the
//! signatures; this crate is the one source of the implementations, and a test checks that the
//! two name the same builtins.
//!
//! Every builtin is about shapes, poses, bodies, regions and robots of a [`Scene`]; none knows
//! a domain.

pub mod builtins;
pub mod context;
pub mod error;
pub mod memo;
pub mod registry;
pub mod scene;
pub mod value;

pub use context::Context;
pub use error::BuiltinError;
pub use memo::{Answer, CallKey, Memo};
pub use registry::{call, find, registry, Builtin};
pub use scene::{Scene, SceneRobot, Settings};
pub use value::{Carried, Handling, Motion, MotionKind, PendingArmPath, Region, Value};
