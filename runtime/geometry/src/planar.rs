//! The plane's implementation of [`Dimension`]: parry2d's shapes, queries and BVH.

use nalgebra::Vector2;
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::{self, ShapeCastOptions};
use parry2d_f64::shape::SharedShape;

use crate::convert::{from_parry_vector2, to_parry_point2, to_parry_pose2, to_parry_vector2};
use crate::dimension::{Dimension, Planar};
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

fn unsupported(query: &'static str) -> impl Fn(query::Unsupported) -> GeometryError {
    move |_| GeometryError::UnsupportedPair { query }
}

impl Dimension for Planar {
    type Vector = Vector2<f64>;
    type Pose = Pose2;
    type Shape = Shape2;
    type Collider = SharedShape;
    type Bounds = Aabb;
    type BroadPhase = Bvh;

    fn collider(shape: &Shape2) -> Result<SharedShape, GeometryError> {
        let mut parts = Vec::new();
        primitives(shape, &Pose2::identity(), &mut parts)?;
        match parts.as_slice() {
            [(pose, single)] if *pose == Pose2::identity() => Ok(single.clone()),
            _ => {
                Ok(SharedShape::compound(parts.iter().map(|(p, s)| (to_parry_pose2(p), s.clone())).collect()))
            }
        }
    }

    fn segment(a: &Vector2<f64>, b: &Vector2<f64>) -> SharedShape {
        SharedShape::segment(to_parry_vector2(a), to_parry_vector2(b))
    }

    fn identity() -> Pose2 {
        Pose2::identity()
    }

    fn translation(pose: &Pose2) -> Vector2<f64> {
        pose.translation.vector
    }

    fn translated(pose: &Pose2, offset: &Vector2<f64>) -> Pose2 {
        let mut moved = *pose;
        moved.translation.vector += offset;
        moved
    }

    fn scaled(v: &Vector2<f64>, factor: f64) -> Vector2<f64> {
        v * factor
    }

    fn point_distance(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
        (a - b).norm()
    }

    fn bounds(collider: &SharedShape, pose: &Pose2) -> Aabb {
        collider.compute_aabb(&to_parry_pose2(pose))
    }

    fn bounds_intersect(a: &Aabb, b: &Aabb) -> bool {
        a.intersects(b)
    }

    fn bounds_merged(a: &Aabb, b: &Aabb) -> Aabb {
        a.merged(b)
    }

    fn intersects(a: &SharedShape, pa: &Pose2, b: &SharedShape, pb: &Pose2) -> Result<bool, GeometryError> {
        query::intersection_test(&to_parry_pose2(pa), a.as_ref(), &to_parry_pose2(pb), b.as_ref())
            .map(|hit| hit.intersecting)
            .map_err(unsupported("intersection"))
    }

    fn distance(a: &SharedShape, pa: &Pose2, b: &SharedShape, pb: &Pose2) -> Result<f64, GeometryError> {
        query::distance(&to_parry_pose2(pa), a.as_ref(), &to_parry_pose2(pb), b.as_ref())
            .map(|d| d.distance)
            .map_err(unsupported("distance"))
    }

    fn time_of_impact(
        a: &SharedShape,
        pa: &Pose2,
        velocity: &Vector2<f64>,
        b: &SharedShape,
        pb: &Pose2,
        max_time: f64,
    ) -> Result<Option<f64>, GeometryError> {
        let options = ShapeCastOptions::with_max_time_of_impact(max_time);
        let hit = query::cast_shapes(
            &to_parry_pose2(pa),
            to_parry_vector2(velocity),
            a.as_ref(),
            &to_parry_pose2(pb),
            parry2d_f64::math::Vector::ZERO,
            b.as_ref(),
            options,
        )
        .map_err(unsupported("shape cast"))?;
        Ok(hit.map(|h| h.time_of_impact))
    }

    fn contains_point(collider: &SharedShape, pose: &Pose2, point: &Vector2<f64>) -> bool {
        collider.contains_point(&to_parry_pose2(pose), to_parry_vector2(point))
    }

    fn bounding_sphere(collider: &SharedShape, pose: &Pose2) -> (Vector2<f64>, f64) {
        let sphere = collider.compute_bounding_sphere(&to_parry_pose2(pose));
        (from_parry_vector2(sphere.center), sphere.radius)
    }

    fn bounds_corners(bounds: &Aabb) -> (Vector2<f64>, Vector2<f64>) {
        (from_parry_vector2(bounds.mins), from_parry_vector2(bounds.maxs))
    }

    fn broad_phase(bounds: &[Aabb]) -> Bvh {
        Bvh::from_leaves(BvhBuildStrategy::Binned, bounds)
    }

    fn broad_phase_query(broad_phase: &Bvh, bounds: &Aabb) -> Vec<usize> {
        let mut leaves: Vec<usize> = broad_phase.intersect_aabb(bounds).map(|leaf| leaf as usize).collect();
        leaves.sort_unstable();
        leaves
    }
}
