//! `std/geometry3d`: grasp obstruction and containment in regions.

use atamp_geometry::{Pose3, Probe, Spatial};
use nalgebra::{Translation3, UnitQuaternion, Vector3};

use super::{arity, number_option, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::Placement;
use crate::value::{Region, Value};

/// `(std/blocks-grasp ?robot ?item ?obstacle)`: the robot's gripper, moved straight at the item
/// from `standoff` away along each of `approach_directions` horizontal directions, reaches it
/// untouched by anything but `?obstacle` from some direction, and `?obstacle` is in the way from
/// every such direction. Each approach is one shape cast, so the answer is exact for the gripper
/// shape and the directions tried. The approach is at the item's centre, or with `:below-top D`
/// at the grasp `std/arm-visit` makes, D m below the item's top.
pub fn blocks_grasp(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/blocks-grasp";
    arity(NAME, arguments, 3)?;
    let at_least = |d: f64| d.is_finite() && d >= 0.0;
    let below_top = options
        .iter()
        .any(|(key, _)| key == "below-top")
        .then(|| number_option(NAME, options, "below-top", 0.0, at_least, "a distance of at least 0 (m)"))
        .transpose()?;
    let scene = context.scene;
    let robot = scene.robot(object(NAME, arguments, 0)?)?;
    let arm = robot
        .arm
        .as_ref()
        .ok_or_else(|| BuiltinError::MissingRobotPart { robot: robot.name.clone(), part: "arm" })?;
    let find = |index: usize| -> Result<_, BuiltinError> {
        let name = object(NAME, arguments, index)?;
        scene.spatial.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
    };
    let (item, obstacle) = (find(1)?, find(2)?);
    let gripper = Probe::<Spatial>::new(&arm.gripper)?;
    let raised = match below_top {
        Some(d) => super::kinematics::top_above_origin(scene, object(NAME, arguments, 1)?)? - d,
        None => 0.0,
    };
    let centre = scene.spatial.body(item)?.pose.translation.vector + Vector3::z() * raised;
    let standoff = scene.settings.standoff;
    let directions = scene.settings.approach_directions.max(1);
    let (mut open, mut all_blocked) = (false, true);
    for k in 0..directions {
        let yaw = std::f64::consts::TAU * k as f64 / directions as f64;
        let direction = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
        let start = Pose3::from_parts(
            Translation3::from(centre - standoff * direction),
            UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        );
        let Some((_, reach)) =
            scene.spatial.cast(&gripper, &start, &direction, standoff, |id, _| id == item)?
        else {
            continue;
        };
        let in_the_way = |keep: &dyn Fn(atamp_geometry::BodyId) -> bool| -> Result<bool, BuiltinError> {
            Ok(scene.spatial.cast(&gripper, &start, &direction, reach, |id, _| keep(id))?.is_some())
        };
        if in_the_way(&|id| id != item && id != obstacle)? {
            continue;
        }
        open = true;
        all_blocked &= in_the_way(&|id| id == obstacle)?;
    }
    Ok(Value::Bool(open && all_blocked))
}

/// `(std/inside ?o ?region)`: the body lies entirely in the region (of its own world).
pub fn inside(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/inside";
    arity(NAME, arguments, 2)?;
    let scene = context.scene;
    let name = object(NAME, arguments, 0)?;
    let inside = match (&arguments[1], scene.placement(name)?) {
        (Value::Region(Region::Planar(region)), Placement::Planar(id)) => {
            let body = scene.planar.body(id)?;
            region.contains_shape(&body.probe, &body.pose)
        }
        (Value::Region(Region::Spatial(region)), _) => {
            let id = scene.spatial.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))?;
            let body = scene.spatial.body(id)?;
            region.contains_shape(&body.probe, &body.pose)
        }
        (other, _) => return Err(wrong(NAME, 1, "a region of the object's world", other)),
    };
    Ok(Value::Bool(inside))
}
