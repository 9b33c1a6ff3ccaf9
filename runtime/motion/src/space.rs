//! What a planner needs of a configuration space: sampling, a metric, interpolation, validity,
//! and how finely to check an edge.

use atamp_geometry::BodyId;
use rand_chacha::ChaCha8Rng;

use crate::error::MotionError;

/// A configuration: one value per degree of freedom.
pub type Conf = Vec<f64>;

/// A configuration space with its validity checker.
pub trait ConfigurationSpace {
    /// The number of coordinates.
    fn dimension(&self) -> usize;
    /// A configuration drawn uniformly from the space.
    fn sample(&self, rng: &mut ChaCha8Rng) -> Conf;
    /// The metric the planner's step size and path lengths are measured in.
    fn distance(&self, a: &[f64], b: &[f64]) -> f64;
    /// The configuration a fraction `t` ∈ [0, 1] of the way from `a` to `b`, along the shortest
    /// way (angles of continuous coordinates wrap).
    fn interpolate(&self, a: &[f64], b: &[f64], t: f64) -> Conf;
    /// Whether the robot at `q` touches no obstacle. Each call is one collision check.
    fn is_valid(&self, q: &[f64]) -> Result<bool, MotionError>;
    /// The number of equal steps to check along the edge from `a` to `b` so that no point of the
    /// robot moves more than the space's resolution between two checked configurations.
    fn edge_steps(&self, a: &[f64], b: &[f64]) -> usize;
    /// The movable bodies the robot at `q` overlaps (for motions that ignore them).
    fn movable_collisions(&self, q: &[f64]) -> Result<Vec<BodyId>, MotionError>;
    /// The number of collision checks made so far.
    fn collision_checks(&self) -> u64;
    /// Whether the whole edge from `a` to `b` is valid, `a` excluded (it is known valid). By
    /// default checked in [`edge_steps`](Self::edge_steps) equal steps; a space that can measure
    /// clearance may check it exactly instead.
    fn edge_free(&self, a: &[f64], b: &[f64]) -> Result<bool, MotionError> {
        stepped_edge_is_valid(self, a, b)
    }
}

/// Whether the whole edge from `a` to `b` is valid, `a` excluded (it is known valid), as the
/// space checks edges.
pub fn edge_is_valid<S: ConfigurationSpace + ?Sized>(
    space: &S,
    a: &[f64],
    b: &[f64],
) -> Result<bool, MotionError> {
    space.edge_free(a, b)
}

/// Whether the edge is valid at [`ConfigurationSpace::edge_steps`] equal steps: no point of the
/// robot moves more than the space's resolution between two checked configurations.
pub fn stepped_edge_is_valid<S: ConfigurationSpace + ?Sized>(
    space: &S,
    a: &[f64],
    b: &[f64],
) -> Result<bool, MotionError> {
    let steps = space.edge_steps(a, b).max(1);
    // Checking the far end first rejects most invalid edges with one check.
    if !space.is_valid(b)? {
        return Ok(false);
    }
    for k in 1..steps {
        if !space.is_valid(&space.interpolate(a, b, k as f64 / steps as f64))? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// The signed shortest angular difference `to - from`, in (-π, π].
pub fn angle_difference(from: f64, to: f64) -> f64 {
    let d = (to - from).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

/// An angle in [-π, π).
pub fn wrap_angle(angle: f64) -> f64 {
    (angle + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}
