//! `std/features`: node features of graph featurisations.

use atamp_geometry::yaw_of;

use super::{arity, object};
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

/// `(std/pose ?x)`: (x, y, yaw) of a planar body; (x, y, z, roll, pitch, yaw) of a spatial one.
pub fn pose(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/pose";
    arity(NAME, arguments, 1)?;
    let scene = context.scene;
    Ok(Value::Vector(match scene.placement(object(NAME, arguments, 0)?)? {
        Placement::Planar(id) => {
            let pose = scene.planar.body(id)?.pose;
            vec![pose.translation.x, pose.translation.y, yaw_of(&pose)]
        }
        Placement::Spatial(id) => {
            let pose = scene.spatial.body(id)?.pose;
            let (roll, pitch, yaw) = pose.rotation.euler_angles();
            let t = pose.translation.vector;
            vec![t.x, t.y, t.z, roll, pitch, yaw]
        }
    }))
}
