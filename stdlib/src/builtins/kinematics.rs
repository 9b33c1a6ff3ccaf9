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

/// How a `pose3` target is taken: as given, or as a position the gripper approaches level.
#[derive(Clone, Copy, PartialEq)]
enum PoseTarget {
    AsGiven,
    Level,
}

/// Where on an item the gripper closes: `:below-top D` puts the grasp D m below the item's top
/// (a short item grasped at its centre would bring the wrist down onto its shelf); for a pose
/// target, `:holding ?i` names the item held, so the gripper stands where that grasp of it puts
/// the item at the pose. Without them the grasp is at the item's origin.
#[derive(Clone, Debug, Default)]
struct Grasp {
    below_top: Option<f64>,
    holding: Option<String>,
}

impl Grasp {
    fn of(builtin: &'static str, options: &[(String, Value)]) -> Result<Grasp, BuiltinError> {
        let mut grasp = Grasp::default();
        for (key, value) in options {
            match (key.as_str(), value) {
                ("below-top", Value::Real(d)) if d.is_finite() && *d >= 0.0 => grasp.below_top = Some(*d),
                ("holding", Value::Object(name)) => grasp.holding = Some(name.clone()),
                (key, value) => {
                    return Err(BuiltinError::BadArguments {
                        builtin,
                        problem: format!("`:{key}` takes a distance of at least 0 (`:below-top`) or an object (`:holding`), not {}", value.kind_word()),
                    })
                }
            }
        }
        Ok(grasp)
    }

    /// How far above the item's origin the gripper closes.
    fn height(&self, scene: &Scene, item: &str) -> Result<f64, BuiltinError> {
        let Some(below_top) = self.below_top else { return Ok(0.0) };
        Ok(top_above_origin(scene, item)? - below_top)
    }
}

/// How far an upright spatial body's top lies above its origin.
pub(crate) fn top_above_origin(scene: &Scene, name: &str) -> Result<f64, BuiltinError> {
    Ok(scene.upright_bounds(name)?.1.z)
}

/// The arm's joint space at `base`, among the scene's solids but `obstacles` leaves out and
/// the robot itself, checked at the arm's resolution.
fn arm_space<'s>(
    arm: &'s Arm,
    base: Pose3,
    scene: &'s Scene,
    obstacles: Obstacles,
) -> Result<JointSpace<'s>, BuiltinError> {
    let resolution = scene.settings.arm_resolution;
    Ok(JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, resolution, obstacles)?
        .with_self_collision()?)
}

/// The robot's arm, the chain base's pose in the world, and the target pose in the world: an
/// object's position approached level, facing away from the chain base; a pose as given, or
/// its position approached so where `poses` says.
fn setup<'s>(
    builtin: &'static str,
    scene: &'s Scene,
    arguments: &[Value],
    poses: PoseTarget,
    grasp: &Grasp,
) -> Result<(&'s Arm, Pose3, Pose3, Obstacles), BuiltinError> {
    let robot = scene.robot(object(builtin, arguments, 0)?)?;
    let arm = robot
        .arm
        .as_ref()
        .ok_or_else(|| BuiltinError::MissingRobotPart { robot: robot.name.clone(), part: "arm" })?;
    let base = scene.base_pose3(&robot.name)? * arm.mount;
    // A position approached level: the gripper's x axis horizontal, pointing away from the
    // chain base.
    let level = |position: nalgebra::Vector3<f64>| {
        let offset = position - base.translation.vector;
        let yaw = offset.y.atan2(offset.x);
        Pose3::from_parts(Translation3::from(position), UnitQuaternion::from_euler_angles(0.0, 0.0, yaw))
    };
    let (target, obstacles) = match &arguments[1] {
        Value::Pose3(pose) if poses == PoseTarget::AsGiven => (*pose, Obstacles::all()),
        Value::Pose3(pose) => {
            let raised = match &grasp.holding {
                Some(item) => grasp.height(scene, item)?,
                None => 0.0,
            };
            (level(pose.translation.vector + nalgebra::Vector3::z() * raised), Obstacles::all())
        }
        Value::Object(name) => {
            let id = scene.spatial.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.clone()))?;
            let at = scene.spatial.body(id)?.pose.translation.vector
                + nalgebra::Vector3::z() * grasp.height(scene, name)?;
            // The gripper reaches the item, so the item is not an obstacle of the reach.
            (level(at), Obstacles::all().ignoring(id))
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
    let (arm, base, target, obstacles) =
        setup(NAME, scene, arguments, PoseTarget::AsGiven, &Grasp::default())?;
    let space = arm_space(arm, base, scene, obstacles)?;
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
    reach(NAME, context, arguments, PoseTarget::AsGiven, &Grasp::default())
}

/// `(std/arm-visit ?robot ?target)`: an arm motion from the current configuration to the target
/// and back, as a pick or a place makes it: to an IK solution placing the gripper at an
/// object's or a pose's position approached level, facing away from the arm's base (so that a
/// placed item's own yaw is no constraint), then back along the same path. Its length is both
/// ways. `:below-top` and `:holding` say where on the item the gripper closes ([`Grasp`]).
pub fn arm_visit(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/arm-visit";
    arity(NAME, arguments, 2)?;
    let grasp = Grasp::of(NAME, options)?;
    Ok(match reach(NAME, context, arguments, PoseTarget::Level, &grasp)? {
        Value::Motion(mut motion) => {
            let back: Vec<Vec<f64>> = motion.path.iter().rev().skip(1).cloned().collect();
            motion.path.extend(back);
            motion.length *= 2.0;
            Value::Motion(motion)
        }
        other => other,
    })
}

/// A collision-free arm motion from the current configuration to an IK solution for the target.
fn reach(
    name: &'static str,
    context: &mut Context<'_>,
    arguments: &[Value],
    poses: PoseTarget,
    grasp: &Grasp,
) -> Result<Value, BuiltinError> {
    let scene = context.scene;
    let (arm, base, target, obstacles) = setup(name, scene, arguments, poses, grasp)?;
    let space = arm_space(arm, base, scene, obstacles)?;
    let Some(goal) = collision_free_ik(context, arm, &space, &base, &target)? else {
        return Ok(Value::Nothing);
    };
    let options = PlannerOptions { seed: context.rng.random(), ..scene.settings.planner.clone() };
    Ok(match plan(&space, &arm.conf, &goal, &options)? {
        Outcome::Solved(s) => Value::Motion(Motion { kind: MotionKind::Arm, path: s.path, length: s.length }),
        Outcome::Failed(..) => Value::Nothing,
    })
}
