//! Shapes, poses, bodies and collision queries in 2-D and 3-D: the continuous half of refinement
//! TAMP asks this crate whether a placement is free, which bodies a swept robot hits, and how far
//! apart two bodies are.
//!
//! The crate's math is nalgebra; the collision queries run on parry, which speaks glam. The two
//! meet only in [`convert`]. Every query is about shapes, poses and bodies: none knows a domain.

pub mod convert;
pub mod crossings;
pub mod dimension;
mod dimension_impl;
pub mod error;
pub mod placement;
pub mod planar;
pub mod pose;
pub mod region;
pub mod route;
pub mod shape;
pub mod spatial;
pub mod sweep;
pub mod world;

pub use dimension::{Dimension, Planar, Spatial};
pub use error::GeometryError;
pub use pose::{pose2, pose3, yaw_of, Pose2, Pose3};

pub use region::{Region2, Region3};
pub use shape::{Shape2, Shape3};
pub use world::{Body, BodyId, Mobility, Probe, World, World2, World3};
