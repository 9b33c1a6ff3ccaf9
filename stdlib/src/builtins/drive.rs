//! Driving a robot's base, for the base-motion builtins and the obstruction query: the robot's
//! SE(2) space, candidate poses beside a target, straight drives first, one RRT-Connect plan
//! otherwise, and a grid route when the plan fails, so that a drive fails only when no route
//! exists at the grid's resolution (a sampling budget running out proves nothing).
//!
//! A drive is a pure function of its arguments and the world: the planner's seed is the stable
//! hash of the question (`key.rs`), not drawn from the caller's stream. So the candidates of one
//! decision, which ask the same questions of the same world, share one answer (the memo), and
//! results do not depend on which candidate asks first.

use atamp_geometry::{pose2, yaw_of, BodyId, Dimension, Planar, Pose2, Region2};
use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::{plan, Obstacles, Outcome, PlannerOptions, Se2Space};
use nalgebra::{Point2, Vector2};

use super::grid::{drive_along, grid_route, Grid, SharedCells};
use crate::error::BuiltinError;
use crate::scene::Scene;
use crate::value::{Motion, MotionKind, Value};

/// A configuration: x, y, yaw.
pub(crate) type Conf = Vec<f64>;

/// The planar bounds of the scene's motion area (a point at the origin for an empty union).
fn area_bounds(area: &Region2) -> (Point2<f64>, Point2<f64>) {
    area.bounding_rect().unwrap_or((Point2::origin(), Point2::origin()))
}

/// The grid of the scene's motion area at the motion resolution: the grid a drive falls back to
/// and the obstruction query searches.
pub(crate) fn grid_of(scene: &Scene) -> Grid {
    let (min, max) = area_bounds(&scene.settings.area);
    Grid { min, max, step: scene.settings.resolution }
}

/// The shared grid of drives of `robot`'s base among every body, at heading `yaw`: drives and
/// the reach of carry spots search it.
pub(crate) fn base_cells<'m>(scene: &'m Scene, robot: &str, yaw: f64) -> SharedCells<'m> {
    SharedCells::of(scene, "every body", robot, yaw, &[])
}

/// The shared grid of `robot`'s base carrying `carried` at heading `yaw`: among every body
/// but the carried one, which is lifted clear of the others.
pub(crate) fn carry_cells<'m>(scene: &'m Scene, robot: &str, carried: &str, yaw: f64) -> SharedCells<'m> {
    SharedCells::of(scene, "every body but the carried one", robot, yaw, &[carried])
}

/// The planar body called `name`.
pub(crate) fn body_id(scene: &Scene, name: &str) -> Result<BodyId, BuiltinError> {
    scene.planar.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
}

/// The robot's SE(2) space among the bodies `obstacles` counts (never the robot itself), and
/// the robot's pose.
pub(crate) fn base_space<'s>(
    scene: &'s Scene,
    robot: &str,
    obstacles: Obstacles,
) -> Result<(Se2Space<'s>, Pose2), BuiltinError> {
    let id = body_id(scene, robot)?;
    let body = scene.planar.body(id)?;
    let (min, max) = area_bounds(&scene.settings.area);
    // The base's footprint with what it carries: the arm folded, and any item it holds.
    let shape = scene.base_shape(robot)?;
    let space =
        Se2Space::new(&scene.planar, &shape, min, max, scene.settings.resolution, obstacles.ignoring(id))?;
    Ok((space, body.pose))
}

/// The metres a base path travels: the planner's SE(2) metric also counts turning, but a base
/// motion's cost (`std/path-length`) is the distance driven.
pub(crate) fn travel(path: &[Conf]) -> f64 {
    path.windows(2).map(|w| Vector2::new(w[1][0] - w[0][0], w[1][1] - w[0][1]).norm()).sum()
}

/// A planar pose as a configuration.
pub(crate) fn conf_of(pose: &Pose2) -> Conf {
    vec![pose.translation.x, pose.translation.y, yaw_of(pose)]
}

/// A base motion along `path`.
pub(crate) fn base_motion(path: Vec<Conf>) -> Value {
    let length = travel(&path);
    Value::Motion(Motion { kind: MotionKind::Base, path, length, pending: None, carried: None })
}

/// The scene's planner settings with their seed set to `seed`.
pub(crate) fn planner(scene: &Scene, seed: u64) -> PlannerOptions {
    PlannerOptions { seed, ..scene.settings.planner.clone() }
}

/// A collision-free path from `from` to `to`: the straight segment when it is free, else
/// RRT-Connect's, else the grid's (searched in `shared`, when given: the grid of `space` at
/// `from`'s heading); `None` when no grid route exists.
pub(crate) fn drive(
    space: &Se2Space<'_>,
    grid: Grid,
    from: &[f64],
    to: &[f64],
    options: &PlannerOptions,
    shared: Option<&SharedCells<'_>>,
) -> Result<Option<Vec<Conf>>, BuiltinError> {
    let goals = [to.to_vec()];
    Ok(drive_to_any(space, grid, from, &goals, options, shared)?.map(|(path, _)| path))
}

