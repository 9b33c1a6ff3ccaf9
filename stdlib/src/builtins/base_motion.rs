//! `std/geometry2d`'s base motions: driving a robot's base to a pose, to just clear of a body,
//! and on. Every drive tries straight segments first, plans with RRT-Connect when they are
//! blocked and searches the grid when the plan fails (see [`super::drive`]); answers are pure
//! functions of the world, memoised.

use atamp_keys::derive_seed;
use atamp_motion::Obstacles;

use super::drive::{
    approaches, base_cells, base_motion, base_space, conf_of, drive, drive_to_any, grid_of, planner,
    straight_visit, Conf,
};
use super::grid::{drive_along, grid_route};
use super::key::memoized;
use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::value::Value;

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
    memoized(context, NAME, arguments, |context, seed| {
        let scene = context.scene;
        let (space, start) = base_space(scene, robot, Obstacles::all())?;
        let start = conf_of(&start);
        let cells = base_cells(scene, robot, start[2]);
        let path = drive(&space, grid_of(scene), &start, &conf_of(to), &planner(scene, seed), Some(&cells))?;
        Ok(path.map_or(Value::Nothing, base_motion))
    })
}

/// The drive from the robot's pose to just clear of `target` (the first candidate pose reached
/// straight, else one RRT-Connect plan, else the grid's), as `(robot, target)` builtins share it.
fn drive_beside(
    context: &mut Context<'_>,
    name: &'static str,
    arguments: &[Value],
    seed: u64,
) -> Result<Option<Vec<Conf>>, BuiltinError> {
    let (robot, target) = (object(name, arguments, 0)?, object(name, arguments, 1)?);
    let scene = context.scene;
    let (space, start) = base_space(scene, robot, Obstacles::all())?;
    let approaches = approaches(scene, robot, target)?;
    let options = planner(scene, seed);
    let start = conf_of(&start);
    let cells = base_cells(scene, robot, start[2]);
    let driven = drive_to_any(&space, grid_of(scene), &start, &approaches, &options, Some(&cells))?;
    Ok(driven.map(|(path, _)| path))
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
    memoized(context, NAME, arguments, |context, seed| {
        Ok(match drive_beside(context, NAME, arguments, seed)? {
            Some(mut path) => {
                let back: Vec<Conf> = path.iter().rev().skip(1).cloned().collect();
                path.extend(back);
                base_motion(path)
            }
            None => Value::Nothing,
        })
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
    memoized(context, NAME, arguments, |context, seed| {
        Ok(drive_beside(context, NAME, arguments, seed)?.map_or(Value::Nothing, base_motion))
    })
}

/// `(std/base-visit ?robot ?target ?then)`: to a free pose facing `?target`, just clear of it,
/// then on to the pose `?then`: straight through the first candidate pose that allows it, else
/// planned leg by leg, else both legs on the grid.
pub fn base_visit(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/base-visit";
    arity(NAME, arguments, 3)?;
    let (robot, target) = (object(NAME, arguments, 0)?, object(NAME, arguments, 1)?);
    let Value::Pose2(then) = &arguments[2] else { return Err(wrong(NAME, 2, "a `pose2`", &arguments[2])) };
    memoized(context, NAME, arguments, |context, seed| {
        let scene = context.scene;
        let (space, start) = base_space(scene, robot, Obstacles::all())?;
        let approaches = approaches(scene, robot, target)?;
        let (start, then) = (conf_of(&start), conf_of(then));
        if let Some(path) = straight_visit(&space, &start, &approaches, &then)? {
            return Ok(base_motion(path));
        }
        let grid = grid_of(scene);
        let cells = base_cells(scene, robot, start[2]);
        let options = planner(scene, seed);
        let Some((mut path, index)) =
            drive_to_any(&space, grid, &start, &approaches, &options, Some(&cells))?
        else {
            return Ok(Value::Nothing);
        };
        let options = planner(scene, derive_seed(seed, 1));
        let onward_cells = base_cells(scene, robot, approaches[index][2]);
        if let Some(onward) = drive(&space, grid, &approaches[index], &then, &options, Some(&onward_cells))? {
            path.extend(onward.into_iter().skip(1));
            return Ok(base_motion(path));
        }
        // The approach the first leg chose may be a dead end for the onward leg: search both
        // legs together.
        let route = grid_route(&space, grid, &start, &approaches, Some(&then), 0, Some(&cells))?;
        Ok(match route {
            Some(route) => drive_along(&space, &route)?.map_or(Value::Nothing, base_motion),
            None => Value::Nothing,
        })
    })
}
