//! `(std/base-carry ?robot ?o ?p)`: the robot drives to just clear of body `?o`, takes hold of
//! it and carries it to `?p`: one motion whose length (`std/path-length`) is the drive and the
//! carry together, so that a move's cost counts the whole path the robot drives. And
//! `(std/carry-spot …)`, the certificate of a spot such a carry can reach.
//!
//! While it carries, the robot keeps the offset it took hold at: its carry is a drive from the
//! hold to that offset from the spot, planned as every drive is (straight, RRT-Connect, grid)
//! among every body but the carried one, which is lifted clear of the others: only where it is
//! set down is checked (free of every body, by the spot's certificate). Plan validation lets the
//! bodies a step moves travel with its motion in the same way.

use atamp_geometry::Pose2;
use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::Obstacles;
use nalgebra::Vector2;

use super::base_motion::base_to;
use super::drive::{
    base_cells, base_motion, base_space, body_id, carry_cells, conf_of, drive, grid_of, holds_around,
    is_beside, planner, Conf,
};
use super::grid::grid_route;
use super::key::{memoized, memoized_unposed};
use super::obstruction::leaves_visit;
use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::Scene;
use crate::value::Value;

/// `(std/base-carry ?robot ?o ?p)`: a base motion to just clear of `?o`, then carrying it to
/// `?p`; nothing when `?o` cannot be reached or no hold on it lets the robot carry it there.
pub fn base_carry(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/base-carry";
    arity(NAME, arguments, 3)?;
    let (robot, moved) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let Value::Pose2(spot) = &arguments[2] else { return Err(wrong(NAME, 2, "a `pose2`", &arguments[2])) };
    // Whether the body can be reached at all is one memoised drive, shared by every spot asked.
    if base_to(context, &arguments[..2], &[])? == Value::Nothing {
        return Ok(Value::Nothing);
    }
    memoized(context, NAME, arguments, |context, seed| {
        let scene = context.scene;
        let moved_id = body_id(scene, moved)?;
        let (carrying, here) = base_space(scene, robot, Obstacles::all().ignoring(moved_id))?;
        for (index, hold) in holds(scene, robot, moved, spot, &here)? {
            let Some(end) = carry_end(scene, robot, moved, spot, &hold)? else { continue };
            let path = if index == BESIDE {
                Some(vec![hold.clone()])
            } else {
                drive_to_hold(context, robot, moved, index)?
            };
            let Some(mut path) = path else { continue };
            // One carry is planned at most: where the drive to beside the spot fails (its grid
            // search included), the spot is out of reach from the other holds too, but for
            // rare pockets, and a failing drive is the costliest question.
            let cells = carry_cells(scene, robot, moved, hold[2]);
            let options = planner(scene, seed);
            let Some(carry) = drive(&carrying, grid_of(scene), &hold, &end, &options, Some(&cells))? else {
                break;
            };
            path.extend(carry.into_iter().skip(1));
            return Ok(base_motion(path));
        }
        Ok(Value::Nothing)
    })
}

/// `(std/carry-spot ?robot ?o ?p ?target ?home)`: `(std/leaves-visit ?o ?p ?robot ?target
/// ?home)`, and some hold on `?o` that a grid route reaches from `?home` has a grid route for the
/// robot carrying `?o` on to where the carry to `?p` ends: a spot `std/base-carry` can reach. Neither part depends on
/// where the robot stands (its own body is never an obstacle of its routes), so a spot
/// certified before the move is certified after it, as refinement and validation check.
pub fn carry_spot(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/carry-spot";
    arity(NAME, arguments, 5)?;
    let (robot, moved) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let Value::Pose2(spot) = &arguments[2] else { return Err(wrong(NAME, 2, "a `pose2`", &arguments[2])) };
    let visit = [
        arguments[1].clone(),
        arguments[2].clone(),
        arguments[0].clone(),
        arguments[3].clone(),
        arguments[4].clone(),
    ];
    if leaves_visit(context, &visit, options)? != Value::Bool(true) {
        return Ok(Value::Bool(false));
    }
    let scene = context.scene;
    let (carrying, _) = base_space(scene, robot, Obstacles::all().ignoring(body_id(scene, moved)?))?;
    let Value::Pose2(home) = &arguments[4] else { return Err(wrong(NAME, 4, "a `pose2`", &arguments[4])) };
    for (index, hold) in holds(scene, robot, moved, spot, home)? {
        if index != BESIDE && !reachable_from(context, robot, moved, index, &arguments[4])? {
            continue;
        }
        let Some(end) = carry_end(scene, robot, moved, spot, &hold)? else { continue };
        // As `base-carry` plans one carry at most, one route on to the spot is searched, after
        // the straight carry most spots allow.
        if edge_is_valid(&carrying, &hold, &end)? {
            return Ok(Value::Bool(true));
        }
        let cells = carry_cells(scene, robot, moved, hold[2]);
        let end = std::slice::from_ref(&end);
        let route = grid_route(&carrying, grid_of(scene), &hold, end, None, 0, Some(&cells))?;
        return Ok(Value::Bool(route.is_some()));
    }
    Ok(Value::Bool(false))
}

/// The index of the hold where the robot already stands.
const BESIDE: usize = usize::MAX;