/// A collision-free path from `from` to one of `goals`, and which: the straight segment to the
/// first goal it reaches freely, else RRT-Connect's to the first valid goal, else the grid's
/// to the goal it reaches most cheaply. The planner runs once at most: when it fails within
/// its budget, it would likely fail for the other goals too, and the grid search settles
/// whether any goal can be reached (in `shared`, when given, as for [`drive`]).
pub(crate) fn drive_to_any(
    space: &Se2Space<'_>,
    grid: Grid,
    from: &[f64],
    goals: &[Conf],
    options: &PlannerOptions,
    shared: Option<&SharedCells<'_>>,
) -> Result<Option<(Vec<Conf>, usize)>, BuiltinError> {
    if !space.is_valid(from)? {
        return Ok(None);
    }
    let mut first_valid = None;
    for (index, goal) in goals.iter().enumerate() {
        if !space.is_valid(goal)? {
            continue;
        }
        first_valid.get_or_insert(index);
        if edge_is_valid(space, from, goal)? {
            return Ok(Some((vec![from.to_vec(), goal.clone()], index)));
        }
    }
    let Some(index) = first_valid else { return Ok(None) };
    if let Outcome::Solved(solution) = plan(space, from, &goals[index], options)? {
        return Ok(Some((solution.path, index)));
    }
    let Some(route) = grid_route(space, grid, from, goals, None, 0, shared)? else { return Ok(None) };
    Ok(drive_along(space, &route)?.map(|path| (path, route.approach)))
}

/// Candidate poses for reaching `target`: just clear of its bounding circle, facing it. The
/// first is where the robot stands when it is already beside the target; then the one facing
/// the robot's side (the shortest drive); then `attempts - 1` more, evenly spaced around the
/// target and nearest that side first. They depend on the scene alone, so a drive and the
/// obstruction query that explains its failure consider the same poses.
pub(crate) fn approaches(scene: &Scene, robot: &str, target: &str) -> Result<Vec<Conf>, BuiltinError> {
    let pose = scene.planar.body(body_id(scene, robot)?)?.pose;
    approaches_from(scene, robot, target, Some(&pose))
}

/// The candidate poses of [`approaches`] for a robot standing at `from`.
pub(crate) fn approaches_seen_from(
    scene: &Scene,
    robot: &str,
    target: &str,
    from: &Pose2,
) -> Result<Vec<Conf>, BuiltinError> {
    approaches_from(scene, robot, target, Some(from))
}

/// Candidate poses for holding `target`: as [`approaches`], but evenly spaced from the
/// target's east side and never where the robot stands, so that they do not depend on the
/// robot's pose.
pub(crate) fn holds_around(scene: &Scene, robot: &str, target: &str) -> Result<Vec<Conf>, BuiltinError> {
    approaches_from(scene, robot, target, None)
}

/// How far from `target`'s centre the candidate poses beside it stand: just clear of both
/// bounding circles.
fn standoff(scene: &Scene, robot: &str, target: &str) -> Result<f64, BuiltinError> {
    let target_body = scene.planar.body(body_id(scene, target)?)?;
    let robot_body = scene.planar.body(body_id(scene, robot)?)?;
    let (_, target_radius) = Planar::bounding_sphere(target_body.probe.collider(), &target_body.pose);
    let (_, robot_radius) = Planar::bounding_sphere(robot_body.probe.collider(), &pose2(0.0, 0.0, 0.0));
    Ok(target_radius + robot_radius + 2.0 * scene.settings.resolution)
}

/// Whether the robot at `pose` is already beside `target`: no farther from it than the
/// candidate poses (and a motion step), so it need not move to reach it.
pub(crate) fn is_beside(
    scene: &Scene,
    robot: &str,
    target: &str,
    pose: &Pose2,
) -> Result<bool, BuiltinError> {
    let centre = scene.planar.body(body_id(scene, target)?)?.pose.translation.vector;
    Ok((pose.translation.vector - centre).norm()
        <= standoff(scene, robot, target)? + scene.settings.resolution)
}

/// The candidate poses of [`approaches`] for a robot at `from`, or of [`holds_around`].
fn approaches_from(
    scene: &Scene,
    robot: &str,
    target: &str,
    from: Option<&Pose2>,
) -> Result<Vec<Conf>, BuiltinError> {
    let centre = scene.planar.body(body_id(scene, target)?)?.pose.translation.vector;
    let standoff = standoff(scene, robot, target)?;
    let towards_robot = from.map_or_else(nalgebra::Vector2::zeros, |p| p.translation.vector - centre);
    let first = if from.is_some() { towards_robot.y.atan2(towards_robot.x) } else { 0.0 };
    let count = scene.settings.attempts.max(1);
    let step = std::f64::consts::TAU / count as f64;
    // 0, +1, -1, +2, -2, … steps from the robot's side.
    let angles = (0..count).map(|k| {
        let offset = k.div_ceil(2) as f64 * if k % 2 == 1 { 1.0 } else { -1.0 };
        first + offset * step
    });
    // A robot already beside the target need not move to reach it.
    let here = match from {
        Some(pose) if is_beside(scene, robot, target, pose)? => Some(conf_of(pose)),
        _ => None,
    };
    Ok(here
        .into_iter()
        .chain(angles.map(|angle| {
            let at = centre + standoff * Vector2::new(angle.cos(), angle.sin());
            let facing =
                (angle + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            vec![at.x, at.y, facing]
        }))
        .collect())
}

/// The first candidate approach with straight drives to it from `start` and on to `then`.
pub(crate) fn straight_visit(
    space: &Se2Space<'_>,
    start: &[f64],
    approaches: &[Conf],
    then: &[f64],
) -> Result<Option<Vec<Conf>>, BuiltinError> {
    if !space.is_valid(start)? || !space.is_valid(then)? {
        return Ok(None);
    }
    for approach in approaches {
        if space.is_valid(approach)?
            && edge_is_valid(space, start, approach)?
            && edge_is_valid(space, approach, then)?
        {
            return Ok(Some(vec![start.to_vec(), approach.clone(), then.to_vec()]));
        }
    }
    Ok(None)
}
