//! Space's implementation of [`Dimension`](crate::Dimension) on parry3d: here only how each shape
//! becomes parry primitives; the queries, the same text in the plane, come from `dimension_impl`.

use nalgebra::Vector3;
use parry3d_f64::shape::SharedShape;

use crate::convert::{from_parry_vector3, to_parry_point3, to_parry_pose3, to_parry_vector3};
use crate::dimension::Spatial;
use crate::dimension_impl::impl_dimension;
use crate::error::GeometryError;
use crate::pose::Pose3;
use crate::shape::Shape3;

/// Flattens a shape into parry primitives placed in the shape's frame; parry's compounds do not
/// nest, so nested compounds become one list.
fn primitives(shape: &Shape3, at: &Pose3, out: &mut Vec<(Pose3, SharedShape)>) -> Result<(), GeometryError> {
    let invalid = |reason: &str| GeometryError::InvalidShape { reason: reason.to_string() };
    match shape {
        Shape3::Sphere { radius } if *radius > 0.0 => out.push((*at, SharedShape::ball(*radius))),
        Shape3::Box { half_extents } if half_extents.min() > 0.0 => {
            out.push((*at, SharedShape::cuboid(half_extents.x, half_extents.y, half_extents.z)))
        }
        // parry's cylinders and capsules stand along y; ours along z, as URDF's do.
        Shape3::Cylinder { half_height, radius } if *radius > 0.0 && *half_height > 0.0 => {
            out.push((at * y_up_to_z_up(), SharedShape::cylinder(*half_height, *radius)))
        }
        Shape3::Capsule { half_length, radius } if *radius > 0.0 && *half_length >= 0.0 => {
            out.push((*at, SharedShape::capsule_z(*half_length, *radius)))
        }
        Shape3::ConvexHull { points } => {
            let points: Vec<_> = points.iter().map(to_parry_point3).collect();
            let hull = SharedShape::convex_hull(&points).ok_or_else(|| invalid("degenerate convex hull"))?;
            out.push((*at, hull));
        }
        Shape3::Compound { parts } if !parts.is_empty() => {
            for (pose, part) in parts {
                primitives(part, &(at * pose), out)?;
            }
        }
        Shape3::Compound { .. } => return Err(invalid("empty compound")),
        _ => return Err(invalid("non-positive size")),
    }
    Ok(())
}

/// The rotation taking parry's y axis onto z: a quarter turn about x.
fn y_up_to_z_up() -> Pose3 {
    Pose3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2)
}

impl_dimension! {
    dimension: Spatial,
    parry: parry3d_f64,
    vector: Vector3<f64>,
    pose: Pose3,
    shape: Shape3,
    primitives: primitives,
    to_parry_pose: to_parry_pose3,
    to_parry_vector: to_parry_vector3,
    from_parry_vector: from_parry_vector3,
}
