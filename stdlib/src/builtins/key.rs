//! The memo's keys and the one way pure builtins use the memo: [`call_key`] writes a builtin
//! call in a world as canonical bytes (no `Debug` text, reals as bit patterns), and
//! [`memoized`] answers from the scene's memo or computes once with the key's stable hash as
//! the seed.

use atamp_geometry::{Mobility, Pose2, Pose3, Region2, Region3};
use atamp_keys::{KeyBytes, KeyWriter};
use atamp_motion::PlannerOptions;
use atamp_robot::IkOptions;

use crate::context::Context;
use crate::error::BuiltinError;
use crate::memo::{Answer, CallKey};
use crate::scene::{Scene, Settings};
use crate::value::{MotionKind, Region, Value};

/// The key of calling `name` with `arguments` in `scene`: the name, every argument, every
/// planar and spatial body (name, class, mobility, pose, in world order), every robot (its name
/// and, with an arm, its configuration and mount) and the settings. Everything a pure builtin's
/// answer depends on but the scene's shapes and regions, which copies of a scene share.
pub fn call_key(scene: &Scene, name: &str, arguments: &[Value]) -> CallKey {
    call_key_unposed(scene, name, arguments, None)
}

/// As [`call_key`], but without the pose of the planar body called `unposed` (its name and
/// class stay in): the key of a question whose answer does not depend on where that body is,
/// such as a route of the robot from a pose the arguments give, on which the robot's own body
/// is never an obstacle. Such answers are then shared by every world that differs only there
/// (each candidate's robot, wherever its last motion left it).
pub fn call_key_unposed(scene: &Scene, name: &str, arguments: &[Value], unposed: Option<&str>) -> CallKey {
    let mut key = KeyBytes::new();
    key.write_str(name);
    key.write_usize(arguments.len());
    arguments.iter().for_each(|argument| write_value(&mut key, argument));
    write_world(&mut key, scene, unposed);
    write_settings(&mut key, &scene.settings);
    CallKey::new(key)
}

/// The key of a question whose answer depends on no body but those `arguments` give with
/// their poses: `name`, the arguments and the settings, without the world. So every world
/// where those bodies stand alike shares the answer (a body's footprint on a grid, say).
pub(crate) fn question_key(scene: &Scene, name: &str, arguments: &[Value]) -> CallKey {
    let mut key = KeyBytes::new();
    key.write_str(name);
    key.write_usize(arguments.len());
    arguments.iter().for_each(|argument| write_value(&mut key, argument));
    write_settings(&mut key, &scene.settings);
    CallKey::new(key)
}

