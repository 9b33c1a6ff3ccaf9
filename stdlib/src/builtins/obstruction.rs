//! `(std/obstructs-visit ?robot ?target ?then ?obstacle)` and `(std/obstructs-reach ?robot
//! ?target ?obstacle)`: the movable bodies in the way of a base visit or of a drive to a target,
//! the explanation refinement asserts when a drive fails; and `(std/leaves-visit …)`, whether a
//! spot for a moved body keeps that route free. The route is the grid route (see
//! [`super::grid`]) that crosses the fewest movable bodies, then is shortest (or, under the
//! scene's route variant, then lightest by the variant's weights): an exact answer at the grid's
//! resolution, computed once per question, variant and world (memoised), so asking it for every
//! obstacle in turn searches once.

use std::sync::Arc;

use atamp_geometry::{pose2, Dimension, Planar, Pose2};
use atamp_motion::Obstacles;

use super::drive::{approaches_seen_from, base_space, body_id, conf_of, grid_of};
use super::geometry2d::collision_free;
use super::grid::{grid_route, SharedCells};
use super::key::call_key_unposed;
use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::memo::{Answer, Crossings};
use crate::value::Value;

/// `(std/obstructs-visit ?robot ?target ?then ?obstacle)`: whether `?obstacle` is one of the
/// movable bodies the robot's base touches driving to just clear of `?target` and on to `?then`,
/// on the grid route that avoids fixed bodies (and the target) and crosses the fewest movable
/// bodies. These are the bodies that would have to move for the drive; refinement asks after a
/// drive has failed.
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
    let start = scene.planar.body(body_id(scene, robot)?)?.pose;
    let route = fewest_crossings(context, robot, &start, target, then)?;
    Ok(Value::Bool(route.as_ref().as_ref().is_some_and(|(_, crossed)| crossed.contains(&obstacle))))
}

/// The grid route of the robot from `start` to just clear of `target` (and on to `then`) that
/// avoids fixed bodies and the target and crosses the fewest movable bodies (ties broken by the
/// scene's route variant), as its waypoints at the grid's resolution and the bodies it crosses;
/// `None` when fixed bodies allow no route. Memoised under a key of the whole question and the
/// variant, and shared: each obstacle asked about reads the one answer.
pub(crate) fn fewest_crossings(
    context: &mut Context<'_>,
    robot: &str,
    start: &Pose2,
    target: &str,
    then: Option<&Pose2>,
) -> Result<Arc<Option<Crossings>>, BuiltinError> {
    let scene = context.scene;
    let question = [
        Value::Object(robot.to_string()),
        Value::Pose2(*start),
        Value::Object(target.to_string()),
        then.map_or(Value::Nothing, |p| Value::Pose2(*p)),
        // Exact as a float: variants are small counts.
        Value::Real(scene.route_variant as f64),
    ];
    // The robot's own body is no obstacle of its routes, and where they start is in the
    // question: the answer does not depend on where the robot stands.
    let key = call_key_unposed(scene, "obstruction route", &question, Some(robot));
    if let Some(Answer::Route(route)) = scene.memo.get(&key) {
        return Ok(route);
    }
    let target_id = body_id(scene, target)?;
    let (space, _) = base_space(scene, robot, Obstacles::fixed_only().including(target_id))?;
    let approaches = approaches_seen_from(scene, robot, target, start)?;
    let then = then.map(conf_of);
    // Every variant, and every question about this target, searches the same cells.
    let start = conf_of(start);
    let cells = SharedCells::of(scene, "fixed bodies and the target", robot, start[2], &[target]);
    let route = grid_route(
        &space,
        grid_of(scene),
        &start,
        &approaches,
        then.as_deref(),
        scene.route_variant,
        Some(&cells),
    )?
    .map(|route| (route.waypoints, route.crossed));
    let route = Arc::new(route);
    scene.memo.put(key, Answer::Route(Arc::clone(&route)));
    Ok(route)
}

/// `(std/leaves-visit ?o ?p ?robot ?target ?home)`: body `?o` placed at `?p` touches no other
/// body and keeps at least a grid step clear of the robot all along its route from `?home` to
/// just clear of `?target` and back that crosses the fewest movable bodies: a spot for a block
/// moved out of that route that does not block it again. True when fixed bodies allow no route.
pub fn leaves_visit(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/leaves-visit";
    arity(NAME, arguments, 5)?;
    let Value::Pose2(spot) = &arguments[1] else { return Err(wrong(NAME, 1, "a `pose2`", &arguments[1])) };
    let Value::Pose2(home) = &arguments[4] else { return Err(wrong(NAME, 4, "a `pose2`", &arguments[4])) };
    if collision_free(context, &arguments[..2], options)? != Value::Bool(true) {
        return Ok(Value::Bool(false));
    }
    let (moved, robot, target) =
        (object(NAME, arguments, 0)?, object(NAME, arguments, 2)?, object(NAME, arguments, 3)?);
    let route = fewest_crossings(context, robot, home, target, Some(home))?;
    let Some((waypoints, _)) = route.as_ref() else {
        return Ok(Value::Bool(true));
    };
    let scene = context.scene;
    let block = scene.planar.body(body_id(scene, moved)?)?;
    let robot_body = scene.planar.body(body_id(scene, robot)?)?;
    // The robot moves at most a diagonal grid step between waypoints; a grid step of clearance
    // at each keeps the body off the route between them too, for a robot at least that wide.
    let margin = scene.settings.resolution;
    for q in waypoints {
        let at = pose2(q[0], q[1], q[2]);
        if Planar::distance(block.probe.collider(), spot, robot_body.probe.collider(), &at)? < margin {
            return Ok(Value::Bool(false));
        }
    }
    Ok(Value::Bool(true))
}
