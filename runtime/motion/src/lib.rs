//! Sampling-based motion planning for atamp: RRT-Connect (Kuffner & LaValle 2000) with seeded
//! randomness, goal bias, step size, time and iteration limits, and path shortcutting, over
//! configuration spaces for a rigid body in SE(2) and for a kinematic chain in joint space.
//!
//! Edges are checked by stepping so that no point of the robot moves more than the space's
//! resolution between two checked configurations (see [`space::ConfigurationSpace::edge_steps`]).
//! A "motion ignoring movable bodies" plans against the fixed bodies only and reports the movable
//! bodies the path passes through: the obstruction behind a NAMO or cabinet failure.

pub mod error;
pub mod joint_space;
pub mod obstacles;
pub mod path;
pub mod rrt_connect;
pub mod scenes;
pub mod se2;
pub mod shortcut;
pub mod space;
pub mod timing;

pub use error::MotionError;
pub use joint_space::JointSpace;
pub use obstacles::Obstacles;
pub use path::{discretise, path_length, Path};
pub use rrt_connect::{plan, plan_ignoring_movable, Failure, Outcome, PlannerOptions, Solution, Statistics};
pub use se2::Se2Space;
pub use space::ConfigurationSpace;
pub use timing::{time_path, Limits, TimedPoint, TimingError};
