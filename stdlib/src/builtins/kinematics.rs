//! `std/kinematics`: inverse kinematics for a robot's gripper, arm motions to its solutions, and
//! grasp obstruction decided by the arm's approach.

use atamp_geometry::Pose3;
use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::{plan, JointSpace, Obstacles, Outcome, PlannerOptions};
use atamp_robot::ik::random_configuration;
use atamp_robot::{solve_ik, IkTarget};
use nalgebra::{Translation3, UnitQuaternion};
use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::key::memoized;
use super::{arity, object, wrong};
use crate::context::Context;
use crate::error::BuiltinError;
use crate::scene::{Arm, Scene, SceneRobot};
use crate::value::{Motion, MotionKind, PendingArmPath, Value};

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

/// What an arm query reaches with and for.
struct Reach<'s> {
    /// The robot's name.
    robot: &'s str,
    /// Its arm.
    arm: &'s Arm,
    /// The chain base's pose in the world.
    base: Pose3,
    /// The gripper's target pose in the world.
    target: Pose3,
    /// The body the arm may touch: the item it reaches for.
    ignoring: Option<String>,
}

/// The obstacles of an arm query: every body but the one it may touch.
fn obstacles(scene: &Scene, ignoring: Option<&str>) -> Result<Obstacles, BuiltinError> {
    Ok(match ignoring {
        Some(name) => Obstacles::all().ignoring(solid(scene, name)?),
        None => Obstacles::all(),
    })
}

/// The robot's arm.
fn arm_of(robot: &SceneRobot) -> Result<&Arm, BuiltinError> {
    robot
        .arm
        .as_ref()
        .ok_or_else(|| BuiltinError::MissingRobotPart { robot: robot.name.clone(), part: "arm" })
}

/// The body of space called `name`.
fn solid(scene: &Scene, name: &str) -> Result<atamp_geometry::BodyId, BuiltinError> {
    scene.spatial.find(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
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
) -> Result<Reach<'s>, BuiltinError> {
    let robot = scene.robot(object(builtin, arguments, 0)?)?;
    let arm = arm_of(robot)?;
    let base = scene.base_pose3(&robot.name)? * arm.mount;
    // A position approached level: the gripper's x axis horizontal, pointing away from the
    // chain base.
    let level = |position: nalgebra::Vector3<f64>| {
        let offset = position - base.translation.vector;
        let yaw = offset.y.atan2(offset.x);
        Pose3::from_parts(Translation3::from(position), UnitQuaternion::from_euler_angles(0.0, 0.0, yaw))
    };
    let (target, ignoring) = match &arguments[1] {
        Value::Pose3(pose) if poses == PoseTarget::AsGiven => (*pose, None),
        Value::Pose3(pose) => {
            let raised = match &grasp.holding {
                Some(item) => grasp.height(scene, item)?,
                None => 0.0,
            };
            (level(pose.translation.vector + nalgebra::Vector3::z() * raised), None)
        }
        Value::Object(name) => {
            let id = solid(scene, name)?;
            let at = scene.spatial.body(id)?.pose.translation.vector
                + nalgebra::Vector3::z() * grasp.height(scene, name)?;
            // The gripper reaches the item, so the item is not an obstacle of the reach.
            (level(at), Some(name.clone()))
        }
        other => return Err(wrong(builtin, 1, "an object or a `pose3`", other)),
    };
    Ok(Reach { robot: &robot.name, arm, base, target, ignoring })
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
    let reach = setup(NAME, scene, arguments, PoseTarget::AsGiven, &Grasp::default())?;
    let space = arm_space(reach.arm, reach.base, scene, obstacles(scene, reach.ignoring.as_deref())?)?;
    Ok(collision_free_ik(context, reach.arm, &space, &reach.base, &reach.target)?
        .map(Value::Conf)
        .unwrap_or(Value::Nothing))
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
    reach(NAME, context, arguments, PoseTarget::AsGiven, &Grasp::default(), false)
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
    reach(NAME, context, arguments, PoseTarget::Level, &grasp, true)
}

