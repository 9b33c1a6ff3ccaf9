//! Inverse kinematics by damped least squares (Wampler 1986; Buss 2004): steps
//! Δq = Jᵀ(JJᵀ + λ²I)⁻¹e that stay bounded near singularities, clamped to joint limits, with
//! seeded random restarts when a descent stalls in a local minimum or against a limit.

use atamp_geometry::Pose3;
use nalgebra::{Matrix6xX, SMatrix, SVector, UnitQuaternion, Vector3, Vector6};
use rand::RngExt;

use crate::chain::Chain;
use crate::error::RobotError;
use crate::model::RobotModel;

/// Where the tip should be: a position, and optionally an orientation, in the chain's base frame.
#[derive(Clone, Debug, PartialEq)]
pub struct IkTarget {
    /// The tip's position.
    pub position: Vector3<f64>,
    /// The tip's orientation; `None` for position-only reaching.
    pub orientation: Option<UnitQuaternion<f64>>,
}

impl IkTarget {
    /// A target pose, position and orientation.
    pub fn pose(pose: &Pose3) -> IkTarget {
        IkTarget { position: pose.translation.vector, orientation: Some(pose.rotation) }
    }
}

/// The solver's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct IkOptions {
    /// Damping λ: larger is steadier near singularities, slower elsewhere.
    pub damping: f64,
    /// Iterations per start.
    pub max_iterations: usize,
    /// Random restarts after the first start.
    pub restarts: usize,
    /// Position tolerance (m).
    pub position_tolerance: f64,
    /// Orientation tolerance (rad).
    pub orientation_tolerance: f64,
    /// The largest joint step per iteration (rad or m): keeps the linearisation honest.
    pub max_step: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            damping: 0.05,
            max_iterations: 150,
            restarts: 30,
            position_tolerance: 1e-4,
            orientation_tolerance: 1e-3,
            max_step: 0.3,
        }
    }
}

/// Puts each coordinate within its limits, and continuous ones in (-π, π].
fn project(q: &mut [f64], limits: &[Option<(f64, f64)>]) {
    for (value, limit) in q.iter_mut().zip(limits) {
        *value = match limit {
            Some((lower, upper)) => value.clamp(*lower, *upper),
            None => {
                let wrapped =
                    (*value + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
                if wrapped <= -std::f64::consts::PI {
                    wrapped + std::f64::consts::TAU
                } else {
                    wrapped
                }
            }
        };
    }
}

/// A configuration drawn uniformly within the limits (continuous joints over a full turn).
pub fn random_configuration(limits: &[Option<(f64, f64)>], rng: &mut impl rand::Rng) -> Vec<f64> {
    limits
        .iter()
        .map(|limit| match limit {
            Some((lower, upper)) if upper > lower => rng.random_range(*lower..=*upper),
            Some((lower, _)) => *lower,
            None => rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
        })
        .collect()
}

/// The error from the tip's pose to the target, in the base frame: linear, and angular when the
/// target has an orientation.
fn error(tip: &Pose3, target: &IkTarget) -> (Vector3<f64>, Option<Vector3<f64>>) {
    let linear = target.position - tip.translation.vector;
    let angular = target.orientation.map(|orientation| (orientation * tip.rotation.inverse()).scaled_axis());
    (linear, angular)
}

/// The damped least-squares step Jᵀ(JJᵀ + λ²I)⁻¹e for the Jacobian's first `R` rows and an
/// `R`-row error, in fixed-size arithmetic (JJᵀ is R × R whatever the chain's length); `None`
/// where JJᵀ + λ²I is not positive definite (λ = 0 at a singularity).
fn damped_step<const R: usize>(
    jacobian: &Matrix6xX<f64>,
    e: &SVector<f64, R>,
    damping: f64,
) -> Option<Vec<f64>> {
    let rows = |column: usize| -> SVector<f64, R> { jacobian.fixed_view::<R, 1>(0, column).into_owned() };
    let mut damped = SMatrix::<f64, R, R>::identity() * damping.powi(2);
    for column in 0..jacobian.ncols() {
        let j = rows(column);
        damped += j * j.transpose();
    }
    let solved = damped.cholesky()?.solve(e);
    Some((0..jacobian.ncols()).map(|column| rows(column).dot(&solved)).collect())
}

/// A configuration within limits that puts the chain's tip at `target`, starting from `initial`
/// and then from random configurations; `None` when no start converges.
pub fn solve_ik(
    model: &RobotModel,
    chain: &Chain,
    target: &IkTarget,
    initial: &[f64],
    options: &IkOptions,
    rng: &mut impl rand::Rng,
) -> Result<Option<Vec<f64>>, RobotError> {
    let limits = chain.limits(model);
    let mut start = initial.to_vec();
    for attempt in 0..=options.restarts {
        if attempt > 0 {
            start = random_configuration(&limits, rng);
        }
        if let Some(q) = descend(model, chain, target, start.clone(), &limits, options)? {
            return Ok(Some(q));
        }
    }
    Ok(None)
}

fn descend(
    model: &RobotModel,
    chain: &Chain,
    target: &IkTarget,
    mut q: Vec<f64>,
    limits: &[Option<(f64, f64)>],
    options: &IkOptions,
) -> Result<Option<Vec<f64>>, RobotError> {
    project(&mut q, limits);
    for _ in 0..options.max_iterations {
        let frames = chain.frames(model, &q)?;
        let (linear, angular) = error(&frames.tip, target);
        let orientation_error = angular.map_or(0.0, |a| a.norm());
        if linear.norm() < options.position_tolerance && orientation_error < options.orientation_tolerance {
            return Ok(Some(q));
        }
        let jacobian = chain.jacobian(&frames);
        let step = match angular {
            Some(angular) => {
                let e = Vector6::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z);
                damped_step(&jacobian, &e, options.damping)
            }
            None => damped_step(&jacobian, &linear, options.damping),
        };
        let Some(mut step) = step else { return Ok(None) };
        let largest = step.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if largest > options.max_step {
            step.iter_mut().for_each(|x| *x *= options.max_step / largest);
        }
        for (value, delta) in q.iter_mut().zip(step.iter()) {
            *value += delta;
        }
        project(&mut q, limits);
    }
    Ok(None)
}
