//! Whether a task needs a block moved by geometry alone, whatever a planner does: no grid route
//! (see `atamp_geometry::route`) leads the robot from where it stands to any pose just clear of
//! the target with every other body where it is. An evaluation sets it beside the share of
//! plans that move a block: a planner that moves blocks more often than geometry demands moves
//! some for want of a better route, not of any route.

use atamp_compiler::ir::ObjectId;
use atamp_geometry::route::{route_exists, RouteQuery};
use atamp_geometry::{pose2, Dimension, Planar};
use nalgebra::{Point2, Vector2};

use crate::error::TampError;
use crate::model::Model;
use crate::state::Situation;

/// How many poses around the target are tried, evenly spaced.
const DIRECTIONS: usize = 16;

/// Whether no grid route, at the scene's motion resolution and the robot's heading, leads the
/// robot from its pose to a pose just clear of `target` (a grid step beyond the two bounding
/// circles, in one of 16 directions), every body but the robot and the target in place.
pub fn needs_block_moved(model: &Model, situation: &Situation, target: ObjectId) -> Result<bool, TampError> {
    let world = &situation.scene.planar;
    let (Some(robot_id), Some(target_id)) = (situation.body(model.robot()), situation.body(target)) else {
        return Err(TampError::model(
            format!("`{}` or the robot is not a planar body", model.name(target)),
            "ask whether a block must move only for a planar target",
        ));
    };
    let robot = world.body(robot_id)?;
    let body = world.body(target_id)?;
    let step = situation.scene.settings.resolution;
    let (_, target_radius) = Planar::bounding_sphere(body.probe.collider(), &body.pose);
    let (_, robot_radius) = Planar::bounding_sphere(robot.probe.collider(), &pose2(0.0, 0.0, 0.0));
    let centre = body.pose.translation.vector;
    for k in 0..DIRECTIONS {
        let angle = k as f64 * std::f64::consts::TAU / DIRECTIONS as f64;
        let at = centre + (target_radius + robot_radius + step) * Vector2::new(angle.cos(), angle.sin());
        let query = RouteQuery {
            probe: &robot.probe,
            yaw: atamp_geometry::yaw_of(&robot.pose),
            from: Point2::from(robot.pose.translation.vector),
            to: Point2::from(at),
            area: &situation.scene.settings.area,
            resolution: step,
        };
        if route_exists(world, &query, |id, _| id != robot_id && id != target_id)? {
            return Ok(false);
        }
    }
    Ok(true)
}
