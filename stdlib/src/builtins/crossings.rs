//! `(std/crossings ?x ?from :resolution R)`: how many movable bodies stand between the body
//! `?from` (the robot) and `?x`, the fewest a grid route of `?from`'s footprint must pass through
//! to touch `?x` ([`atamp_geometry::crossings`]). In NAMO this is how many blocks a task to `?x`
//! has to move, which is what its cost turns on: as a node feature it hands the estimator the
//! quantity it would otherwise have to infer from positions alone. Every body's count comes from
//! one grid, computed once per world and memoised; the grid is made of the bodies' footprints,
//! memoised by each body's pose, so a world where one block moved (a step of preparation, a
//! candidate's end state) computes that block's footprint alone.

use std::sync::Arc;

use atamp_geometry::crossings::{crossings_to_bodies_with, footprint, CrossingQuery};
use atamp_geometry::{yaw_of, Mobility};
use nalgebra::Point2;

use super::key::{call_key, question_key};
use super::{arity, number_option, object};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::memo::Answer;
use crate::value::Value;

/// The grid step when `:resolution` is not given (m): coarse enough to grid a NAMO room in
/// about 2,600 cells, fine enough to find every gap 0.1 m wider than the robot.
const DEFAULT_RESOLUTION: f64 = 0.1;

/// The builtin; see the module's documentation.
pub fn crossings(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/crossings";
    arity(NAME, arguments, 2)?;
    let at_least = |r: f64| r.is_finite() && r >= 0.01;
    let resolution = number_option(
        NAME,
        options,
        "resolution",
        DEFAULT_RESOLUTION,
        at_least,
        "a distance of at least 0.01 (m)",
    )?;
    let scene = context.scene;
    let world = &scene.planar;
    let target = object(NAME, arguments, 0)?;
    let from = object(NAME, arguments, 1)?;
    let find = |name: &str| world.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()));
    let (target, from) = (find(target)?, find(from)?);
    // One answer for every target: the key leaves the target out.
    let key = call_key(scene, NAME, &[arguments[1].clone(), Value::Real(resolution)]);
    let counts = match scene.memo.get(&key) {
        Some(Answer::Value(Value::Vector(counts))) => counts,
        _ => {
            let mover = world.body(from)?;
            let query = CrossingQuery {
                probe: &mover.probe,
                yaw: yaw_of(&mover.pose),
                from: Point2::new(mover.pose.translation.x, mover.pose.translation.y),
                area: &scene.settings.area,
                resolution,
            };
            let movable = world.bodies().filter(|(_, b)| b.mobility == Mobility::Movable).count();
            // A body fixed bodies wall in counts as every movable body: no moves reach it.
            let mut counts = vec![0.0; world.len()];
            let footprint_of = |id| {
                let body = world.body(id)?;
                // The body's place and the shape's heading; the robot's own place does not
                // matter, and the settings (in the key) fix the grid.
                let question = [
                    Value::Object(body.name.clone()),
                    Value::Pose2(body.pose),
                    Value::Object(mover.name.clone()),
                    Value::Real(query.yaw),
                    Value::Real(resolution),
                ];
                let key = question_key(scene, "std/crossings footprint", &question);
                if let Some(Answer::Footprint(cells)) = scene.memo.get(&key) {
                    return Ok(cells);
                }
                let cells = Arc::new(footprint(world, &query, id)?);
                scene.memo.put(key, Answer::Footprint(Arc::clone(&cells)));
                Ok(cells)
            };
            for (id, found) in crossings_to_bodies_with(world, &query, |id| id == from, footprint_of)? {
                counts[id.0] = found.map_or(movable as f64, f64::from);
            }
            scene.memo.put(key, Answer::Value(Value::Vector(counts.clone())));
            counts
        }
    };
    Ok(Value::Real(counts.get(target.0).copied().unwrap_or(0.0)))
}
