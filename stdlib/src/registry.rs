//! The registry: every builtin's stdlib name and the function that computes it.

use crate::builtins::{
    base_motion, carry, crossings, features, geometry2d, geometry3d, kinematics, obstruction, samplers,
};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::value::Value;

/// A builtin's implementation: arguments in the order of its signature, then keyword options.
pub type Function = fn(&mut Context<'_>, &[Value], &[(String, Value)]) -> Result<Value, BuiltinError>;

/// A registered builtin.
#[derive(Clone, Copy)]
pub struct Builtin {
    /// Its called name, `std/NAME`, as its `.atamp` module declares it.
    pub name: &'static str,
    /// The module that declares it.
    pub module: &'static str,
    /// Its implementation.
    pub function: Function,
}

impl std::fmt::Debug for Builtin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Builtin").field("name", &self.name).field("module", &self.module).finish()
    }
}

const fn builtin(name: &'static str, module: &'static str, function: Function) -> Builtin {
    Builtin { name, module, function }
}

const REGISTRY: &[Builtin] = &[
    builtin("std/distance", "std/geometry2d", geometry2d::distance),
    builtin("std/collision-free", "std/geometry2d", geometry2d::collision_free),
    builtin("std/leaves-free", "std/geometry2d", geometry2d::leaves_free),
    builtin("std/blocks-route", "std/geometry2d", geometry2d::blocks_route),
    builtin("std/count-between", "std/geometry2d", geometry2d::count_between),
    builtin("std/crossings", "std/geometry2d", crossings::crossings),
    builtin("std/base-round-trip", "std/geometry2d", base_motion::base_round_trip),
    builtin("std/base-to", "std/geometry2d", base_motion::base_to),
    builtin("std/base-visit", "std/geometry2d", base_motion::base_visit),
    builtin("std/base-path", "std/geometry2d", base_motion::base_path),
    builtin("std/base-carry", "std/geometry2d", carry::base_carry),
    builtin("std/carry-spot", "std/geometry2d", carry::carry_spot),
    builtin("std/obstructs-visit", "std/geometry2d", obstruction::obstructs_visit),
    builtin("std/obstructs-reach", "std/geometry2d", obstruction::obstructs_reach),
    builtin("std/leaves-visit", "std/geometry2d", obstruction::leaves_visit),
    builtin("std/path-length", "std/geometry2d", geometry2d::path_length),
    builtin("std/around", "std/geometry2d", geometry2d::around),
    builtin("std/room-floor", "std/geometry2d", geometry2d::room_floor),
    builtin("std/blocks-grasp", "std/geometry3d", kinematics::blocks_grasp),
    builtin("std/inside", "std/geometry3d", geometry3d::inside),
    builtin("std/arm-reach", "std/kinematics", kinematics::arm_reach),
    builtin("std/arm-visit", "std/kinematics", kinematics::arm_visit),
    builtin("std/ik-conf", "std/kinematics", kinematics::ik_conf),
    builtin("std/uniform-pose", "std/samplers", samplers::uniform_pose),
    builtin("std/near-pose", "std/samplers", samplers::near_pose),
    builtin("std/resting-pose", "std/samplers", samplers::resting_pose),
    builtin("std/facing-pose", "std/samplers", samplers::facing_pose),
    builtin("std/one-hot-type", "std/features", features::one_hot_type),
    builtin("std/one-hot-kind", "std/features", features::one_hot_kind),
    builtin("std/pose", "std/features", features::pose),
    builtin("std/position", "std/features", features::position),
    builtin("std/heading", "std/features", features::heading),
];

/// Every registered builtin.
pub fn registry() -> &'static [Builtin] {
    REGISTRY
}

/// The builtin called `name` (`std/NAME`, or `NAME` alone).
pub fn find(name: &str) -> Option<&'static Builtin> {
    let name = name.to_ascii_lowercase();
    REGISTRY.iter().find(|b| b.name == name || b.name.strip_prefix("std/") == Some(name.as_str()))
}

/// Calls the builtin named `name`.
pub fn call(
    name: &str,
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    let builtin = find(name).ok_or_else(|| BuiltinError::UnknownBuiltin(name.to_string()))?;
    (builtin.function)(context, arguments, options)
}
