//! The body of [`Dimension`](crate::Dimension) shared by [`Planar`](crate::Planar) and
//! [`Spatial`](crate::Spatial), written once as a macro: parry2d and parry3d are separate crates
//! whose types share names but not a trait, so no generic code can span them, while the calls are
//! the same text in both.

/// Implements [`Dimension`](crate::Dimension) for `$dimension` on the parry crate `$parry`.
///
/// The caller supplies what differs per dimension: its nalgebra vector, pose and shape types, its
/// conversions into and out of parry (from [`convert`](crate::convert)), and `$primitives`, which
/// flattens a shape into parry primitives placed in the shape's frame with the signature
/// `fn(&$shape, &$pose, &mut Vec<($pose, SharedShape)>) -> Result<(), GeometryError>`.
macro_rules! impl_dimension {
    (
        dimension: $dimension:ty,
        parry: $parry:ident,
        vector: $vector:ty,
        pose: $pose:ty,
        shape: $shape:ty,
        primitives: $primitives:path,
        to_parry_pose: $to_parry_pose:path,
        to_parry_vector: $to_parry_vector:path,
        from_parry_vector: $from_parry_vector:path $(,)?
    ) => {
        impl $crate::dimension::Dimension for $dimension {
            type Vector = $vector;
            type Pose = $pose;
            type Shape = $shape;
            type Collider = $parry::shape::SharedShape;
            type Bounds = $parry::bounding_volume::Aabb;
            type BroadPhase = $parry::partitioning::Bvh;

            fn collider(shape: &$shape) -> Result<Self::Collider, $crate::error::GeometryError> {
                let mut parts = Vec::new();
                $primitives(shape, &<$pose>::identity(), &mut parts)?;
                match parts.as_slice() {
                    // A lone primitive at the origin needs no compound around it.
                    [(pose, single)] if *pose == <$pose>::identity() => Ok(single.clone()),
                    _ => Ok($parry::shape::SharedShape::compound(
                        parts.iter().map(|(pose, part)| ($to_parry_pose(pose), part.clone())).collect(),
                    )),
                }
            }

            fn segment(a: &$vector, b: &$vector) -> Self::Collider {
                $parry::shape::SharedShape::segment($to_parry_vector(a), $to_parry_vector(b))
            }

            fn identity() -> $pose {
                <$pose>::identity()
            }

            fn translation(pose: &$pose) -> $vector {
                pose.translation.vector
            }

            fn translated(pose: &$pose, offset: &$vector) -> $pose {
                let mut moved = *pose;
                moved.translation.vector += offset;
                moved
            }

            fn scaled(v: &$vector, factor: f64) -> $vector {
                v * factor
            }

            fn point_distance(a: &$vector, b: &$vector) -> f64 {
                (a - b).norm()
            }

            fn bounds(collider: &Self::Collider, pose: &$pose) -> Self::Bounds {
                collider.compute_aabb(&$to_parry_pose(pose))
            }

            fn bounds_intersect(a: &Self::Bounds, b: &Self::Bounds) -> bool {
                $parry::bounding_volume::BoundingVolume::intersects(a, b)
            }

            fn bounds_merged(a: &Self::Bounds, b: &Self::Bounds) -> Self::Bounds {
                $parry::bounding_volume::BoundingVolume::merged(a, b)
            }

            fn bounds_loosened(bounds: &Self::Bounds, margin: f64) -> Self::Bounds {
                $parry::bounding_volume::BoundingVolume::loosened(bounds, margin)
            }

            fn intersects(
                a: &Self::Collider,
                pose_a: &$pose,
                b: &Self::Collider,
                pose_b: &$pose,
            ) -> Result<bool, $crate::error::GeometryError> {
                $parry::query::intersection_test(
                    &$to_parry_pose(pose_a),
                    a.as_ref(),
                    &$to_parry_pose(pose_b),
                    b.as_ref(),
                )
                .map(|hit| hit.intersecting)
                .map_err(|_| $crate::error::GeometryError::UnsupportedPair { query: "intersection" })
            }

            fn distance(
                a: &Self::Collider,
                pose_a: &$pose,
                b: &Self::Collider,
                pose_b: &$pose,
            ) -> Result<f64, $crate::error::GeometryError> {
                $parry::query::distance(
                    &$to_parry_pose(pose_a),
                    a.as_ref(),
                    &$to_parry_pose(pose_b),
                    b.as_ref(),
                )
                .map(|found| found.distance)
                .map_err(|_| $crate::error::GeometryError::UnsupportedPair { query: "distance" })
            }

            fn time_of_impact(
                a: &Self::Collider,
                pose_a: &$pose,
                velocity: &$vector,
                b: &Self::Collider,
                pose_b: &$pose,
                max_time: f64,
            ) -> Result<Option<f64>, $crate::error::GeometryError> {
                let options = $parry::query::ShapeCastOptions::with_max_time_of_impact(max_time);
                // `b` stands still: parry casts both shapes, so it gets a zero velocity.
                let hit = $parry::query::cast_shapes(
                    &$to_parry_pose(pose_a),
                    $to_parry_vector(velocity),
                    a.as_ref(),
                    &$to_parry_pose(pose_b),
                    $parry::math::Vector::ZERO,
                    b.as_ref(),
                    options,
                )
                .map_err(|_| $crate::error::GeometryError::UnsupportedPair { query: "shape cast" })?;
                Ok(hit.map(|h| h.time_of_impact))
            }

            fn contains_point(collider: &Self::Collider, pose: &$pose, point: &$vector) -> bool {
                collider.contains_point(&$to_parry_pose(pose), $to_parry_vector(point))
            }

            fn bounding_sphere(collider: &Self::Collider, pose: &$pose) -> ($vector, f64) {
                let sphere = collider.compute_bounding_sphere(&$to_parry_pose(pose));
                ($from_parry_vector(sphere.center), sphere.radius)
            }

            fn bounds_corners(bounds: &Self::Bounds) -> ($vector, $vector) {
                ($from_parry_vector(bounds.mins), $from_parry_vector(bounds.maxs))
            }

            fn broad_phase(bounds: &[Self::Bounds]) -> Self::BroadPhase {
                $parry::partitioning::Bvh::from_leaves($parry::partitioning::BvhBuildStrategy::Binned, bounds)
            }

            fn broad_phase_query(broad_phase: &Self::BroadPhase, bounds: &Self::Bounds) -> Vec<usize> {
                let mut leaves: Vec<usize> =
                    broad_phase.intersect_aabb(bounds).map(|leaf| leaf as usize).collect();
                // The trait promises ascending leaves; the BVH yields them in tree order.
                leaves.sort_unstable();
                leaves
            }
        }
    };
}

pub(crate) use impl_dimension;
