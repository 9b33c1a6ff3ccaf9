//! The one boundary between the project's math (nalgebra) and parry's (glam, through glamx):
//! every conversion of a vector, point or pose into parry and back lives here, so no other file
//! has to know which library a type belongs to.

use nalgebra::{Point2, Point3, Quaternion, UnitQuaternion, Vector2, Vector3};
use parry2d_f64::math as p2;
use parry3d_f64::math as p3;

use crate::pose::{Pose2, Pose3};

/// A planar vector for parry.
pub fn to_parry_vector2(v: &Vector2<f64>) -> p2::Vector {
    p2::Vector::new(v.x, v.y)
}

/// A planar point for parry (parry ≥ 0.26 has no separate point type).
pub fn to_parry_point2(p: &Point2<f64>) -> p2::Vector {
    p2::Vector::new(p.x, p.y)
}

/// A planar pose for parry. The rotation's unit complex number carries over as it is: going
/// through its angle would cost an atan2 and a sincos on every collision check.
pub fn to_parry_pose2(pose: &Pose2) -> p2::Pose {
    let rotation = p2::Rot2::from_cos_sin_unchecked(pose.rotation.re, pose.rotation.im);
    p2::Pose::from_parts(p2::Vector::new(pose.translation.x, pose.translation.y), rotation)
}

/// A planar vector from parry.
pub fn from_parry_vector2(v: p2::Vector) -> Vector2<f64> {
    Vector2::new(v.x, v.y)
}

/// A spatial vector for parry.
pub fn to_parry_vector3(v: &Vector3<f64>) -> p3::Vector {
    p3::Vector::new(v.x, v.y, v.z)
}

/// A spatial point for parry.
pub fn to_parry_point3(p: &Point3<f64>) -> p3::Vector {
    p3::Vector::new(p.x, p.y, p.z)
}

/// A spatial pose for parry.
pub fn to_parry_pose3(pose: &Pose3) -> p3::Pose {
    let q = pose.rotation.quaternion();
    let t = &pose.translation;
    p3::Pose::from_parts(p3::Vector::new(t.x, t.y, t.z), p3::Rotation::from_xyzw(q.i, q.j, q.k, q.w))
}

/// A spatial vector from parry.
pub fn from_parry_vector3(v: p3::Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// A spatial pose from parry.
pub fn from_parry_pose3(pose: &p3::Pose) -> Pose3 {
    let r = pose.rotation;
    let t = pose.translation;
    Pose3::from_parts(
        nalgebra::Translation3::new(t.x, t.y, t.z),
        UnitQuaternion::from_quaternion(Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}
