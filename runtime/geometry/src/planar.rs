//! The plane's implementation of [`Dimension`](crate::Dimension) on parry2d: here only how each
//! shape becomes parry primitives; the queries, the same text in space, come from `dimension_impl`.

use nalgebra::Vector2;
use parry2d_f64::shape::SharedShape;

use crate::convert::{from_parry_vector2, to_parry_point2, to_parry_pose2, to_parry_vector2};
use crate::dimension::Planar;
use crate::dimension_impl::impl_dimension;
use crate::error::GeometryError;
use crate::pose::Pose2;
use crate::shape::Shape2;

/// Flattens a shape into parry primitives placed in the shape's frame; parry's compounds do not
/// nest, so nested compounds become one list.
fn primitives(shape: &Shape2, at: &Pose2, out: &mut Vec<(Pose2, SharedShape)>) -> Result<(), GeometryError> {
    let invalid = |reason: &str| GeometryError::InvalidShape { reason: reason.to_string() };
    match shape {
        Shape2::Disk { radius } if *radius > 0.0 => out.push((*at, SharedShape::ball(*radius))),
        Shape2::Box { half_extents } if half_extents.min() > 0.0 => {
            out.push((*at, SharedShape::cuboid(half_extents.x, half_extents.y)))
        }
        Shape2::Capsule { half_length, radius } if *radius > 0.0 && *half_length >= 0.0 => {
            out.push((*at, SharedShape::capsule_x(*half_length, *radius)))
        }
        Shape2::ConvexHull { points } => {
            let points: Vec<_> = points.iter().map(to_parry_point2).collect();
            let hull = SharedShape::convex_hull(&points).ok_or_else(|| invalid("degenerate convex hull"))?;
            out.push((*at, hull));
        }
        Shape2::Compound { parts } if !parts.is_empty() => {
            for (pose, part) in parts {
                primitives(part, &(at * pose), out)?;
            }
        }
        Shape2::Compound { .. } => return Err(invalid("empty compound")),
        _ => return Err(invalid("non-positive size")),
    }
    Ok(())
}

impl_dimension! {
    dimension: Planar,
    parry: parry2d_f64,
    vector: Vector2<f64>,
    pose: Pose2,
    shape: Shape2,
    primitives: primitives,
    to_parry_pose: to_parry_pose2,
    to_parry_vector: to_parry_vector2,
    from_parry_vector: from_parry_vector2,
}
