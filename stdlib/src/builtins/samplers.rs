//! `std/samplers`: poses drawn uniformly from regions.

use super::{arity, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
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