/// `(std/blocks-grasp ?robot ?item ?obstacle)`: the approach `std/arm-visit` makes to the item
/// (pre-grasp and grasp solved among the fixed bodies alone, then the straight sweep between
/// them, gripper and forearm, at the arm's resolution) passes through `?obstacle`. The approach
/// is solved once per item and state (memoised, from a stream its question seeds), so every
/// obstacle asked about in one state is tested against the same approach; an item no approach
/// reaches is obstructed by nothing, and no item is in the way of its own grasp. `:below-top D`
/// grasps D m below the item's top, as `std/arm-visit` does.
pub fn blocks_grasp(
    context: &mut Context<'_>,
    arguments: &[Value],
    options: &[(String, Value)],
) -> Result<Value, BuiltinError> {
    const NAME: &str = "std/blocks-grasp";
    arity(NAME, arguments, 3)?;
    let grasp = Grasp::of(NAME, options)?;
    let scene = context.scene;
    let obstacle_name = object(NAME, arguments, 2)?;
    if object(NAME, arguments, 1)? == obstacle_name {
        return Ok(Value::Bool(false));
    }
    let obstacle = solid(scene, obstacle_name)?;
    let reach = setup(NAME, scene, &arguments[..2], PoseTarget::Level, &grasp)?;
    let mut fixed = Obstacles::fixed_only();
    if let Some(item) = &reach.ignoring {
        fixed = fixed.ignoring(solid(scene, item)?);
    }
    let with_obstacle = fixed.clone().including(obstacle);
    // One approach per item and state, whichever obstacle is asked about: memoised under the
    // target and the arm settings it is solved with (which the scene's key leaves out).
    let question = [
        arguments[0].clone(),
        arguments[1].clone(),
        Value::Pose3(reach.target),
        Value::Real(scene.settings.approach),
        Value::Real(scene.settings.arm_resolution),
    ];
    let found = memoized(context, "std/blocks-grasp/approach", &question, |context, seed| {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut own = Context { scene: context.scene, rng: &mut rng, motion: None };
        let space = arm_space(reach.arm, reach.base, context.scene, fixed)?;
        Ok(match approach(&mut own, reach.arm, &space, &reach.base, &reach.target)? {
            Some((pregrasp, goal)) => Value::Motion(Motion {
                kind: MotionKind::Arm,
                path: vec![pregrasp, goal],
                length: 0.0,
                pending: None,
            }),
            None => Value::Nothing,
        })
    })?;
    let Value::Motion(Motion { path, .. }) = found else { return Ok(Value::Bool(false)) };
    let [pregrasp, goal] = path.as_slice() else { return Ok(Value::Bool(false)) };
    let space = arm_space(reach.arm, reach.base, scene, with_obstacle)?;
    let clear = space.is_valid(pregrasp)? && edge_is_valid(&space, pregrasp, goal)?;
    Ok(Value::Bool(!clear))
}

/// The same motion there and back: the path extended by itself reversed, the length doubled.
fn round_trip(mut motion: Motion) -> Motion {
    let back: Vec<Vec<f64>> = motion.path.iter().rev().skip(1).cloned().collect();
    motion.path.extend(back);
    motion.length *= 2.0;
    motion
}

/// A collision-free arm motion from the current configuration to an IK solution for the target
/// (and back, for a `round_trip`): to a pre-grasp [`Settings::approach`](crate::Settings)
/// metres back along the gripper's approach axis, then straight on to the grasp. The pre-grasp
/// and the grasp are solved and the straight approach between them checked first (what decides
/// whether the grasp is feasible); the path to the pre-grasp is planned then, or, under
/// [`Settings::defer_arm_paths`](crate::Settings), left pending for [`plan_pending`].
fn reach(
    name: &'static str,
    context: &mut Context<'_>,
    arguments: &[Value],
    poses: PoseTarget,
    grasp: &Grasp,
    round_trip: bool,
) -> Result<Value, BuiltinError> {
    let scene = context.scene;
    let reach = setup(name, scene, arguments, poses, grasp)?;
    let space = arm_space(reach.arm, reach.base, scene, obstacles(scene, reach.ignoring.as_deref())?)?;
    let Some((pregrasp, goal)) = approach(context, reach.arm, &space, &reach.base, &reach.target)? else {
        return Ok(Value::Nothing);
    };
    let pending = PendingArmPath {
        robot: reach.robot.to_string(),
        ignoring: reach.ignoring,
        round_trip,
        target: reach.target,
    };
    let waypoints = vec![reach.arm.conf.clone(), pregrasp, goal];
    let length = space.distance(&waypoints[0], &waypoints[1]) + space.distance(&waypoints[1], &waypoints[2]);
    let motion = Motion { kind: MotionKind::Arm, path: waypoints, length, pending: Some(pending) };
    if scene.settings.defer_arm_paths {
        return Ok(Value::Motion(motion));
    }
    plan_pending(scene, &motion, false, context.rng)
}

