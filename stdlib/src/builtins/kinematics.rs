//! `std/kinematics`: inverse kinematics for a robot's gripper, arm motions to its solutions, and
//! grasp obstruction, decided by the arm's approach and, through a container's opening, by the
//! corridor the gripper and the item sweep.

use atamp_geometry::{Pose3, Probe, Spatial};
use atamp_motion::space::{edge_is_valid, stepped_edge_is_valid, ConfigurationSpace};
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
use crate::value::{Carried, Handling, Motion, MotionKind, PendingArmPath, Value};

/// How a `pose3` target is taken: as given, or as a position the gripper approaches level.
#[derive(Clone, Copy, PartialEq)]
enum PoseTarget {
    AsGiven,
    Level,
}

/// Where on an item the gripper closes: `:below-top D` puts the grasp D m below the item's top
/// (a short item grasped at its centre would bring the wrist down onto its shelf); for a pose
/// target, `:holding ?i` names the item held, so the gripper stands where that grasp of it puts
/// the item at the pose. Without them the grasp is at the item's origin. `:through ?c` turns the
/// gripper to come through container `?c`'s opening ([`Opening`]) instead of heading away from
/// the arm's base.
#[derive(Clone, Debug, Default)]
struct Grasp {
    below_top: Option<f64>,
    holding: Option<String>,
    through: Option<String>,
}

