//! Poses in the plane (x, y, yaw) and in space, as nalgebra isometries.

use nalgebra::{Isometry2, Isometry3, Translation3, UnitQuaternion, Vector2};

/// A planar pose: translation and rotation by a yaw angle.
pub type Pose2 = Isometry2<f64>;
/// A spatial pose: translation and unit-quaternion rotation.
pub type Pose3 = Isometry3<f64>;

/// The planar pose at (`x`, `y`) rotated by `yaw` radians.
pub fn pose2(x: f64, y: f64, yaw: f64) -> Pose2 {
    Isometry2::new(Vector2::new(x, y), yaw)
}

/// The spatial pose at (`x`, `y`, `z`) with roll, pitch and yaw (URDF's fixed-axis convention).
pub fn pose3(x: f64, y: f64, z: f64, roll: f64, pitch: f64, yaw: f64) -> Pose3 {
    Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(roll, pitch, yaw))
}

/// The yaw of a planar pose, in (-π, π].
pub fn yaw_of(pose: &Pose2) -> f64 {
    pose.rotation.angle()
}