/// Plans a pending arm motion's path in `scene` (the one its waypoints were checked in): from
/// the current configuration to the pre-grasp by RRT-Connect, then the checked approach, and
/// back for a round trip; nothing when the planner finds no path. With `afresh`, the pre-grasp
/// and the grasp are solved and checked again first, from random starts (a retry, where the
/// first pre-grasp proved hard to reach). A motion with nothing pending comes back as it is.
pub fn plan_pending(
    scene: &Scene,
    motion: &Motion,
    afresh: bool,
    rng: &mut ChaCha8Rng,
) -> Result<Value, BuiltinError> {
    let Some(pending) = &motion.pending else { return Ok(Value::Motion(motion.clone())) };
    let [start, pregrasp, goal] = motion.path.as_slice() else {
        return Err(BuiltinError::BadArguments {
            builtin: "std/arm-visit",
            problem: format!("a pending arm motion has {} waypoints, not 3", motion.path.len()),
        });
    };
    let robot = scene.robot(&pending.robot)?;
    let arm = arm_of(robot)?;
    let base = scene.base_pose3(&robot.name)? * arm.mount;
    let space = arm_space(arm, base, scene, obstacles(scene, pending.ignoring.as_deref())?)?;
    let (pregrasp, goal) = if afresh {
        let mut context = Context { scene, rng: &mut *rng, motion: None };
        match approach(&mut context, arm, &space, &base, &pending.target)? {
            Some(found) => found,
            None => return Ok(Value::Nothing),
        }
    } else {
        (pregrasp.clone(), goal.clone())
    };
    let options = PlannerOptions {
        seed: rng.random(),
        max_iterations: scene.settings.arm_iterations,
        ..scene.settings.planner.clone()
    };
    Ok(match plan(&space, start, &pregrasp, &options)? {
        Outcome::Solved(solved) => {
            let length = solved.length + space.distance(&pregrasp, &goal);
            let mut path = solved.path;
            path.push(goal);
            let planned = Motion { kind: MotionKind::Arm, path, length, pending: None };
            Value::Motion(if pending.round_trip { round_trip(planned) } else { planned })
        }
        Outcome::Failed(..) => Value::Nothing,
    })
}

/// A pre-grasp configuration and the grasp configuration it approaches straight.
type Approach = (Vec<f64>, Vec<f64>);

/// A pre-grasp and a grasp configuration for `target`, both collision-free, with the straight
/// joint-space approach from one to the other free too (the gripper and forearm swept at the
/// arm's resolution); none when no attempt finds all three.
fn approach(
    context: &mut Context<'_>,
    arm: &Arm,
    space: &JointSpace<'_>,
    base: &Pose3,
    target: &Pose3,
) -> Result<Option<Approach>, BuiltinError> {
    let back = *target * Translation3::new(-context.scene.settings.approach, 0.0, 0.0);
    let settings = &context.scene.settings;
    let options = atamp_robot::IkOptions { restarts: 0, ..settings.ik.clone() };
    let goal_of = |pose: &Pose3| IkTarget::pose(&(base.inverse() * pose));
    for attempt in 0..settings.attempts {
        // The pre-grasp first, from the current configuration and then from random ones; the
        // grasp from the pre-grasp, so the approach stays on one branch of the arm's solutions.
        let initial =
            if attempt == 0 { arm.conf.clone() } else { random_configuration(space.limits(), context.rng) };
        let Some(before) =
            solve_ik(&arm.model, &arm.chain, &goal_of(&back), &initial, &options, context.rng)?
        else {
            continue;
        };
        if !space.is_valid(&before)? {
            continue;
        }
        let Some(grasp) = solve_ik(&arm.model, &arm.chain, &goal_of(target), &before, &options, context.rng)?
        else {
            continue;
        };
        if edge_is_valid(space, &before, &grasp)? {
            return Ok(Some((before, grasp)));
        }
    }
    Ok(None)
}