impl Grasp {
    fn of(builtin: &'static str, options: &[(String, Value)]) -> Result<Grasp, BuiltinError> {
        let mut grasp = Grasp::default();
        for (key, value) in options {
            match (key.as_str(), value) {
                ("below-top", Value::Real(d)) if d.is_finite() && *d >= 0.0 => grasp.below_top = Some(*d),
                ("holding", Value::Object(name)) => grasp.holding = Some(name.clone()),
                ("through", Value::Object(name)) => grasp.through = Some(name.clone()),
                (key, value) => {
                    return Err(BuiltinError::BadArguments {
                        builtin,
                        problem: format!("`:{key}` takes a distance of at least 0 (`:below-top`) or an object (`:holding`, `:through`), not {}", value.kind_word()),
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

/// A container's opening, which a `:through` grasp comes through: the gripper heads along the
/// container's own x axis (levelled), which enters it by the face of its shape with the least
/// x. A container written with its opening on its shape's −x side, like a cabinet's open front,
/// is reached through that opening from wherever the robot stands, and what stands between the
/// opening and an item is in the item's way.
struct Opening {
    /// The container's pose in the world.
    pose: Pose3,
    /// Its shape's bounds in its own frame.
    low: nalgebra::Point3<f64>,
    high: nalgebra::Point3<f64>,
}

impl Opening {
    fn of(scene: &Scene, container: &str) -> Result<Opening, BuiltinError> {
        let pose = scene.spatial.body(solid(scene, container)?)?.pose;
        let (low, high) = scene.upright_bounds(container)?;
        Ok(Opening { pose, low, high })
    }

    /// The gripper's heading: the container's x axis seen from above.
    fn yaw(&self) -> f64 {
        let axis = self.pose.rotation * nalgebra::Vector3::x();
        axis.y.atan2(axis.x)
    }

    /// How far `position` lies in from the face the opening is on (m).
    fn depth(&self, position: &nalgebra::Vector3<f64>) -> f64 {
        (self.pose.inverse() * nalgebra::Point3::from(*position)).x - self.low.x
    }

    /// Whether `position` lies over the container's footprint, seen from above: in a cabinet, or
    /// on a table, whose shape ends below what stands on it.
    fn holds(&self, position: &nalgebra::Vector3<f64>) -> bool {
        let local = self.pose.inverse() * nalgebra::Point3::from(*position);
        (0..2).all(|i| local[i] >= self.low[i] && local[i] <= self.high[i])
    }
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

/// The same space with the gripper holding `item` at `grip` (its pose in the gripper's frame).
fn holding_space<'s>(
    arm: &'s Arm,
    base: Pose3,
    scene: &'s Scene,
    obstacles: Obstacles,
    item: &str,
    grip: Pose3,
) -> Result<JointSpace<'s>, BuiltinError> {
    let shape = scene.solid(item)?;
    Ok(arm_space(arm, base, scene, obstacles)?.holding(item, shape, grip)?)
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
    /// The body the arm may touch: the item it reaches for, or the one it holds.
    ignoring: Option<String>,
    /// The item it takes hold of or sets down.
    handling: Handling,
    /// The opening it comes through, under `:through`.
    opening: Option<Opening>,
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
    let opening = grasp.through.as_deref().map(|container| Opening::of(scene, container)).transpose()?;
    let heading = opening.as_ref().map(Opening::yaw);
    // A position approached level: the gripper's x axis horizontal, pointing away from the
    // chain base, or through the opening.
    let level = |position: nalgebra::Vector3<f64>| {
        let offset = position - base.translation.vector;
        let yaw = heading.unwrap_or_else(|| offset.y.atan2(offset.x));
        Pose3::from_parts(Translation3::from(position), UnitQuaternion::from_euler_angles(0.0, 0.0, yaw))
    };
    let (target, ignoring, handling) = match &arguments[1] {
        Value::Pose3(pose) if poses == PoseTarget::AsGiven => (*pose, None, Handling::Nothing),
        Value::Pose3(pose) => match &grasp.holding {
            // The held item goes where the gripper sets it down: it stands at `pose` when the
            // gripper reaches the target.
            Some(item) => {
                let raised = grasp.height(scene, item)?;
                let target = level(pose.translation.vector + nalgebra::Vector3::z() * raised);
                let handling = Handling::Places { item: item.clone(), grip: target.inverse() * pose };
                (target, Some(item.clone()), handling)
            }
            None => (level(pose.translation.vector), None, Handling::Nothing),
        },
        Value::Object(name) => {
            let id = solid(scene, name)?;
            let at = scene.spatial.body(id)?.pose;
            let target = level(at.translation.vector + nalgebra::Vector3::z() * grasp.height(scene, name)?);
            // The gripper reaches the item, so the item is not an obstacle of the reach; a visit
            // comes back holding it where it closed.
            let handling = match poses {
                PoseTarget::Level => Handling::Picks { item: name.clone(), grip: target.inverse() * at },
                PoseTarget::AsGiven => Handling::Nothing,
            };
            (target, Some(name.clone()), handling)
        }
        other => return Err(wrong(builtin, 1, "an object or a `pose3`", other)),
    };
    Ok(Reach { robot: &robot.name, arm, base, target, ignoring, handling, opening })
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

/// `(std/blocks-grasp ?robot ?item ?obstacle)`: the pick `std/arm-visit` makes of the item
/// (its pre-grasp, grasp, lift and retreat solved among the fixed bodies alone) passes through
/// `?obstacle`: the gripper and forearm on their straight approach, or the item itself as it is
/// lifted and drawn back, swept at the arm's resolution. The pick is solved once per item and
/// state (memoised, from a stream its question seeds), so every obstacle asked about in one
/// state is tested against the same one; an item no pick reaches is obstructed by nothing, and
/// no item is in the way of its own grasp. `:below-top D` grasps D m below the item's top, as
/// `std/arm-visit` does.
///
/// With `:through ?c` the pick heads as `std/arm-visit … :through ?c` does, and `?obstacle` is
/// also in its way where it stands in the corridor from container `?c`'s opening to the grasp,
/// which the gripper sweeps going in (its shape cast from [`Settings::approach`](crate::Settings)
/// metres outside the opening's face to the grasp) and the item sweeps coming out (cast from
/// where the pick lifts it back out as far). That part depends on what stands where, not on
/// where the robot is or on IK: an item behind another, seen from the opening, is blocked by it
/// wherever the robot stands. An item not over `?c`'s footprint is reached through it by no
/// pick, so nothing obstructs it there.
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
    if let Some(opening) = &reach.opening {
        let item = scene.spatial.body(solid(scene, object(NAME, arguments, 1)?)?)?;
        if !opening.holds(&item.pose.translation.vector) {
            return Ok(Value::Bool(false));
        }
        if corridor_blocked(scene, opening, &reach, obstacle)? {
            return Ok(Value::Bool(true));
        }
    }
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
        Value::Real(scene.settings.lift),
    ];
    let found = memoized(context, "std/blocks-grasp/approach", &question, |context, seed| {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut own = Context { scene: context.scene, rng: &mut rng, motion: None };
        let spaces = Spaces::among(context.scene, reach.arm, reach.base, fixed, &reach.handling)?;
        let legs = spaces.legs(&context.scene.settings, &reach.target);
        Ok(match approach(&mut own, reach.arm, &reach.base, &legs)? {
            Some(path) => Value::Motion(Motion {
                kind: MotionKind::Arm,
                path,
                length: 0.0,
                pending: None,
                carried: None,
            }),
            None => Value::Nothing,
        })
    })?;
    let Value::Motion(Motion { path, .. }) = found else { return Ok(Value::Bool(false)) };
    // The approach and the withdrawal, now with the obstacle among the bodies: the first
    // waypoint free, then every straight move in the space its leg is checked in.
    let spaces = Spaces::among(scene, reach.arm, reach.base, with_obstacle, &reach.handling)?;
    let legs = spaces.legs(&scene.settings, &reach.target);
    if path.len() != legs.len() {
        return Ok(Value::Bool(false));
    }
    if !legs[0].1.is_valid(&path[0])? {
        return Ok(Value::Bool(true));
    }
    for (pair, (_, space)) in path.windows(2).zip(&legs[1..]) {
        if !edge_is_valid(*space, &pair[0], &pair[1])? {
            return Ok(Value::Bool(true));
        }
    }
    Ok(Value::Bool(false))
}

/// Whether `obstacle` stands in the corridor from the opening to the reach's grasp: in the way
/// of the gripper cast in along the heading from outside the opening, or of the item cast back
/// out from where the pick lifts it.
fn corridor_blocked(
    scene: &Scene,
    opening: &Opening,
    reach: &Reach<'_>,
    obstacle: atamp_geometry::BodyId,
) -> Result<bool, BuiltinError> {
    let Handling::Picks { item, grip } = &reach.handling else { return Ok(false) };
    let length = opening.depth(&reach.target.translation.vector) + scene.settings.approach;
    let inward = reach.target.rotation * nalgebra::Vector3::x();
    let only = |id: atamp_geometry::BodyId, _: &atamp_geometry::Body<Spatial>| id == obstacle;
    let gripper = Probe::<Spatial>::new(&reach.arm.gripper)?;
    let outside = Translation3::from(-inward * length) * reach.target;
    if scene.spatial.cast(&gripper, &outside, &inward, length, only)?.is_some() {
        return Ok(true);
    }
    let held = Probe::<Spatial>::new(scene.solid(item)?)?;
    let lifted = Translation3::new(0.0, 0.0, scene.settings.lift) * reach.target * grip;
    Ok(scene.spatial.cast(&held, &lifted, &-inward, length, only)?.is_some())
}

/// A collision-free arm motion from the current configuration to an IK solution for the target
/// and, for a `round_trip`, back. An empty gripper stops at a pre-grasp
/// [`Settings::approach`](crate::Settings) metres back along its approach axis, then goes
/// straight on to the grasp; a pick then lifts the item [`Settings::lift`](crate::Settings)
/// metres, draws it straight back as far as it came, and returns holding it. A place carries its
/// item to that height over its spot and as far back, straight in, sets it down, and returns
/// empty-handed. The waypoints are solved and the straight moves between them checked first
/// (what decides whether the grasp is feasible); the paths between the current configuration
/// and the waypoints are planned then, or, under [`Settings::defer_arm_paths`](crate::Settings),
/// left pending for [`plan_pending`].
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
    let spaces = Spaces::new(scene, reach.arm, reach.base, reach.ignoring.as_deref(), &reach.handling)?;
    let legs = spaces.legs(&scene.settings, &reach.target);
    let Some(waypoints) = approach(context, reach.arm, &reach.base, &legs)? else {
        return Ok(Value::Nothing);
    };
    let pending = PendingArmPath {
        robot: reach.robot.to_string(),
        ignoring: reach.ignoring,
        round_trip,
        target: reach.target,
        handling: reach.handling,
    };
    let mut path = vec![reach.arm.conf.clone()];
    path.extend(waypoints);
    let length = path_length(&spaces.empty, &path);
    let motion =
        Motion { kind: MotionKind::Arm, path, length, pending: Some(Box::new(pending)), carried: None };
    if scene.settings.defer_arm_paths {
        return Ok(Value::Motion(motion));
    }
    plan_pending(scene, &motion, false, context.rng)
}

/// The arm's spaces for one reach: without the item (the item reached for, or the one set down,
/// left out of the obstacles), and, where the reach handles an item, holding it.
struct Spaces<'s> {
    empty: JointSpace<'s>,
    holding: Option<JointSpace<'s>>,
    handling: Handling,
}

impl<'s> Spaces<'s> {
    fn new(
        scene: &'s Scene,
        arm: &'s Arm,
        base: Pose3,
        ignoring: Option<&str>,
        handling: &Handling,
    ) -> Result<Spaces<'s>, BuiltinError> {
        Spaces::among(scene, arm, base, obstacles(scene, ignoring)?, handling)
    }

    /// The spaces among `obstacles` (which leave out the item handled).
    fn among(
        scene: &'s Scene,
        arm: &'s Arm,
        base: Pose3,
        obstacles: Obstacles,
        handling: &Handling,
    ) -> Result<Spaces<'s>, BuiltinError> {
        let holding = match handling {
            Handling::Nothing => None,
            Handling::Picks { item, grip } | Handling::Places { item, grip } => {
                Some(holding_space(arm, base, scene, obstacles.clone(), item, *grip)?)
            }
        };
        let empty = arm_space(arm, base, scene, obstacles)?;
        Ok(Spaces { empty, holding, handling: handling.clone() })
    }

    /// The gripper poses a reach passes through straight, each with the space the move to it is
    /// checked in: the first is where the planned path from the current configuration ends.
    fn legs(&self, settings: &crate::Settings, target: &Pose3) -> Vec<(Pose3, &JointSpace<'s>)> {
        let back = |pose: Pose3| pose * Translation3::new(-settings.approach, 0.0, 0.0);
        let lifted = Translation3::new(0.0, 0.0, settings.lift) * *target;
        match (&self.handling, &self.holding) {
            (Handling::Picks { .. }, Some(holding)) => vec![
                (back(*target), &self.empty),
                (*target, &self.empty),
                (lifted, holding),
                (back(lifted), holding),
            ],
            (Handling::Places { .. }, Some(holding)) => {
                vec![(back(lifted), holding), (lifted, holding), (*target, holding)]
            }
            _ => vec![(back(*target), &self.empty), (*target, &self.empty)],
        }
    }

    /// The space the path from the current configuration to the first leg is planned in.
    fn outward(&self) -> &JointSpace<'s> {
        match (&self.handling, &self.holding) {
            (Handling::Places { .. }, Some(holding)) => holding,
            _ => &self.empty,
        }
    }

