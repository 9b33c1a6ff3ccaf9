//! `std/geometry2d`: distances, free placements, route obstruction, counts between bodies, base
//! motions and their length, and planar regions.

use atamp_geometry::route::{route_exists, RouteQuery};
use atamp_geometry::sweep::count_between as count_bodies_between;
use atamp_geometry::{yaw_of, Body, BodyId, Dimension, Mobility, Planar, Pose3, Probe, Region2, Spatial};
use nalgebra::Point2;

use super::{arity, number_option, object, reference_point, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::{Placement, Scene};
use crate::value::{Region, Value};

/// `(std/distance ?a ?b)`: between reference points; in the plane when both are planar, else in
/// space with planar bodies on the floor.
pub fn distance(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/distance";
    arity(NAME, arguments, 2)?;
    let (a, a_planar) = reference_point(NAME, context.scene, arguments, 0)?;
    let (b, b_planar) = reference_point(NAME, context.scene, arguments, 1)?;
    let d = if a_planar && b_planar { (a.xy() - b.xy()).norm() } else { (a - b).norm() };
    Ok(Value::Real(d))
}

/// `(std/collision-free ?o ?p)`: body `?o` placed at `?p` overlaps no other body.
pub fn collision_free(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/collision-free";
    arity(NAME, arguments, 2)?;
    let scene = context.scene;
    let name = object(NAME, arguments, 0)?;
    let free = match (&arguments[1], scene.placement(name)?) {
        // Bodies nearer than a motion check's contact distance count as touching: a robot set
        // down that close to a block could not drive away from it.
        (Value::Pose2(pose), Placement::Planar(id)) => {
            // A robot holding an item covers the item's footprint too, as it drives.
            let carrying = scene.robots.iter().any(|r| r.name == name && r.holding.is_some());
            let owned = if carrying { Some(Probe::new(&scene.base_shape(name)?)?) } else { None };
            let probe = match &owned {
                Some(probe) => probe,
                None => &scene.planar.body(id)?.probe,
            };
            scene.planar.within(probe, pose, atamp_motion::se2::CONTACT, |other, _| other != id)?.is_empty()
        }
        (Value::Pose3(pose), _) => {
            let id = scene.spatial.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))?;
            scene.spatial.is_free(&scene.spatial.body(id)?.probe, pose, |other, _| other != id)?
        }
        (other, _) => return Err(wrong(NAME, 1, "a pose of the object's world", other)),
    };
    Ok(Value::Bool(free))
}

/// `(std/leaves-free ?o ?p ?r ?q)`: body `?o` placed at `?p` touches no other body, nor body
/// `?r` were it at `?q`: a free spot that also keeps a pose clear for another body (a robot's
/// home, where it must return).
pub fn leaves_free(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/leaves-free";
    arity(NAME, arguments, 4)?;
    let Value::Bool(free) = collision_free(context, &arguments[..2], options)? else {
        return Err(wrong(NAME, 1, "a planar pose", &arguments[1]));
    };
    let scene = context.scene;
    let (Value::Pose2(p), Value::Pose2(q)) = (&arguments[1], &arguments[3]) else {
        return Err(wrong(NAME, 3, "a `pose2`", &arguments[3]));
    };
    let body = scene.planar.body(scene.planar.find(object(NAME, arguments, 0)?).ok_or_else(|| {
        BuiltinError::UnknownObject(object(NAME, arguments, 0).unwrap_or("?").to_string())
    })?)?;
    let other_name = object(NAME, arguments, 2)?;
    let other = scene.planar.body(
        scene.planar.find(other_name).ok_or_else(|| BuiltinError::UnknownObject(other_name.to_string()))?,
    )?;
    let apart =
        Planar::distance(body.probe.collider(), p, other.probe.collider(), q)? >= atamp_motion::se2::CONTACT;
    Ok(Value::Bool(free && apart))
}

