//! Space's implementation of [`Dimension`]: parry3d's shapes, queries and BVH.

use nalgebra::Vector3;
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry3d_f64::query::{self, ShapeCastOptions};
use parry3d_f64::shape::SharedShape;

use crate::convert::{from_parry_vector3, to_parry_point3, to_parry_pose3, to_parry_vector3};
use crate::dimension::{Dimension, Spatial};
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

fn unsupported(query: &'static str) -> impl Fn(query::Unsupported) -> GeometryError {
    move |_| GeometryError::UnsupportedPair { query }
}

impl Dimension for Spatial {
    type Vector = Vector3<f64>;
    type Pose = Pose3;
    type Shape = Shape3;
    type Collider = SharedShape;
    type Bounds = Aabb;
    type BroadPhase = Bvh;

    fn collider(shape: &Shape3) -> Result<SharedShape, GeometryError> {
        let mut parts = Vec::new();
        primitives(shape, &Pose3::identity(), &mut parts)?;
        match parts.as_slice() {
            [(pose, single)] if *pose == Pose3::identity() => Ok(single.clone()),
            _ => {
                Ok(SharedShape::compound(parts.iter().map(|(p, s)| (to_parry_pose3(p), s.clone())).collect()))
            }
        }
    }

    fn segment(a: &Vector3<f64>, b: &Vector3<f64>) -> SharedShape {
        SharedShape::segment(to_parry_vector3(a), to_parry_vector3(b))
    }

    fn identity() -> Pose3 {
        Pose3::identity()
    }

    fn translation(pose: &Pose3) -> Vector3<f64> {
        pose.translation.vector
    }

    fn translated(pose: &Pose3, offset: &Vector3<f64>) -> Pose3 {
        let mut moved = *pose;
        moved.translation.vector += offset;
        moved
    }

    fn scaled(v: &Vector3<f64>, factor: f64) -> Vector3<f64> {
        v * factor
    }

    fn point_distance(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
        (a - b).norm()
    }

    fn bounds(collider: &SharedShape, pose: &Pose3) -> Aabb {
        collider.compute_aabb(&to_parry_pose3(pose))
    }

    fn bounds_intersect(a: &Aabb, b: &Aabb) -> bool {
        a.intersects(b)
    }

    fn bounds_merged(a: &Aabb, b: &Aabb) -> Aabb {
        a.merged(b)
    }

    fn intersects(a: &SharedShape, pa: &Pose3, b: &SharedShape, pb: &Pose3) -> Result<bool, GeometryError> {
        query::intersection_test(&to_parry_pose3(pa), a.as_ref(), &to_parry_pose3(pb), b.as_ref())
            .map(|hit| hit.intersecting)
            .map_err(unsupported("intersection"))
    }

    fn distance(a: &SharedShape, pa: &Pose3, b: &SharedShape, pb: &Pose3) -> Result<f64, GeometryError> {
        query::distance(&to_parry_pose3(pa), a.as_ref(), &to_parry_pose3(pb), b.as_ref())
            .map(|d| d.distance)
            .map_err(unsupported("distance"))
    }

    fn time_of_impact(
        a: &SharedShape,
        pa: &Pose3,
        velocity: &Vector3<f64>,
        b: &SharedShape,
        pb: &Pose3,
        max_time: f64,
    ) -> Result<Option<f64>, GeometryError> {
        let options = ShapeCastOptions::with_max_time_of_impact(max_time);
        let hit = query::cast_shapes(
            &to_parry_pose3(pa),
            to_parry_vector3(velocity),
            a.as_ref(),
            &to_parry_pose3(pb),
            parry3d_f64::math::Vector::ZERO,
            b.as_ref(),
            options,
        )
        .map_err(unsupported("shape cast"))?;
        Ok(hit.map(|h| h.time_of_impact))
    }

    fn contains_point(collider: &SharedShape, pose: &Pose3, point: &Vector3<f64>) -> bool {
        collider.contains_point(&to_parry_pose3(pose), to_parry_vector3(point))
    }

    fn bounding_sphere(collider: &SharedShape, pose: &Pose3) -> (Vector3<f64>, f64) {
        let sphere = collider.compute_bounding_sphere(&to_parry_pose3(pose));
        (from_parry_vector3(sphere.center), sphere.radius)
    }

    fn bounds_corners(bounds: &Aabb) -> (Vector3<f64>, Vector3<f64>) {
        (from_parry_vector3(bounds.mins), from_parry_vector3(bounds.maxs))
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
