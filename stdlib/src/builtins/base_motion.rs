//! `std/geometry2d`'s base motions: driving a robot's base to just clear of a body and on, and
//! the obstruction query that names the movable bodies in the way of such a drive.
//!
//! Every drive tries the straight segment first and plans with RRT-Connect only when it is
//! blocked: in open rooms most drives are straight, and a straight drive is both the shortest
//! and the cheapest to check.

use atamp_geometry::{pose2, BodyId, Dimension, Planar, Pose2, Region2};
use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::{discretise, plan, Obstacles, Outcome, PlannerOptions, Se2Space};
use nalgebra::{Point2, Vector2};
use rand::{Rng, RngExt};

use super::{arity, object, wrong};
use crate::error::BuiltinError;
use crate::registry::Context;
use crate::scene::Scene;
use crate::value::{Motion, MotionKind, Value};

type Conf = Vec<f64>;

/// The planar bounds of the scene's motion area.
fn area_bounds(area: &Region2) -> (Point2<f64>, Point2<f64>) {
    match area {
        Region2::Rect { min, max } => (*min, *max),
        Region2::Disk { center, radius } => {
            (center - Vector2::new(*radius, *radius), center + Vector2::new(*radius, *radius))
        }
    }
}

fn body_id(scene: &Scene, name: &str) -> Result<BodyId, BuiltinError> {
    scene.planar.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
}

/// The robot's SE(2) space among the bodies `obstacles` counts (never the robot itself).
fn base_space<'s>(
    scene: &'s Scene,
    robot: &str,
    obstacles: Obstacles,
) -> Result<(Se2Space<'s>, Pose2), BuiltinError> {
    let id = body_id(scene, robot)?;
    let body = scene.planar.body(id)?;
    let (min, max) = area_bounds(&scene.settings.area);
    let space = Se2Space::new(
        &scene.planar,
        &body.shape,
        min,
        max,
        scene.settings.resolution,
        obstacles.ignoring(id),
    )?;
    Ok((space, body.pose))
}

/// The metres a base path travels: the planner's SE(2) metric also counts turning, but a base
/// motion's cost (`std/path-length`) is the distance driven.
pub(crate) fn travel(path: &[Conf]) -> f64 {
    path.windows(2).map(|w| Vector2::new(w[1][0] - w[0][0], w[1][1] - w[0][1]).norm()).sum()
}

pub(crate) fn conf_of(pose: &Pose2) -> Conf {
    vec![pose.translation.x, pose.translation.y, atamp_geometry::yaw_of(pose)]
}

/// Planner options whose seed comes from the call's random stream.
fn seeded(options: &PlannerOptions, rng: &mut impl Rng) -> PlannerOptions {
    PlannerOptions { seed: rng.random(), ..options.clone() }
}

/// A collision-free path from `from` to `to`: the straight segment when it is free, else
/// RRT-Connect's; `None` when the planner finds none within its budget.
fn drive(
    space: &Se2Space<'_>,
    from: &[f64],
    to: &[f64],
    context: &mut Context<'_>,
) -> Result<Option<Vec<Conf>>, BuiltinError> {
    Ok(drive_to_any(space, from, std::slice::from_ref(&to.to_vec()), context)?.map(|(path, _)| path))
}

/// A collision-free path from `from` to one of `goals`, and which: the straight segment to the
/// first goal it reaches freely, else RRT-Connect's to the first valid goal. The planner runs
/// once at most: when it fails within its budget, so would it for the other goals, and a
/// failing plan is a drive's whole cost.
fn drive_to_any(
    space: &Se2Space<'_>,
    from: &[f64],
    goals: &[Conf],
    context: &mut Context<'_>,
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
    let options = seeded(&context.scene.settings.planner, context.rng);
    Ok(match plan(space, from, &goals[index], &options)? {
        Outcome::Solved(solution) => Some((solution.path, index)),
        Outcome::Failed(..) => None,
    })
}