/// The scene's one robot, for builtins whose signature names none.
pub(crate) fn the_robot(scene: &Scene, builtin: &'static str) -> Result<String, BuiltinError> {
    match scene.robots.as_slice() {
        [robot] => Ok(robot.name.clone()),
        robots => Err(BuiltinError::BadArguments {
            builtin,
            problem: format!("needs a scene with one robot, not {}", robots.len()),
        }),
    }
}

/// `(std/blocks-route ?from ?target ?obstacle)`: a route for the robot's footprint from `?from`
/// to `?target` exists without `?obstacle` and none exists with it. Routes are searched on a grid
/// at the robot's heading (see `atamp_geometry::route`); the robot, the target and `?from` (when
/// an object) are not obstacles.
pub fn blocks_route(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/blocks-route";
    arity(NAME, arguments, 3)?;
    let scene = context.scene;
    let robot = the_robot(scene, NAME)?;
    let robot_id = scene.planar.find(&robot).ok_or_else(|| BuiltinError::UnknownObject(robot.clone()))?;
    let (from, _) = reference_point(NAME, scene, arguments, 0)?;
    let (to, _) = reference_point(NAME, scene, arguments, 1)?;
    let target = scene.planar.find(object(NAME, arguments, 1)?);
    let from_object = match &arguments[0] {
        Value::Object(name) => scene.planar.find(name),
        _ => None,
    };
    let obstacle_name = object(NAME, arguments, 2)?;
    let obstacle = scene
        .planar
        .find(obstacle_name)
        .ok_or_else(|| BuiltinError::UnknownObject(obstacle_name.to_string()))?;
    let robot_body = scene.planar.body(robot_id)?;
    let query = RouteQuery {
        probe: &robot_body.probe,
        yaw: yaw_of(&robot_body.pose),
        from: Point2::new(from.x, from.y),
        to: Point2::new(to.x, to.y),
        area: &scene.settings.area,
        resolution: scene.settings.route_resolution,
    };
    let passable = |id: BodyId| id == robot_id || Some(id) == target || Some(id) == from_object;
    let open_without = route_exists(&scene.planar, &query, |id, _| !passable(id) && id != obstacle)?;
    let blocked = open_without && !route_exists(&scene.planar, &query, |id, _| !passable(id))?;
    Ok(Value::Bool(blocked))
}

/// `(std/count-between ?a ?b ?kind :ignore same-class :clearance R)`: movable bodies of `?kind`
/// (or a subtype) on the segment between the two bodies' reference points, or within R of it.
/// An edge with a fixed end (furniture, not a robot) counts none: a cabinet has no one point
/// that items lie between, and the paper's edge feature is zero for fixed bodies.
pub fn count_between(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/count-between";
    arity(NAME, arguments, 3)?;
    let scene = context.scene;
    let kind = match &arguments[2] {
        Value::Type(t) | Value::Word(t) | Value::Object(t) => t.as_str(),
        other => return Err(wrong(NAME, 2, "a type name", other)),
    };
    let same_class = options.iter().any(|(key, value)| {
        key == "ignore" && matches!(value, Value::Word(w) | Value::Type(w) if w == "same-class")
    });
    let at_least = |r: f64| r.is_finite() && r >= 0.0;
    let clearance = number_option(NAME, options, "clearance", 0.0, at_least, "a distance of at least 0 (m)")?;
    let names = [object(NAME, arguments, 0)?, object(NAME, arguments, 1)?];
    let (a, b) = (scene.placement(names[0])?, scene.placement(names[1])?);
    if is_fixed(scene, names[0], a)? || is_fixed(scene, names[1], b)? {
        return Ok(Value::Real(0.0));
    }
    let count = match (a, b) {
        (Placement::Planar(a), Placement::Planar(b)) => {
            let skipped = [scene.planar.body(a)?.class.clone(), scene.planar.body(b)?.class.clone()];
            count_bodies_between(&scene.planar, a, b, clearance, |_, body| {
                scene.is_a(&body.class, kind) && !(same_class && skipped.contains(&body.class))
            })?
        }
        (Placement::Spatial(a), Placement::Spatial(b)) => {
            let skipped = [scene.spatial.body(a)?.class.clone(), scene.spatial.body(b)?.class.clone()];
            count_bodies_between(&scene.spatial, a, b, clearance, |_, body| {
                scene.is_a(&body.class, kind) && !(same_class && skipped.contains(&body.class))
            })?
        }
        (Placement::Planar(column), Placement::Spatial(body))
        | (Placement::Spatial(body), Placement::Planar(column)) => {
            count_mixed(scene, column, body, kind, same_class, clearance)?
        }
    };
    Ok(Value::Real(count as f64))
}

