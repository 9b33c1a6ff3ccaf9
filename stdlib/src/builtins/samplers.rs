//! `std/samplers`: poses drawn uniformly from regions, or near where a body is.

use atamp_geometry::Pose2;
use nalgebra::Translation2;
use rand::RngExt;

use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::Placement;
use crate::value::{Region, Value};

/// `(std/uniform-pose ?region)`: position uniform in the region, yaw uniform; spatial poses are
/// upright.
pub fn uniform_pose(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/uniform-pose";
    arity(NAME, arguments, 1)?;
    match &arguments[0] {
        Value::Region(Region::Planar(region)) => Ok(Value::Pose2(region.sample_pose(context.rng)?)),
        Value::Region(Region::Spatial(region)) => Ok(Value::Pose3(region.sample_pose(context.rng)?)),
        other => Err(wrong(NAME, 0, "a region", other)),
    }
}

/// `(std/facing-pose ?region ?target)`: a planar pose uniform in the planar `?region`, turned to
/// face body `?target` (a body of the floor or of space, by its position): where a robot stands
/// to work at a piece of furniture.
pub fn facing_pose(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/facing-pose";
    arity(NAME, arguments, 2)?;
    let Value::Region(Region::Planar(region)) = &arguments[0] else {
        return Err(wrong(NAME, 0, "a planar region", &arguments[0]));
    };
    let name = object(NAME, arguments, 1)?;
    let scene = context.scene;
    let target = match scene.placement(name)? {
        Placement::Planar(id) => scene.planar.body(id)?.pose.translation.vector,
        Placement::Spatial(id) => scene.spatial.body(id)?.pose.translation.vector.xy(),
    };
    let at = region.sample_point(context.rng)?;
    let towards = target - at.coords;
    Ok(Value::Pose2(atamp_geometry::pose2(at.x, at.y, towards.y.atan2(towards.x))))
}

/// How far above a floor `std/resting-pose` sets a body down (m): bodies touching count as
/// overlapping, so a body set exactly on a shelf would collide with it.
pub const RESTING_GAP: f64 = 0.001;

/// `(std/resting-pose ?o ?region)`: an upright pose of spatial body `?o` resting on a floor of
/// the spatial `?region`, [`RESTING_GAP`] above it, wholly over the floor at any yaw (its
/// footprint's reach from its axis is kept from the floor's edges), position and yaw uniform.
pub fn resting_pose(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/resting-pose";
    arity(NAME, arguments, 2)?;
    let name = object(NAME, arguments, 0)?;
    let Value::Region(Region::Spatial(region)) = &arguments[1] else {
        return Err(wrong(NAME, 1, "a region of space", &arguments[1]));
    };
    let scene = context.scene;
    // The body's extent about its own frame, upright: how far it reaches from its vertical
    // axis at any yaw, and how far below its origin its lowest point lies.
    let (low, high) = scene.upright_bounds(name)?;
    let reach = [low.x.abs(), high.x.abs()]
        .iter()
        .copied()
        .fold(0.0, f64::max)
        .hypot([low.y.abs(), high.y.abs()].iter().copied().fold(0.0, f64::max));
    Ok(Value::Pose3(region.sample_resting(reach, -low.z, RESTING_GAP, context.rng)?))
}

/// `(std/near-pose ?o ?radius ?region)`: a planar pose at most `?radius` metres from body
/// `?o`'s and inside `?region`, uniform over that part of the disk, with the body's own yaw: a
/// spot to carry the body to without turning it. Drawn by rejection from the disk; where a
/// thousand draws find none inside the region, the body's own pose.
pub fn near_pose(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/near-pose";
    arity(NAME, arguments, 3)?;
    let name = object(NAME, arguments, 0)?;
    let radius = match arguments[1] {
        Value::Real(r) if r.is_finite() && r >= 0.0 => r,
        _ => return Err(wrong(NAME, 1, "a distance of at least 0 (m)", &arguments[1])),
    };
    let Value::Region(Region::Planar(region)) = &arguments[2] else {
        return Err(wrong(NAME, 2, "a planar region", &arguments[2]));
    };
    let scene = context.scene;
    let id = scene.planar.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))?;
    let pose = scene.planar.body(id)?.pose;
    for _ in 0..1000 {
        // The square root of a uniform draw makes the density uniform over the disk's area.
        let distance = radius * context.rng.random_range(0.0..=1.0f64).sqrt();
        let angle = context.rng.random_range(0.0..std::f64::consts::TAU);
        let at = nalgebra::Point2::new(
            pose.translation.x + distance * angle.cos(),
            pose.translation.y + distance * angle.sin(),
        );
        if region.contains_point(&at) {
            return Ok(Value::Pose2(Pose2::from_parts(Translation2::new(at.x, at.y), pose.rotation)));
        }
    }
    Ok(Value::Pose2(pose))
}