/// The holds on `moved` for a carry to `spot`, with their index among the candidate poses: the
/// robot's pose `at` when it is already beside the body (index [`BESIDE`]; a robot set down in
/// a corner by a block may be nearer it than any candidate), then the candidates; those where
/// the robot is free, those behind the carry first, so that the robot pushes from the side it
/// comes from.
fn holds(
    scene: &Scene,
    robot: &str,
    moved: &str,
    spot: &Pose2,
    at: &Pose2,
) -> Result<Vec<(usize, Conf)>, BuiltinError> {
    let from = scene.planar.body(body_id(scene, moved)?)?.pose.translation.vector;
    let delta = spot.translation.vector - from;
    let (standing, _) = base_space(scene, robot, Obstacles::all())?;
    let beside = is_beside(scene, robot, moved, at)?.then(|| (BESIDE, conf_of(at)));
    let mut holds = Vec::new();
    for (index, hold) in beside.into_iter().chain(holds_around(scene, robot, moved)?.into_iter().enumerate())
    {
        if standing.is_valid(&hold)? {
            holds.push((index, hold));
        }
    }
    let behind = |q: &Conf| (Vector2::new(q[0], q[1]) - from).normalize().dot(&delta);
    holds.sort_by(|(i, a), (j, b)| behind(a).total_cmp(&behind(b)).then(i.cmp(j)));
    Ok(holds)
}

/// Where the carry from `hold` to `spot` ends: where the robot keeps its grip if that is free
/// (the body lifted), else the free candidate pose beside the spot nearest that (it lets go
/// and steps round); `None` when none is free.
fn carry_end(
    scene: &Scene,
    robot: &str,
    moved: &str,
    spot: &Pose2,
    hold: &Conf,
) -> Result<Option<Conf>, BuiltinError> {
    let moved_id = body_id(scene, moved)?;
    let delta = spot.translation.vector - scene.planar.body(moved_id)?.pose.translation.vector;
    let (carrying, _) = base_space(scene, robot, Obstacles::all().ignoring(moved_id))?;
    let kept = vec![hold[0] + delta.x, hold[1] + delta.y, hold[2]];
    if carrying.is_valid(&kept)? {
        return Ok(Some(kept));
    }
    let mut ends: Vec<Conf> = holds_around(scene, robot, moved)?
        .iter()
        .map(|q| vec![q[0] + delta.x, q[1] + delta.y, q[2]])
        .collect();
    let off = |q: &Conf| (q[0] - kept[0]).hypot(q[1] - kept[1]);
    ends.sort_by(|a, b| off(a).total_cmp(&off(b)));
    for end in ends {
        if carrying.is_valid(&end)? {
            return Ok(Some(end));
        }
    }
    Ok(None)
}

/// Whether a grid route leads the robot from the pose `home` to candidate pose `index` beside
/// `moved`, every body an obstacle; memoised.
fn reachable_from(
    context: &mut Context<'_>,
    robot: &str,
    moved: &str,
    index: usize,
    home: &Value,
) -> Result<bool, BuiltinError> {
    let Value::Pose2(home_pose) = home else { return Err(wrong("std/carry-spot", 4, "a `pose2`", home)) };
    let question = [
        Value::Object(robot.to_string()),
        Value::Object(moved.to_string()),
        Value::Real(index as f64),
        home.clone(),
    ];
    // A route from `home` on which the robot's own body is no obstacle: where the robot stands
    // is not part of the question.
    let reachable =
        memoized_unposed(context, "std/carry-spot reach", &question, Some(robot), |context, _| {
            let scene = context.scene;
            let (space, _) = base_space(scene, robot, Obstacles::all())?;
            let Some(approach) = holds_around(scene, robot, moved)?.into_iter().nth(index) else {
                return Ok(Value::Bool(false));
            };
            let home = conf_of(home_pose);
            // Every hold's reach from one home searches the same cells.
            let cells = base_cells(scene, robot, home[2]);
            let route = grid_route(
                &space,
                grid_of(scene),
                &home,
                std::slice::from_ref(&approach),
                None,
                0,
                Some(&cells),
            )?;
            Ok(Value::Bool(route.is_some()))
        })?;
    Ok(reachable == Value::Bool(true))
}

/// The drive to candidate pose `index` beside `moved`, memoised: every spot carried to from the
/// same hold shares it.
fn drive_to_hold(
    context: &mut Context<'_>,
    robot: &str,
    moved: &str,
    index: usize,
) -> Result<Option<Vec<Conf>>, BuiltinError> {
    let question =
        [Value::Object(robot.to_string()), Value::Object(moved.to_string()), Value::Real(index as f64)];
    let drive_value = memoized(context, "std/base-carry drive", &question, |context, seed| {
        let scene = context.scene;
        let (space, start) = base_space(scene, robot, Obstacles::all())?;
        let Some(approach) = holds_around(scene, robot, moved)?.into_iter().nth(index) else {
            return Ok(Value::Nothing);
        };
        let start = conf_of(&start);
        let cells = base_cells(scene, robot, start[2]);
        let path = drive(&space, grid_of(scene), &start, &approach, &planner(scene, seed), Some(&cells))?;
        Ok(path.map_or(Value::Nothing, base_motion))
    })?;
    Ok(match drive_value {
        Value::Motion(motion) => Some(motion.path),
        _ => None,
    })
}
