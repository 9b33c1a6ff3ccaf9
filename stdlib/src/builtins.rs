//! The builtins, one file per stdlib module, and the argument readers they share.

pub mod base_motion;
pub mod carry;
pub mod crossings;
mod drive;
pub mod features;
pub mod geometry2d;
pub mod geometry3d;
mod grid;
pub mod key;
pub mod kinematics;
pub mod obstruction;
pub mod samplers;

use nalgebra::Vector3;

use crate::error::BuiltinError;
use crate::scene::{Placement, Scene};
use crate::value::Value;

/// Checks the number of arguments.
pub(crate) fn arity(builtin: &'static str, arguments: &[Value], expected: usize) -> Result<(), BuiltinError> {
    if arguments.len() == expected {
        Ok(())
    } else {
        Err(BuiltinError::BadArguments {
            builtin,
            problem: format!("expected {expected} arguments, got {}", arguments.len()),
        })
    }
}

/// The number option `key` of a call: `default` when the call does not give it; when it gives
/// something `valid` refuses, an error saying it must be `expected` ("a distance of at least 0
/// (m)").
pub(crate) fn number_option(
    builtin: &'static str,
    options: &[(String, Value)],
    key: &str,
    default: f64,
    valid: impl Fn(f64) -> bool,
    expected: &str,
) -> Result<f64, BuiltinError> {
    match options.iter().find(|(name, _)| name == key) {
        None => Ok(default),
        Some((_, Value::Real(x))) if valid(*x) => Ok(*x),
        Some((_, other)) => Err(BuiltinError::BadArguments {
            builtin,
            problem: format!("`:{key}` must be {expected}, not {}", other.kind_word()),
        }),
    }
}

/// The error for an argument of the wrong kind.
pub(crate) fn wrong(builtin: &'static str, index: usize, expected: &str, got: &Value) -> BuiltinError {
    BuiltinError::BadArguments {
        builtin,
        problem: format!("argument {} must be {expected}, not {}", index + 1, got.kind_word()),
    }
}

/// The object named by argument `index`.
pub(crate) fn object<'v>(
    builtin: &'static str,
    arguments: &'v [Value],
    index: usize,
) -> Result<&'v str, BuiltinError> {
    match &arguments[index] {
        Value::Object(name) => Ok(name),
        other => Err(wrong(builtin, index, "an object", other)),
    }
}

/// A reference point: an object's position (planar bodies at z = 0) or a pose's translation,
/// and whether it lies in the plane.
pub(crate) fn reference_point(
    builtin: &'static str,
    scene: &Scene,
    arguments: &[Value],
    index: usize,
) -> Result<(Vector3<f64>, bool), BuiltinError> {
    match &arguments[index] {
        Value::Object(name) => match scene.placement(name)? {
            Placement::Planar(id) => {
                let t = scene.planar.body(id)?.pose.translation;
                Ok((Vector3::new(t.x, t.y, 0.0), true))
            }
            Placement::Spatial(id) => Ok((scene.spatial.body(id)?.pose.translation.vector, false)),
        },
        Value::Pose2(pose) => Ok((Vector3::new(pose.translation.x, pose.translation.y, 0.0), true)),
        Value::Pose3(pose) => Ok((pose.translation.vector, false)),
        other => Err(wrong(builtin, index, "an object or a pose", other)),
    }
}
