//! `std/kinematics`: inverse kinematics for a robot's gripper and arm motions to its solutions.

use atamp_geometry::Pose3;
use atamp_motion::space::ConfigurationSpace;
use atamp_motion::{plan, JointSpace, Obstacles, Outcome, PlannerOptions};
use atamp_robot::ik::random_configuration;
use atamp_robot::{solve_ik, IkTarget};
use nalgebra::{Translation3, UnitQuaternion};
use rand::RngExt;

use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::{Arm, Scene};
use crate::value::{Motion, MotionKind, Value};

/// The robot's arm, the chain base's pose in the world, and the target pose in the world: a pose
/// as given, or an object's position approached level, facing away from the chain base.
fn setup<'s>(
    builtin: &'static str,
    scene: &'s Scene,
    arguments: &[Value],
) -> Result<(&'s Arm, Pose3, Pose3, Obstacles), BuiltinError> {
    let robot = scene.robot(object(builtin, arguments, 0)?)?;
    let arm = robot
        .arm
        .as_ref()
        .ok_or_else(|| BuiltinError::MissingRobotPart { robot: robot.name.clone(), part: "arm" })?;
    let base = scene.base_pose3(&robot.name)? * arm.mount;
    let (target, obstacles) = match &arguments[1] {
        Value::Pose3(pose) => (*pose, Obstacles::all()),
        Value::Object(name) => {
            let id = scene.spatial.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.clone()))?;
            let position = scene.spatial.body(id)?.pose.translation.vector;
            let offset = position - base.translation.vector;
            let yaw = offset.y.atan2(offset.x);
            // The gripper reaches the item, so the item is not an obstacle of the reach.
            (
                Pose3::from_parts(
                    Translation3::from(position),
                    UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
                ),
                Obstacles::all().ignoring(id),
            )
        }
        other => return Err(wrong(builtin, 1, "an object or a `pose3`", other)),
    };
    Ok((arm, base, target, obstacles))
}

/// A collision-free IK solution for the target, from the arm's current configuration first and
/// then from random ones.
fn collision_free_ik(
    context: &mut Context<'_>,
    arm: &Arm,
    space: &JointSpace<'_>,
    base: &Pose3,
    target: &Pose3,
) -> Result<Option<Vec<f64>>, BuiltinError> {
    let goal = IkTarget::pose(&(base.inverse() * target));
    let settings = &context.scene.settings;
    for attempt in 0..settings.attempts {
        let initial =
            if attempt == 0 { arm.conf.clone() } else { random_configuration(space.limits(), context.rng) };
        let options = atamp_robot::IkOptions { restarts: 0, ..settings.ik.clone() };
        if let Some(q) = solve_ik(&arm.model, &arm.chain, &goal, &initial, &options, context.rng)? {
            if space.is_valid(&q)? {
                return Ok(Some(q));
            }
        }
    }
    Ok(None)
}

/// `(std/ik-conf ?robot ?target)`: an arm configuration within limits, collision-free (the robot
/// touching neither the world nor itself), with the gripper at the target.
pub fn ik_conf(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/ik-conf";
    arity(NAME, arguments, 2)?;
    let scene = context.scene;
    let (arm, base, target, obstacles) = setup(NAME, scene, arguments)?;
    let space =
        JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, scene.settings.resolution, obstacles)?
            .with_self_collision()?;
    Ok(collision_free_ik(context, arm, &space, &base, &target)?.map(Value::Conf).unwrap_or(Value::Nothing))
}

/// `(std/arm-reach ?robot ?target)`: a collision-free arm motion (touching neither the world nor
/// the robot itself) from the current configuration to an IK solution for the target.
pub fn arm_reach(
    context: &mut Context<'_>,
    arguments: &[Value],
    _: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/arm-reach";
    arity(NAME, arguments, 2)?;
    let scene = context.scene;
    let (arm, base, target, obstacles) = setup(NAME, scene, arguments)?;
    let space =
        JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, scene.settings.resolution, obstacles)?
            .with_self_collision()?;
    let Some(goal) = collision_free_ik(context, arm, &space, &base, &target)? else {
        return Ok(Value::Nothing);
    };
    let options = PlannerOptions { seed: context.rng.random(), ..scene.settings.planner.clone() };
    Ok(match plan(&space, &arm.conf, &goal, &options)? {
        Outcome::Solved(s) => Value::Motion(Motion { kind: MotionKind::Arm, path: s.path, length: s.length }),
        Outcome::Failed(..) => Value::Nothing,
    })
}