/// Candidate poses for reaching `target`: just clear of its bounding circle, facing it. The
/// first is where the robot stands when it is already beside the target; then the one facing
/// the robot's side (the shortest drive); then `attempts - 1` more, evenly spaced around the
/// target and nearest that side first. They depend on the scene alone, so a drive and the
/// obstruction query that explains its failure consider the same poses.
fn approaches(scene: &Scene, robot: &str, target: &str) -> Result<Vec<Conf>, BuiltinError> {
    let target_body = scene.planar.body(body_id(scene, target)?)?;
    let robot_body = scene.planar.body(body_id(scene, robot)?)?;
    let (_, target_radius) = Planar::bounding_sphere(target_body.probe.collider(), &target_body.pose);
    let (_, robot_radius) = Planar::bounding_sphere(robot_body.probe.collider(), &pose2(0.0, 0.0, 0.0));
    let centre = target_body.pose.translation.vector;
    let standoff = target_radius + robot_radius + 2.0 * scene.settings.resolution;
    let towards_robot = robot_body.pose.translation.vector - centre;
    let first = towards_robot.y.atan2(towards_robot.x);
    let count = scene.settings.attempts.max(1);
    let step = std::f64::consts::TAU / count as f64;
    // 0, +1, -1, +2, -2, … steps from the robot's side.
    let angles = (0..count).map(|k| {
        let offset = k.div_ceil(2) as f64 * if k % 2 == 1 { 1.0 } else { -1.0 };
        first + offset * step
    });
    // A robot already beside the target need not move to reach it.
    let here =
        (towards_robot.norm() <= standoff + scene.settings.resolution).then(|| conf_of(&robot_body.pose));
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
fn straight_visit(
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

fn base_motion(path: Vec<Conf>) -> Value {
    let length = travel(&path);
    Value::Motion(Motion { kind: MotionKind::Base, path, length })
}

/// `(std/base-path ?robot ?to)`: a collision-free base motion from the robot's pose to `?to`.
pub fn base_path(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/base-path";
    arity(NAME, arguments, 2)?;
    let robot = object(NAME, arguments, 0)?;
    let Value::Pose2(to) = &arguments[1] else { return Err(wrong(NAME, 1, "a `pose2`", &arguments[1])) };
    let scene = context.scene;
    let (space, start) = base_space(scene, robot, Obstacles::all())?;
    Ok(drive(&space, &conf_of(&start), &conf_of(to), context)?.map_or(Value::Nothing, base_motion))
}

/// `(std/base-round-trip ?robot ?target)`: to a free pose facing `?target`, just clear of it,
/// and back along the same path.
pub fn base_round_trip(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/base-round-trip";
    arity(NAME, arguments, 2)?;
    let scene = context.scene;
    let (robot, target) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let (space, start) = base_space(scene, robot, Obstacles::all())?;
    let approaches = approaches(scene, robot, target)?;
    Ok(match drive_to_any(&space, &conf_of(&start), &approaches, context)? {
        Some((mut path, _)) => {
            let back: Vec<Conf> = path.iter().rev().skip(1).cloned().collect();
            path.extend(back);
            base_motion(path)
        }
        None => Value::Nothing,
    })
}

/// `(std/base-to ?robot ?target)`: to a free pose facing `?target`, just clear of it; the robot
/// stays there.
pub fn base_to(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/base-to";
    arity(NAME, arguments, 2)?;
    let scene = context.scene;
    let (robot, target) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let (space, start) = base_space(scene, robot, Obstacles::all())?;
    let approaches = approaches(scene, robot, target)?;
    Ok(drive_to_any(&space, &conf_of(&start), &approaches, context)?
        .map_or(Value::Nothing, |(path, _)| base_motion(path)))
}

/// `(std/base-visit ?robot ?target ?then)`: to a free pose facing `?target`, just clear of it,
/// then on to the pose `?then`.
pub fn base_visit(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/base-visit";
    arity(NAME, arguments, 3)?;
    let scene = context.scene;
    let (robot, target) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let Value::Pose2(then) = &arguments[2] else { return Err(wrong(NAME, 2, "a `pose2`", &arguments[2])) };
    let (space, start) = base_space(scene, robot, Obstacles::all())?;
    let approaches = approaches(scene, robot, target)?;
    let (start, then) = (conf_of(&start), conf_of(then));
    if let Some(path) = straight_visit(&space, &start, &approaches, &then)? {
        return Ok(base_motion(path));
    }
    let Some((mut path, index)) = drive_to_any(&space, &start, &approaches, context)? else {
        return Ok(Value::Nothing);
    };
    Ok(match drive(&space, &approaches[index], &then, context)? {
        Some(onward) => {
            path.extend(onward.into_iter().skip(1));
            base_motion(path)
        }
        None => Value::Nothing,
    })
}

/// `(std/obstructs-visit ?robot ?target ?then ?obstacle)`: whether `?obstacle` is one of the
/// movable bodies the robot's base sweeps driving to just clear of `?target` and on to `?then`,
/// on routes that avoid fixed bodies only: the straight ones when fixed bodies allow them, else
/// RRT-Connect's. These are the bodies that would have to move for the drive; refinement asks
/// after a drive has failed.
pub fn obstructs_visit(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/obstructs-visit";
    arity(NAME, arguments, 4)?;
    let scene = context.scene;
    let (robot, target) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let Value::Pose2(then) = &arguments[2] else { return Err(wrong(NAME, 2, "a `pose2`", &arguments[2])) };
    let obstacle = body_id(scene, object(NAME, arguments, 3)?)?;
    let target_id = body_id(scene, target)?;
    let key = sweep_key(scene, robot, target_id, then);
    let swept = match scene.sweeps.get(key) {
        Some(swept) => swept,
        None => {
            let swept = swept_on_visit(context, robot, target, target_id, then)?;
            context.scene.sweeps.put(key, swept.clone());
            swept
        }
    };
    Ok(Value::Bool(swept.contains(&obstacle)))
}

/// The movable bodies swept on the visit `obstructs-visit` asks about: of the straight visits
/// that fixed bodies allow, the one sweeping the fewest (then the shortest); else the visit
/// RRT-Connect plans against fixed bodies; none when even fixed bodies allow no route.
fn swept_on_visit(
    context: &mut Context<'_>,
    robot: &str,
    target: &str,
    target_id: BodyId,
    then: &Pose2,
) -> Result<Vec<BodyId>, BuiltinError> {
    let scene = context.scene;
    let (space, start) = base_space(scene, robot, Obstacles::fixed_only().including(target_id))?;
    let (start, then) = (conf_of(&start), conf_of(then));
    let approaches = approaches(scene, robot, target)?;
    // Of the straight visits fixed bodies allow, the one crossing the fewest movable bodies
    // (sampled along it), then the shortest; its blockers are then found exactly.
    let mut best: Option<((usize, f64), &Conf)> = None;
    for approach in &approaches {
        if !space.is_valid(approach)?
            || !edge_is_valid(&space, &start, approach)?
            || !edge_is_valid(&space, approach, &then)?
        {
            continue;
        }
        let path = vec![start.clone(), approach.clone(), then.clone()];
        let score = (swept_along(&space, &path)?.len(), travel(&path));
        if best.is_none_or(|(b, _)| score < b) {
            best = Some((score, approach));
        }
    }
    if let Some((_, approach)) = best {
        let mut swept = space.movable_on_edge(&start, approach)?;
        for id in space.movable_on_edge(approach, &then)? {
            if !swept.contains(&id) {
                swept.push(id);
            }
        }
        return Ok(swept);
    }
    let Some((mut path, index)) = drive_to_any(&space, &start, &approaches, context)? else {
        return Ok(Vec::new());
    };
    let Some(onward) = drive(&space, &approaches[index], &then, context)? else {
        return Ok(Vec::new());
    };
    path.extend(onward.into_iter().skip(1));
    let mut swept = Vec::new();
    for edge in path.windows(2) {
        for id in space.movable_on_edge(&edge[0], &edge[1])? {
            if !swept.contains(&id) {
                swept.push(id);
            }
        }
    }
    Ok(swept)
}

/// The movable bodies the robot overlaps along a path, checked at the space's resolution.
fn swept_along(space: &Se2Space<'_>, path: &[Conf]) -> Result<Vec<BodyId>, BuiltinError> {
    let mut swept = Vec::new();
    for q in discretise(space, path) {
        for id in space.movable_collisions(&q)? {
            if !swept.contains(&id) {
                swept.push(id);
            }
        }
    }
    Ok(swept)
}

/// A hash of an obstruction query and of every body's pose.
fn sweep_key(scene: &Scene, robot: &str, target: BodyId, then: &Pose2) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    robot.hash(&mut hasher);
    target.hash(&mut hasher);
    for x in conf_of(then) {
        x.to_bits().hash(&mut hasher);
    }
    for (_, body) in scene.planar.bodies() {
        for x in conf_of(&body.pose) {
            x.to_bits().hash(&mut hasher);
        }
    }
    hasher.finish()
}
