//! atamp's robot stack measured beside its peers: each module writes one section's problems
//! with atamp's answers and figures (forward kinematics, inverse kinematics, collision verdicts)
//! for `bench/robot/peer.py` to run Pinocchio, TRAC-IK, PyBullet and coal on, or plans beside
//! the `rrt` crate in this process (arm planning). The `robot_peer` bench runs them all; its page
//! is `book/src/bench/robot.md`.

pub mod arm;
pub mod collision;
pub mod fetch;
pub mod fk;
pub mod ik;
pub mod plans;
pub mod stats;
