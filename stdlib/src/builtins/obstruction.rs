//! `(std/obstructs-visit ?robot ?target ?then ?obstacle)` and `(std/obstructs-reach ?robot
//! ?target ?obstacle)`: the movable bodies in the way of a base visit or of a drive to a target,
//! the explanation refinement asserts when a drive fails. The swept set is computed once per
//! question and world (memoised), so asking it for every obstacle in turn plans once.

use atamp_geometry::{BodyId, Pose2};
use atamp_keys::derive_seed;
use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::{discretise, Obstacles, Se2Space};

use super::drive::{approaches, base_space, body_id, conf_of, drive, drive_to_any, planner, travel, Conf};
use super::key::call_key;
use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::memo::Answer;
use crate::value::Value;

/// `(std/obstructs-visit ?robot ?target ?then ?obstacle)`: whether `?obstacle` is one of the
/// movable bodies the robot's base sweeps driving to just clear of `?target` and on to `?then`,
/// on routes that avoid fixed bodies (and the target) only: the straight visit crossing the
/// fewest movable bodies when fixed bodies allow one, else RRT-Connect's. These are the bodies
/// that would have to move for the drive; refinement asks after a drive has failed.
pub fn obstructs_visit(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/obstructs-visit";
    arity(NAME, arguments, 4)?;
    let Value::Pose2(then) = &arguments[2] else { return Err(wrong(NAME, 2, "a `pose2`", &arguments[2])) };
    obstructs(context, NAME, arguments, Some(then), 3)
}

/// `(std/obstructs-reach ?robot ?target ?obstacle)`: as `obstructs-visit` for the drive to just
/// clear of `?target` alone, with no onward leg.
pub fn obstructs_reach(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/obstructs-reach";
    arity(NAME, arguments, 3)?;
    obstructs(context, NAME, arguments, None, 2)
}

/// Whether the obstacle in argument `obstacle` is swept on the drive the other arguments name.
fn obstructs(
    context: &mut Context<'_>,
    name: &'static str,
    arguments: &[Value],
    then: Option<&Pose2>,
    obstacle: usize,
) -> Result<Value, BuiltinError> {
    let scene = context.scene;
    let (robot, target) = (object(name, arguments, 0)?, object(name, arguments, 1)?);
    let obstacle = body_id(scene, object(name, arguments, obstacle)?)?;
    // One answer for every obstacle asked about: the key leaves the obstacle out.
    let key = call_key(scene, name, &arguments[..arguments.len() - 1]);
    let swept = match scene.memo.get(&key) {
        Some(Answer::Bodies(swept)) => swept,
        _ => {
            let swept = swept_on_visit(context, robot, target, then, key.seed())?;
            context.scene.memo.put(key, Answer::Bodies(swept.clone()));
            swept
        }
    };
    Ok(Value::Bool(swept.contains(&obstacle)))
}

/// The movable bodies swept on the visit (or the drive, without `then`): of the straight ones
/// that fixed bodies allow, the one crossing the fewest (sampled along it), then the shortest,
/// with its blockers found exactly; else the one RRT-Connect plans against fixed bodies; none
/// when even fixed bodies allow no route.
fn swept_on_visit(
    context: &mut Context<'_>,
    robot: &str,
    target: &str,
    then: Option<&Pose2>,
    seed: u64,
) -> Result<Vec<BodyId>, BuiltinError> {
    let scene = context.scene;
    let target_id = body_id(scene, target)?;
    let (space, start) = base_space(scene, robot, Obstacles::fixed_only().including(target_id))?;
    let start = conf_of(&start);
    let then = then.map(conf_of);
    let approaches = approaches(scene, robot, target)?;
    let mut best: Option<((usize, f64), Vec<Conf>)> = None;
    for approach in &approaches {
        if !space.is_valid(approach)? || !edge_is_valid(&space, &start, approach)? {
            continue;
        }
        let mut path = vec![start.clone(), approach.clone()];
        if let Some(then) = &then {
            if !edge_is_valid(&space, approach, then)? {
                continue;
            }
            path.push(then.clone());
        }
        let score = (sampled_sweep(&space, &path)?.len(), travel(&path));
        if best.as_ref().is_none_or(|(b, _)| score < *b) {
            best = Some((score, path));
        }
    }
    let path = match best {
        Some((_, path)) => path,
        None => {
            let Some((mut path, index)) = drive_to_any(&space, &start, &approaches, &planner(scene, seed))?
            else {
                return Ok(Vec::new());
            };
            if let Some(then) = &then {
                let options = planner(scene, derive_seed(seed, 1));
                let Some(onward) = drive(&space, &approaches[index], then, &options)? else {
                    return Ok(Vec::new());
                };
                path.extend(onward.into_iter().skip(1));
            }
            path
        }
    };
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

/// The movable bodies the robot overlaps along a path, sampled at the space's resolution: a
/// cheap score for choosing among visits.
fn sampled_sweep(space: &Se2Space<'_>, path: &[Conf]) -> Result<Vec<BodyId>, BuiltinError> {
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