/// The answer of a pure builtin: kept in the scene's memo, computed once per question and world
/// with the question's stable hash as its seed.
pub(crate) fn memoized(
    context: &mut Context<'_>,
    name: &str,
    arguments: &[Value],
    compute: impl FnOnce(&mut Context<'_>, u64) -> Result<Value, BuiltinError>,
) -> Result<Value, BuiltinError> {
    memoized_unposed(context, name, arguments, None, compute)
}

/// As [`memoized`], keyed by [`call_key_unposed`]: for answers that do not depend on where the
/// body `unposed` is.
pub(crate) fn memoized_unposed(
    context: &mut Context<'_>,
    name: &str,
    arguments: &[Value],
    unposed: Option<&str>,
    compute: impl FnOnce(&mut Context<'_>, u64) -> Result<Value, BuiltinError>,
) -> Result<Value, BuiltinError> {
    let key = call_key_unposed(context.scene, name, arguments, unposed);
    if let Some(Answer::Value(value)) = context.scene.memo.get(&key) {
        return Ok(value);
    }
    let value = compute(context, key.seed())?;
    context.scene.memo.put(key, Answer::Value(value.clone()));
    Ok(value)
}

/// A value, after a tag per variant so that values of different kinds never write alike.
fn write_value(key: &mut KeyBytes, value: &Value) {
    match value {
        Value::Object(name) => {
            key.write_u8(0);
            key.write_str(name);
        }
        Value::Real(x) => {
            key.write_u8(1);
            key.write_f64(*x);
        }
        Value::Bool(b) => {
            key.write_u8(2);
            key.write_bool(*b);
        }
        Value::Pose2(pose) => {
            key.write_u8(3);
            write_pose2(key, pose);
        }
        Value::Pose3(pose) => {
            key.write_u8(4);
            write_pose3(key, pose);
        }
        Value::Conf(conf) => {
            key.write_u8(5);
            key.write_f64s(conf);
        }
        Value::Region(region) => {
            key.write_u8(6);
            write_region(key, region);
        }
        Value::Type(name) => {
            key.write_u8(7);
            key.write_str(name);
        }
        Value::Word(word) => {
            key.write_u8(8);
            key.write_str(word);
        }
        Value::Motion(motion) => {
            key.write_u8(9);
            key.write_u8(match motion.kind {
                MotionKind::Base => 0,
                MotionKind::Arm => 1,
            });
            key.write_usize(motion.path.len());
            motion.path.iter().for_each(|conf| key.write_f64s(conf));
            key.write_f64(motion.length);
        }
        Value::Vector(values) => {
            key.write_u8(10);
            key.write_f64s(values);
        }
        Value::Nothing => key.write_u8(11),
    }
}

/// A planar pose as its exact parts, translation then the rotation's cosine and sine (not the
/// yaw, which `atan2` would round).
fn write_pose2(key: &mut KeyBytes, pose: &Pose2) {
    key.write_f64(pose.translation.x);
    key.write_f64(pose.translation.y);
    key.write_f64(pose.rotation.re);
    key.write_f64(pose.rotation.im);
}

/// A spatial pose as its exact parts: translation, then the unit quaternion's i, j, k, w.
fn write_pose3(key: &mut KeyBytes, pose: &Pose3) {
    let t = &pose.translation.vector;
    [t.x, t.y, t.z].iter().for_each(|x| key.write_f64(*x));
    let q = &pose.rotation.coords;
    [q.x, q.y, q.z, q.w].iter().for_each(|x| key.write_f64(*x));
}

fn write_region(key: &mut KeyBytes, region: &Region) {
    match region {
        Region::Planar(region) => {
            key.write_u8(0);
            write_region2(key, region);
        }
        Region::Spatial(region) => write_region3(key, region),
    }
}

/// A spatial region: a box after the tag 1 (the tag of spatial regions before unions), a
/// union after the tag 2 and its count.
fn write_region3(key: &mut KeyBytes, region: &Region3) {
    match region {
        Region3::Box { min, max } => {
            key.write_u8(1);
            [min.x, min.y, min.z, max.x, max.y, max.z].iter().for_each(|x| key.write_f64(*x));
        }
        Region3::Union(parts) => {
            key.write_u8(2);
            key.write_u64(parts.len() as u64);
            parts.iter().for_each(|part| write_region3(key, part));
        }
    }
}

fn write_region2(key: &mut KeyBytes, region: &Region2) {
    match region {
        Region2::Rect { min, max } => {
            key.write_u8(0);
            [min.x, min.y, max.x, max.y].iter().for_each(|x| key.write_f64(*x));
        }
        Region2::Disk { center, radius } => {
            key.write_u8(1);
            [center.x, center.y, *radius].iter().for_each(|x| key.write_f64(*x));
        }
        Region2::Union(parts) => {
            key.write_u8(2);
            key.write_u64(parts.len() as u64);
            parts.iter().for_each(|part| write_region2(key, part));
        }
    }
}

fn write_mobility(key: &mut KeyBytes, mobility: Mobility) {
    key.write_u8(match mobility {
        Mobility::Fixed => 0,
        Mobility::Movable => 1,
    });
}

/// Every body of both worlds and every robot's arm, each list after its length; the planar
/// body `unposed` without its pose (a tag says whether a pose follows).
fn write_world(key: &mut KeyBytes, scene: &Scene, unposed: Option<&str>) {
    key.write_usize(scene.planar.len());
    for (_, body) in scene.planar.bodies() {
        key.write_str(&body.name);
        key.write_str(&body.class);
        write_mobility(key, body.mobility);
        let posed = unposed != Some(body.name.as_str());
        key.write_bool(posed);
        if posed {
            write_pose2(key, &body.pose);
        }
    }
    key.write_usize(scene.spatial.len());
    for (_, body) in scene.spatial.bodies() {
        key.write_str(&body.name);
        key.write_str(&body.class);
        write_mobility(key, body.mobility);
        write_pose3(key, &body.pose);
    }
    key.write_usize(scene.robots.len());
    for robot in &scene.robots {
        key.write_str(&robot.name);
        key.write_bool(robot.arm.is_some());
        if let Some(arm) = &robot.arm {
            key.write_f64s(&arm.conf);
            write_pose3(key, &arm.mount);
            // What the gripper holds changes the base's footprint (a robot without an arm holds
            // nothing, and its keys stay as they were).
            key.write_bool(robot.holding.is_some());
            if let Some((item, grip)) = &robot.holding {
                key.write_str(item);
                write_pose3(key, grip);
            }
        }
    }
}

/// Every setting a builtin reads. The planner's seed is left out: the key's own hash replaces
/// it. The time limit is in: it only ends a solve, but a solve it ends answers differently.
fn write_settings(key: &mut KeyBytes, settings: &Settings) {
    // Destructured in full, so that a new setting fails to compile here until it is keyed. The
    // arm's resolution, its approach, its lift and the deferral of arm paths are read by no memoized
    // builtin (arm motions and IK are not memoized).
    let Settings {
        area,
        resolution,
        arm_resolution: _,
        route_resolution,
        planner,
        ik,
        approach: _,
        lift: _,
        attempts,
        defer_arm_paths: _,
        arm_iterations: _,
    } = settings;
    // `lazy` is not keyed: the settings' planner never sets it (arm paths set it themselves,
    // always), and keying it would move every key's seed, and with it every memoised drive.
    let PlannerOptions {
        seed: _,
        goal_bias,
        step_size,
        max_iterations,
        time_limit,
        shortcut_iterations,
        lazy: _,
    } = planner;
    write_region2(key, area);
    [*resolution, *route_resolution, *goal_bias, *step_size].iter().for_each(|x| key.write_f64(*x));
    key.write_usize(*max_iterations);
    key.write_u64(u64::try_from(time_limit.as_nanos()).unwrap_or(u64::MAX));
    key.write_usize(*shortcut_iterations);
    let IkOptions { damping, max_iterations, restarts, position_tolerance, orientation_tolerance, max_step } =
        ik;
    key.write_f64(*damping);
    key.write_usize(*max_iterations);
    key.write_usize(*restarts);
    // Where two retired settings of the gripper-cast obstruction test stood (its standoff, 0.3 m,
    // and its approach directions, 8): their values are kept, so that every key, and the seed of
    // every memoised drive it gives, stays what it was.
    [*position_tolerance, *orientation_tolerance, *max_step, RETIRED_STANDOFF]
        .iter()
        .for_each(|x| key.write_f64(*x));
    key.write_usize(RETIRED_APPROACH_DIRECTIONS);
    key.write_usize(*attempts);
}

/// The value the retired `standoff` setting always had (m), still written into keys.
const RETIRED_STANDOFF: f64 = 0.3;
/// The value the retired `approach_directions` setting always had, still written into keys.
const RETIRED_APPROACH_DIRECTIONS: usize = 8;
