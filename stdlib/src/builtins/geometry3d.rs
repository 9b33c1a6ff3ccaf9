//! `std/geometry3d`: containment in regions (grasp obstruction, an arm query, is in
//! [`super::kinematics`]).

use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::Placement;
use crate::value::{Region, Value};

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
