//! Plans as timed whole-body trajectories, in the shapes ROS users replay: each action's arm
//! motion a `trajectory_msgs/JointTrajectory` (the chain's joints, and the gripper's fingers in
//! actions that take hold of or let go of an item), each base motion a `nav_msgs/Path`, timed
//! rest to rest at every waypoint under the URDF's joint velocity limits and the base limits of
//! [`TrajectorySettings`] (see `atamp_motion::timing`).

use atamp_motion::timing::{time_path, Limits, TimedPoint};
use atamp_robot::model::JointKind;
use atamp_stdlib::scene::Arm;
use serde::Serialize;

use crate::error::TampError;
use crate::model::Model;
use crate::plan::{MotionRecord, MovedPart, TampPlan};
use crate::state::Situation;

/// The limits trajectories are timed under, beside the URDF's joint velocity limits.
#[derive(Clone, Debug, PartialEq)]
pub struct TrajectorySettings {
    /// The base's speed along the floor (m/s): half of Fetch's top speed of about 1 m/s, indoors
    /// beside furniture.
    pub base_speed: f64,
    /// The base's linear acceleration (m/s²).
    pub base_acceleration: f64,
    /// The base's turn rate (rad/s).
    pub turn_rate: f64,
    /// The base's angular acceleration (rad/s²).
    pub turn_acceleration: f64,
    /// Every arm joint's acceleration (rad/s², or m/s² for a prismatic joint): URDF gives none.
    pub joint_acceleration: f64,
    /// A joint's velocity where the URDF gives none.
    pub joint_velocity: f64,
    /// How long the gripper takes to open or close (s).
    pub gripper_seconds: f64,
}

impl Default for TrajectorySettings {
    fn default() -> Self {
        TrajectorySettings {
            base_speed: 0.5,
            base_acceleration: 0.5,
            turn_rate: 1.0,
            turn_acceleration: 1.0,
            joint_acceleration: 1.5,
            joint_velocity: 1.0,
            gripper_seconds: 1.0,
        }
    }
}

/// The trajectory file: the planner, then each task's actions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrajectoryFile {
    /// The planner that chose the plans: `Myopic` or `AntTAMP`.
    pub planner: String,
    /// Each task's timed actions.
    pub tasks: Vec<TimedTask>,
}

/// One task's plan, timed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimedTask {
    /// The task, `(load (red blue))`.
    pub task: String,
    /// Its actions in order.
    pub actions: Vec<TimedAction>,
}

/// One action: when it starts and what moves.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimedAction {
    /// The ground action, `(pick red1 table)`.
    pub action: String,
    /// Seconds from the start of its task's plan.
    pub start: f64,
    /// The arm's motion, if it has one.
    pub arm: Option<JointTrajectory>,
    /// The base's motion, if it has one.
    pub base: Option<PathMessage>,
}

/// `std_msgs/Header` with a frame only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrameHeader {
    /// The frame the message is in.
    pub frame_id: String,
}

/// `builtin_interfaces/Duration` (and `Time`): whole seconds and nanoseconds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Stamp {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds within the second.
    pub nanosec: u32,
}

impl Stamp {
    /// The stamp of `seconds` (at least 0), rounded to the nanosecond.
    pub fn of(seconds: f64) -> Stamp {
        let total = (seconds.max(0.0) * 1e9).round() as u64;
        Stamp { sec: (total / 1_000_000_000) as i32, nanosec: (total % 1_000_000_000) as u32 }
    }
}

/// `trajectory_msgs/JointTrajectory`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointTrajectory {
    /// Frame `base_link`.
    pub header: FrameHeader,
    /// The URDF's joint names, in the order of every point's values.
    pub joint_names: Vec<String>,
    /// The points, times from the action's start.
    pub points: Vec<JointTrajectoryPoint>,
}

/// `trajectory_msgs/JointTrajectoryPoint`, positions and velocities only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JointTrajectoryPoint {
    /// Each joint's position.
    pub positions: Vec<f64>,
    /// Each joint's velocity.
    pub velocities: Vec<f64>,
    /// When, from the action's start.
    pub time_from_start: Stamp,
}