    /// Which waypoint (counted from the first leg) is the grasp, where the gripper closes or
    /// opens.
    fn grasp_leg(&self) -> usize {
        match self.handling {
            Handling::Places { .. } => 2,
            _ => 1,
        }
    }
}

/// The sum of the path's steps in the space's metric.
fn path_length(space: &JointSpace<'_>, path: &[Vec<f64>]) -> f64 {
    path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum()
}

/// Plans a pending arm motion's path in `scene` (the one its waypoints were checked in): from
/// the current configuration to the first waypoint by RRT-Connect, then the checked straight
/// moves; back, for a round trip, along the same path, but for a pick, which plans its way back
/// from its retreat holding the item. Nothing when the planner finds no path. With `afresh`, the
/// waypoints are solved and checked again first, from random starts (a retry, where the first
/// waypoint proved hard to reach). A motion with nothing pending comes back as it is.
pub fn plan_pending(
    scene: &Scene,
    motion: &Motion,
    afresh: bool,
    rng: &mut ChaCha8Rng,
) -> Result<Value, BuiltinError> {
    let Some(pending) = &motion.pending else { return Ok(Value::Motion(motion.clone())) };
    let robot = scene.robot(&pending.robot)?;
    let arm = arm_of(robot)?;
    let base = scene.base_pose3(&robot.name)? * arm.mount;
    let spaces = Spaces::new(scene, arm, base, pending.ignoring.as_deref(), &pending.handling)?;
    let legs = spaces.legs(&scene.settings, &pending.target);
    if motion.path.len() != legs.len() + 1 {
        return Err(BuiltinError::BadArguments {
            builtin: "std/arm-visit",
            problem: format!(
                "a pending arm motion has {} waypoints, not {}",
                motion.path.len(),
                legs.len() + 1
            ),
        });
    }
    let start = &motion.path[0];
    let waypoints = if afresh {
        let mut context = Context { scene, rng: &mut *rng, motion: None };
        match approach(&mut context, arm, &base, &legs)? {
            Some(found) => found,
            None => return Ok(Value::Nothing),
        }
    } else {
        motion.path[1..].to_vec()
    };
    let Some(mut path) = arm_path(scene, spaces.outward(), start, &waypoints[0], rng)? else {
        return Ok(Value::Nothing);
    };
    // There: the planned path to the first waypoint, then straight on to the grasp.
    let grasp_leg = spaces.grasp_leg();
    path.extend(waypoints[1..=grasp_leg].iter().cloned());
    let grasp_at = path.len() - 1;
    if !pending.round_trip {
        let length = path_length(&spaces.empty, &path);
        let carried = carried(&pending.handling, grasp_at, grasp_at);
        return Ok(Value::Motion(Motion { kind: MotionKind::Arm, path, length, pending: None, carried }));
    }
    match (&pending.handling, &spaces.holding) {
        (Handling::Picks { .. }, Some(holding)) => {
            // Back holding the item: lifted, drawn back, then a path of its own home.
            let away = &waypoints[waypoints.len() - 1];
            let Some(home) = arm_path(scene, holding, away, start, rng)? else {
                return Ok(Value::Nothing);
            };
            path.extend(waypoints[grasp_leg + 1..].iter().cloned());
            path.extend(home.into_iter().skip(1));
        }
        (Handling::Places { .. }, Some(_)) => {
            // Back the way it came without the item. The way there was checked holding it, at
            // the steps the item's reach sets; the way back is checked again empty-handed, at its
            // own steps, as validation will check it.
            let back: Vec<Vec<f64>> = path.iter().rev().cloned().collect();
            for pair in back.windows(2) {
                if !stepped_edge_is_valid(&spaces.empty, &pair[0], &pair[1])? {
                    return Ok(Value::Nothing);
                }
            }
            path.extend(back.into_iter().skip(1));
        }
        _ => {
            // Back the way it came, in the space it came in.
            let back: Vec<Vec<f64>> = path.iter().rev().skip(1).cloned().collect();
            path.extend(back);
        }
    }
    let last = path.len() - 1;
    let length = path_length(&spaces.empty, &path);
    let carried = carried(&pending.handling, grasp_at, last);
    Ok(Value::Motion(Motion { kind: MotionKind::Arm, path, length, pending: None, carried }))
}

