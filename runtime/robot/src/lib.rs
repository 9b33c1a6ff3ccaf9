//! Robots from URDF: kinematic trees read without ROS, forward kinematics of any chain,
//! damped-least-squares inverse kinematics within joint limits, and link collision shapes placed
//! by forward kinematics. The math is nalgebra's; shapes are atamp-geometry's.

pub mod chain;
pub mod error;
pub mod ik;
pub mod load;
pub mod model;
pub mod placed;
pub mod self_collision;
pub mod spheres;

pub use chain::Chain;
pub use error::RobotError;
pub use ik::{solve_ik, IkOptions, IkTarget};
pub use load::{load_urdf, parse_urdf, PackageMap};
pub use model::{Joint, JointKind, Link, RobotModel};
pub use placed::LinkShapes;
pub use self_collision::{Contact, SelfCollision};
pub use spheres::{covering_spheres, Sphere};