/// `nav_msgs/Path`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PathMessage {
    /// Frame `map`.
    pub header: FrameHeader,
    /// The base's poses, stamped from the action's start.
    pub poses: Vec<PoseStamped>,
}

/// `geometry_msgs/PoseStamped`, its header a stamp.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PoseStamped {
    /// When, from the action's start.
    pub header: StampHeader,
    /// Where.
    pub pose: PoseMessage,
}

/// A header holding a stamp.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StampHeader {
    /// The stamp.
    pub stamp: Stamp,
}

/// `geometry_msgs/Pose`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PoseMessage {
    /// The base's position on the floor (z 0).
    pub position: Point,
    /// Its heading as a quaternion about z.
    pub orientation: Quaternion,
}

/// `geometry_msgs/Point`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// `geometry_msgs/Quaternion`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}

impl TrajectoryFile {
    /// The file as JSON text, pretty-printed, ending in a newline.
    pub fn to_json(&self) -> Result<String, TampError> {
        let mut text = serde_json::to_string_pretty(self).map_err(|e| {
            TampError::model(format!("cannot write the trajectories: {e}"), "report this bug")
        })?;
        text.push('\n');
        Ok(text)
    }
}

/// Every plan timed: `planner` names the planner that chose them. Beside the file, each plan's
/// execution time in seconds, the sum of its actions' durations.
pub fn trajectories(
    model: &Model,
    planner: &str,
    plans: &[TampPlan],
    settings: &TrajectorySettings,
) -> Result<(TrajectoryFile, Vec<f64>), TampError> {
    let mut tasks = Vec::new();
    let mut seconds = Vec::new();
    for plan in plans {
        let situation = Situation::new(model, plan.start.clone(), &atamp_stdlib::Settings::default())?;
        let mut start = 0.0;
        let mut actions = Vec::new();
        for step in &plan.steps {
            let (arm, base, duration) = match &step.motion {
                Some(motion) if motion.kind == MovedPart::Arm => {
                    let (trajectory, duration) = arm_trajectory(&situation, motion, settings)?;
                    (Some(trajectory), None, duration)
                }
                Some(motion) => {
                    let (path, duration) = base_path(motion, settings)?;
                    (None, Some(path), duration)
                }
                None => (None, None, 0.0),
            };
            actions.push(TimedAction { action: format!("({})", step.action), start, arm, base });
            start += duration;
        }
        tasks.push(TimedTask { task: plan.task.clone(), actions });
        seconds.push(start);
    }
    Ok((TrajectoryFile { planner: planner.to_string(), tasks }, seconds))
}

fn timing_error(error: atamp_motion::TimingError) -> TampError {
    TampError::model(format!("cannot time a motion: {error}"), "check the robot's URDF joint limits")
}

/// The base motion as a stamped path, and how long it takes.
fn base_path(motion: &MotionRecord, settings: &TrajectorySettings) -> Result<(PathMessage, f64), TampError> {
    let limits = Limits::Base {
        speed: settings.base_speed,
        acceleration: settings.base_acceleration,
        turn_rate: settings.turn_rate,
        turn_acceleration: settings.turn_acceleration,
    };
    let points = time_path(&motion.path, &limits).map_err(timing_error)?;
    let duration = points.last().map_or(0.0, |p| p.time);
    let poses = points
        .iter()
        .map(|p| PoseStamped {
            header: StampHeader { stamp: Stamp::of(p.time) },
            pose: PoseMessage {
                position: Point { x: p.positions[0], y: p.positions[1], z: 0.0 },
                orientation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: (p.positions[2] / 2.0).sin(),
                    w: (p.positions[2] / 2.0).cos(),
                },
            },
        })
        .collect();
    Ok((PathMessage { header: FrameHeader { frame_id: "map".to_string() }, poses }, duration))
}