/// Which waypoints of a planned reach carry its item: a pick's from the grasp to the end (`last`),
/// a place's from the start to the grasp.
fn carried(handling: &Handling, grasp_at: usize, last: usize) -> Option<Box<Carried>> {
    let (item, grip, from, to) = match handling {
        Handling::Nothing => return None,
        Handling::Picks { item, grip } => (item, grip, grasp_at, last),
        Handling::Places { item, grip } => (item, grip, 0, grasp_at),
    };
    Some(Box::new(Carried { item: item.clone(), grip: *grip, from, to }))
}

/// An RRT-Connect path from `from` to `to` in `space`, searching as long as arm paths may, its
/// trees' edges checked lazily: an arm's edge checks at a centimetre are what its planning
/// costs, and most edges never lie on the path (a third to a seventh of the time on the robot
/// bench's cabinet picks).
fn arm_path(
    scene: &Scene,
    space: &JointSpace<'_>,
    from: &[f64],
    to: &[f64],
    rng: &mut ChaCha8Rng,
) -> Result<Option<Vec<Vec<f64>>>, BuiltinError> {
    let options = PlannerOptions {
        seed: rng.random(),
        max_iterations: scene.settings.arm_iterations,
        lazy: true,
        ..scene.settings.planner.clone()
    };
    Ok(match plan(space, from, to, &options)? {
        Outcome::Solved(solved) => Some(solved.path),
        Outcome::Failed(..) => None,
    })
}

