//! The dimension a world lives in: the trait that lets one [`World`](crate::World) and one set of
//! queries serve the plane and space. Each implementation ([`Planar`], [`Spatial`]) is the only
//! code that calls parry's queries for its dimension.

use std::fmt::Debug;

use crate::error::GeometryError;

/// The plane: [`Shape2`](crate::Shape2) bodies at [`Pose2`](crate::Pose2) poses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Planar;

/// Space: [`Shape3`](crate::Shape3) bodies at [`Pose3`](crate::Pose3) poses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Spatial;

/// What a world needs of its dimension: shapes compiled for parry, their bounds, the pairwise
/// queries, and a broad phase over bounds.
pub trait Dimension: Copy + Debug + 'static {
    /// A displacement.
    type Vector: Copy + Debug + PartialEq;
    /// A rigid placement.
    type Pose: Copy + Debug + PartialEq;
    /// A shape as the caller describes it.
    type Shape: Clone + Debug + PartialEq;
    /// A shape compiled for the collision library, cheap to clone.
    type Collider: Clone;
    /// An axis-aligned bounding box in world coordinates.
    type Bounds: Copy + Debug;
    /// A bounding-volume hierarchy over bodies' bounds.
    type BroadPhase;

    /// Compiles a shape once, so queries do not rebuild it.
    fn collider(shape: &Self::Shape) -> Result<Self::Collider, GeometryError>;
    /// A straight segment from `a` to `b`, as a collider placed at the identity.
    fn segment(a: &Self::Vector, b: &Self::Vector) -> Self::Collider;
    /// The identity pose.
    fn identity() -> Self::Pose;
    /// The translation of a pose.
    fn translation(pose: &Self::Pose) -> Self::Vector;
    /// The pose moved by `offset` in world coordinates.
    fn translated(pose: &Self::Pose, offset: &Self::Vector) -> Self::Pose;
    /// `v` times `factor`.
    fn scaled(v: &Self::Vector, factor: f64) -> Self::Vector;
    /// Euclidean distance between two points.
    fn point_distance(a: &Self::Vector, b: &Self::Vector) -> f64;

    /// The world-space bounds of a collider at a pose.
    fn bounds(collider: &Self::Collider, pose: &Self::Pose) -> Self::Bounds;
    /// Whether two bounds overlap.
    fn bounds_intersect(a: &Self::Bounds, b: &Self::Bounds) -> bool;
    /// The smallest bounds holding both.
    fn bounds_merged(a: &Self::Bounds, b: &Self::Bounds) -> Self::Bounds;
    /// The bounds grown by `margin` on every side.
    fn bounds_loosened(bounds: &Self::Bounds, margin: f64) -> Self::Bounds;
    /// Whether two placed colliders overlap (touching counts).
    fn intersects(
        a: &Self::Collider,
        pose_a: &Self::Pose,
        b: &Self::Collider,
        pose_b: &Self::Pose,
    ) -> Result<bool, GeometryError>;
    /// The distance between two placed colliders; 0 when they overlap.
    fn distance(
        a: &Self::Collider,
        pose_a: &Self::Pose,
        b: &Self::Collider,
        pose_b: &Self::Pose,
    ) -> Result<f64, GeometryError>;
    /// The time at which `a`, translating with `velocity`, first touches the still `b`, if within
    /// `max_time`; 0 when they already overlap.
    fn time_of_impact(
        a: &Self::Collider,
        pose_a: &Self::Pose,
        velocity: &Self::Vector,
        b: &Self::Collider,
        pose_b: &Self::Pose,
        max_time: f64,
    ) -> Result<Option<f64>, GeometryError>;
    /// Whether a point lies in a placed collider.
    fn contains_point(collider: &Self::Collider, pose: &Self::Pose, point: &Self::Vector) -> bool;
    /// The centre and radius of a sphere (disk) holding the placed collider.
    fn bounding_sphere(collider: &Self::Collider, pose: &Self::Pose) -> (Self::Vector, f64);
    /// The corners `(mins, maxs)` of bounds.
    fn bounds_corners(bounds: &Self::Bounds) -> (Self::Vector, Self::Vector);

    /// A broad phase over the given bounds; leaf `i` is the `i`-th bounds.
    fn broad_phase(bounds: &[Self::Bounds]) -> Self::BroadPhase;
    /// The leaves whose bounds overlap `bounds`, in ascending order.
    fn broad_phase_query(broad_phase: &Self::BroadPhase, bounds: &Self::Bounds) -> Vec<usize>;
}