/// The arm motion as a joint trajectory, and how long it takes. Where it takes hold of or lets go
/// of an item, the fingers (the movable joints below the chain's tip) are named too: open, or
/// closed on the item, and the gripper pauses at the grasp while they move.
fn arm_trajectory(
    situation: &Situation,
    motion: &MotionRecord,
    settings: &TrajectorySettings,
) -> Result<(JointTrajectory, f64), TampError> {
    let robot = situation
        .scene
        .robot(&motion.body)
        .map_err(|e| TampError::model(e.to_string(), "give the robot an arm"))?;
    let arm = robot.arm.as_ref().ok_or_else(|| {
        TampError::model(
            format!("`{}` moves an arm it does not have", motion.body),
            "give the robot an `(:arm …)`",
        )
    })?;
    let joints: Vec<&atamp_robot::model::Joint> =
        arm.chain.movable.iter().map(|j| &arm.model.joints[*j]).collect();
    let limits = Limits::Joints {
        velocity: joints.iter().map(|j| j.velocity.unwrap_or(settings.joint_velocity)).collect(),
        acceleration: vec![settings.joint_acceleration; joints.len()],
        wraps: joints.iter().map(|j| j.kind == JointKind::Continuous).collect(),
    };
    let mut joint_names: Vec<String> = joints.iter().map(|j| j.name.clone()).collect();
    let Some(carried) = &motion.carried else {
        let points = time_path(&motion.path, &limits).map_err(timing_error)?;
        let duration = points.last().map_or(0.0, |p| p.time);
        let points = points.iter().map(|p| point(p, &[], &[], 0.0)).collect();
        return Ok((joint_trajectory(joint_names, points), duration));
    };
    // The pick closes at the first configuration holding the item; the place opens after the last.
    let (grasp, closing) = if carried.from > 0 { (carried.from, true) } else { (carried.to, false) };
    let fingers = finger_joints(arm);
    let open: Vec<f64> = fingers.iter().map(|(_, (_, high))| *high).collect();
    let half_width = situation.scene.upright_bounds(&carried.item).map(|(_, high)| high.y).unwrap_or(0.0);
    let shut: Vec<f64> = fingers.iter().map(|(_, (low, high))| half_width.clamp(*low, *high)).collect();
    let (before, after) = if closing { (&open, &shut) } else { (&shut, &open) };
    joint_names.extend(fingers.iter().map(|(name, _)| name.clone()));
    let grasp = grasp.min(motion.path.len().saturating_sub(1));
    let there = time_path(&motion.path[..=grasp], &limits).map_err(timing_error)?;
    let reached = there
        .last()
        .cloned()
        .ok_or_else(|| TampError::model("an arm motion with no configurations", "report this bug"))?;
    let mut rest = vec![reached.positions.clone()];
    rest.extend(motion.path[grasp + 1..].iter().cloned());
    let back = time_path(&rest, &limits).map_err(timing_error)?;
    let still = vec![0.0; fingers.len()];
    let mut points: Vec<JointTrajectoryPoint> = there.iter().map(|p| point(p, before, &still, 0.0)).collect();
    let pause = settings.gripper_seconds;
    points.extend(back.iter().map(|p| point(p, after, &still, reached.time + pause)));
    let duration = reached.time + pause + back.last().map_or(0.0, |p| p.time);
    Ok((joint_trajectory(joint_names, points), duration))
}

/// The gripper's fingers: the movable joints whose parent is the chain's tip, with their limits.
fn finger_joints(arm: &Arm) -> Vec<(String, (f64, f64))> {
    arm.model
        .joints
        .iter()
        .filter(|j| j.parent == arm.chain.tip && j.kind != JointKind::Fixed)
        .filter_map(|j| j.limits.map(|limits| (j.name.clone(), limits)))
        .collect()
}

fn point(
    timed: &TimedPoint,
    fingers: &[f64],
    finger_velocities: &[f64],
    offset: f64,
) -> JointTrajectoryPoint {
    let mut positions = timed.positions.clone();
    positions.extend_from_slice(fingers);
    let mut velocities = timed.velocities.clone();
    velocities.extend_from_slice(finger_velocities);
    JointTrajectoryPoint { positions, velocities, time_from_start: Stamp::of(offset + timed.time) }
}

fn joint_trajectory(joint_names: Vec<String>, points: Vec<JointTrajectoryPoint>) -> JointTrajectory {
    JointTrajectory { header: FrameHeader { frame_id: "base_link".to_string() }, joint_names, points }
}