/// The URDF's own pose of a chain, every joint at 0 (brought within its limits): for an arm
/// like Fetch's, stretched out ahead, near the solutions for targets before the robot that a
/// folded carry configuration is far from.
fn reference_configuration(limits: &[Option<(f64, f64)>]) -> Vec<f64> {
    limits.iter().map(|limits| limits.map_or(0.0, |(low, high)| 0.0f64.clamp(low, high))).collect()
}

/// Arm configurations putting the gripper at each leg's pose in turn, the first free in its
/// space and each straight joint-space move from one to the next free in the next's (the robot,
/// and the item it holds, swept at the arm's resolution); none when no attempt finds them all.
/// The first is solved from the current configuration, then from the chain's reference
/// configuration, then from random ones; each next from the one before, so that the moves stay
/// on one branch of the arm's solutions.
fn approach(
    context: &mut Context<'_>,
    arm: &Arm,
    base: &Pose3,
    legs: &[(Pose3, &JointSpace<'_>)],
) -> Result<Option<Vec<Vec<f64>>>, BuiltinError> {
    let Some((first, first_space)) = legs.first() else { return Ok(Some(Vec::new())) };
    let settings = &context.scene.settings;
    let options = atamp_robot::IkOptions { restarts: 0, ..settings.ik.clone() };
    let goal_of = |pose: &Pose3| IkTarget::pose(&(base.inverse() * pose));
    'attempts: for attempt in 0..settings.attempts {
        let initial = match attempt {
            0 => arm.conf.clone(),
            1 => reference_configuration(first_space.limits()),
            _ => random_configuration(first_space.limits(), context.rng),
        };
        let Some(q) = solve_ik(&arm.model, &arm.chain, &goal_of(first), &initial, &options, context.rng)?
        else {
            continue;
        };
        if !first_space.is_valid(&q)? {
            continue;
        }
        let mut found = vec![q];
        for (pose, space) in &legs[1..] {
            let from = &found[found.len() - 1];
            let Some(q) = solve_ik(&arm.model, &arm.chain, &goal_of(pose), from, &options, context.rng)?
            else {
                continue 'attempts;
            };
            if !edge_is_valid(*space, from, &q)? {
                continue 'attempts;
            }
            found.push(q);
        }
        return Ok(Some(found));
    }
    Ok(None)
}