/// Whether the body at `placement` is furniture: fixed, and not a robot's base.
fn is_fixed(scene: &Scene, name: &str, placement: Placement) -> Result<bool, BuiltinError> {
    let mobility = match placement {
        Placement::Planar(id) => scene.planar.body(id)?.mobility,
        Placement::Spatial(id) => scene.spatial.body(id)?.mobility,
    };
    Ok(mobility == Mobility::Fixed && !scene.robots.iter().any(|robot| robot.name == name))
}

/// A planar body (a robot's base) and a spatial one (an item on a shelf): count in space along
/// the level segment at the spatial body's height, the planar body standing for its whole
/// upright column. So a robot's edge to an item counts the items between the two as the arm's
/// side approach meets them, whichever shelf the item stands on.
fn count_mixed(
    scene: &Scene,
    planar: BodyId,
    spatial: BodyId,
    kind: &str,
    same_class: bool,
    clearance: f64,
) -> Result<usize, BuiltinError> {
    let (column, body) = (scene.planar.body(planar)?, scene.spatial.body(spatial)?);
    let to = body.pose.translation.vector;
    let from = nalgebra::Vector3::new(column.pose.translation.x, column.pose.translation.y, to.z);
    let skipped = [column.class.as_str(), body.class.as_str()];
    let wanted = |id: BodyId, other: &Body<Spatial>| {
        id != spatial
            && other.is_movable()
            && scene.is_a(&other.class, kind)
            && !(same_class && skipped.contains(&other.class.as_str()))
    };
    let segment = Probe::segment(&from, &to);
    let hits = match clearance > 0.0 {
        true => scene.spatial.within(&segment, &Pose3::identity(), clearance, wanted)?,
        false => scene.spatial.collisions(&segment, &Pose3::identity(), wanted)?,
    };
    Ok(hits.len())
}

/// `(std/path-length)`: the length of the motion the action planned.
pub fn path_length(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    arity("std/path-length", arguments, 0)?;
    context.motion.map(|m| Value::Real(m.length)).ok_or(BuiltinError::NoMotion)
}

/// `(std/around ?o ?radius)`: the disk of `?radius` around the body's reference point.
pub fn around(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/around";
    arity(NAME, arguments, 2)?;
    let (centre, _) = reference_point(NAME, context.scene, arguments, 0)?;
    let Value::Real(radius) = arguments[1] else { return Err(wrong(NAME, 1, "a number", &arguments[1])) };
    Ok(Value::Region(Region::Planar(Region2::Disk { center: Point2::new(centre.x, centre.y), radius })))
}

/// `(std/room-floor ?room)`: the region the scene names after the room, else the bounds of the
/// room's footprint in the planar world.
pub fn room_floor(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/room-floor";
    arity(NAME, arguments, 1)?;
    let scene = context.scene;
    let room = object(NAME, arguments, 0)?;
    if let Some(region) = scene.regions.get(room) {
        return Ok(Value::Region(region.clone()));
    }
    let id = scene.planar.find(room).ok_or_else(|| BuiltinError::UnknownObject(room.to_string()))?;
    let body = scene.planar.body(id)?;
    let (min, max) = Planar::bounds_corners(&body.probe.bounds(&body.pose));
    Ok(Value::Region(Region::Planar(Region2::Rect { min: Point2::from(min), max: Point2::from(max) })))
}
