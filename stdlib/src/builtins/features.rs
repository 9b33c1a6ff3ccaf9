//! `std/features`: node features of graph featurisations.

use atamp_geometry::yaw_of;

use super::{arity, number_option, object};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::Placement;
use crate::value::Value;

fn one_hot(builtin: &'static str, context: &Context<'_>, arguments: &[Value]) -> Result<Value, BuiltinError> {
    arity(builtin, arguments, 1)?;
    let scene = context.scene;
    let class = match scene.placement(object(builtin, arguments, 0)?)? {
        Placement::Planar(id) => &scene.planar.body(id)?.class,
        Placement::Spatial(id) => &scene.spatial.body(id)?.class,
    };
    Ok(Value::Vector(scene.classes.iter().map(|c| if c == class { 1.0 } else { 0.0 }).collect()))
}

/// `(std/one-hot-type ?x)`: one column per class of the scene, 1 for the object's.
pub fn one_hot_type(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    one_hot("std/one-hot-type", context, arguments)
}

/// `(std/one-hot-kind ?x)`: as `one-hot-type`.
pub fn one_hot_kind(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    one_hot("std/one-hot-kind", context, arguments)
}

/// `(std/pose ?x)`: (x, y, yaw) of a planar body; (x, y, z, roll, pitch, yaw) of a spatial one,
/// and of a robot base in a spatial scene (on the floor, upright).
pub fn pose(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/pose";
    arity(NAME, arguments, 1)?;
    let scene = context.scene;
    let name = object(NAME, arguments, 0)?;
    // In a spatial scene every pose has six columns: a body in space (furniture, which has a
    // footprint on the floor too, included) by its solid, a robot's base on the floor upright.
    if let Some(id) = scene.spatial.find(name) {
        let pose = scene.spatial.body(id)?.pose;
        let (roll, pitch, yaw) = pose.rotation.euler_angles();
        let t = pose.translation.vector;
        return Ok(Value::Vector(vec![t.x, t.y, t.z, roll, pitch, yaw]));
    }
    let Placement::Planar(id) = scene.placement(name)? else {
        return Err(BuiltinError::UnknownObject(name.to_string()));
    };
    let pose = scene.planar.body(id)?.pose;
    let (x, y, yaw) = (pose.translation.x, pose.translation.y, yaw_of(&pose));
    Ok(Value::Vector(if scene.spatial.is_empty() { vec![x, y, yaw] } else { vec![x, y, 0.0, 0.0, 0.0, yaw] }))
}

/// `(std/position ?x)`: (x, y) of a planar body; (x, y, z) of a spatial one.
pub fn position(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/position";
    arity(NAME, arguments, 1)?;
    let scene = context.scene;
    Ok(Value::Vector(match scene.placement(object(NAME, arguments, 0)?)? {
        Placement::Planar(id) => {
            let t = scene.planar.body(id)?.pose.translation;
            vec![t.x, t.y]
        }
        Placement::Spatial(id) => {
            let t = scene.spatial.body(id)?.pose.translation.vector;
            vec![t.x, t.y, t.z]
        }
    }))
}

/// The largest `:symmetry` a heading takes: a body that looks the same under more rotations
/// than this is as good as round.
const MAX_SYMMETRY: f64 = 12.0;

/// What `:symmetry` must be, for its error: written out once rather than formatted on every
/// call (featurisation calls this for every node of every state preparation tries).
const SYMMETRY_RANGE: &str = "a whole number from 1 to 12";

/// `(std/heading ?x :symmetry K)`: (cos K·yaw, sin K·yaw) of the body's yaw about the vertical.
/// A body that looks the same turned by 360°/K (a square block: K = 4) gets the same columns in
/// every such pose, and nearby headings get nearby columns: raw yaw is neither (a square at
/// 89° and at −1° is one shape, yet far apart as numbers, and yaw jumps at ±180°).
pub fn heading(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/heading";
    arity(NAME, arguments, 1)?;
    let whole = |k: f64| k.fract() == 0.0 && (1.0..=MAX_SYMMETRY).contains(&k);
    let symmetry = number_option(NAME, options, "symmetry", 1.0, whole, SYMMETRY_RANGE)?;
    let scene = context.scene;
    let yaw = match scene.placement(object(NAME, arguments, 0)?)? {
        Placement::Planar(id) => yaw_of(&scene.planar.body(id)?.pose),
        Placement::Spatial(id) => scene.spatial.body(id)?.pose.rotation.euler_angles().2,
    };
    Ok(Value::Vector(vec![(symmetry * yaw).cos(), (symmetry * yaw).sin()]))
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_symmetry_range_names_the_largest_symmetry() {
        assert!(super::SYMMETRY_RANGE.ends_with(&format!("to {}", super::MAX_SYMMETRY)));
    }
}
