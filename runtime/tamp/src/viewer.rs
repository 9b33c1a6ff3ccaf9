//! What the 3-D plan viewer plays: the scene's bodies as primitives, each robot's URDF text and
//! start, every action's timed motion on one clock across the tasks, and when each item rides
//! in a gripper and where it is set down. The page (`atamp run --render FILE.html`) inlines this
//! as JSON; the bundle under `viewer/` draws it.

use atamp_geometry::{pose3, Pose3, Shape3};
use atamp_stdlib::scene::Arm;
use serde::Serialize;

use crate::elevation::class_colour;
use crate::error::TampError;
use crate::model::Model;
use crate::plan::{MovedPart, TampPlan};
use crate::state::Situation;
use crate::trajectory::{JointTrajectory, PathMessage, Stamp, TrajectoryFile};

/// A pose as the page reads it: position, then the unit quaternion `x, y, z, w`.
pub type PoseArray = [f64; 7];

/// The whole plan, as the viewer reads it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewerPlan {
    /// The page's heading: the planner and its tasks.
    pub title: String,
    /// Seconds from the first task's start to the last one's end.
    pub duration: f64,
    /// The floor drawn under the scene.
    pub floor: Floor,
    /// Where the camera looks at first.
    pub view: View,
    /// The robots.
    pub robots: Vec<ViewerRobot>,
    /// Every body in space: furniture and items.
    pub bodies: Vec<ViewerBody>,
    /// Every action of every task, in order, on one clock.
    pub actions: Vec<ViewerAction>,
}

/// A square of floor.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Floor {
    /// Its centre, x and y (m).
    pub centre: [f64; 2],
    /// Its side (m).
    pub size: f64,
}

/// The camera's first view.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct View {
    /// The point looked at.
    pub target: [f64; 3],
    /// How far away the camera stands (m).
    pub distance: f64,
}

/// A robot: its URDF, its arm's tip link, and where it starts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewerRobot {
    /// Its object's name.
    pub name: String,
    /// The URDF's text.
    pub urdf: String,
    /// The link whose frame is the gripper's (the arm's tip).
    pub tip: String,
    /// The base at the start: x, y, yaw.
    pub base: [f64; 3],
    /// The arm's joints at the start, by URDF name.
    pub joints: std::collections::BTreeMap<String, f64>,
}

/// A body: its parts in its frame, its colour, where it starts, and when it is carried.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewerBody {
    /// Its object's name.
    pub name: String,
    /// Its fill, a CSS colour.
    pub colour: String,
    /// Whether it can be moved (drawn opaque; furniture is drawn see-through).
    pub movable: bool,
    /// Whether it is the room's floor or one of its walls.
    pub room: bool,
    /// Its primitives, each placed in its frame.
    pub parts: Vec<ViewerPart>,
    /// Where it is at the start.
    pub pose: PoseArray,
    /// When it rides in a gripper, in order.
    pub held: Vec<Hold>,
}

/// One primitive of a body, placed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewerPart {
    /// Its shape.
    pub shape: PartShape,
    /// Its pose in the body's frame.
    pub pose: PoseArray,
}

/// A primitive: cylinders and capsules stand along their frame's z axis, as in URDF.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PartShape {
    /// A box's full sizes along x, y and z.
    Box([f64; 3]),
    /// A ball.
    Sphere { radius: f64 },
    /// A cylinder of the given full length.
    Cylinder { radius: f64, length: f64 },
    /// A capsule whose segment has the given full length.
    Capsule { radius: f64, length: f64 },
    /// The convex hull of these points.
    Hull(Vec<[f64; 3]>),
}

/// A time an item rides in a robot's gripper.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Hold {
    /// The robot.
    pub robot: String,
    /// When the gripper closes on it (s).
    pub from: f64,
    /// When it lets go (s); the plan's end if it never does.
    pub to: f64,
    /// Its pose in the tip link's frame meanwhile.
    pub grip: PoseArray,
    /// Where it stands once let go: the tip's pose then, by atamp's kinematics, times `grip`.
    pub rest: PoseArray,
}

/// One action on the shared clock.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewerAction {
    /// Its task.
    pub task: String,
    /// The ground action.
    pub action: String,
    /// Its cost.
    pub cost: f64,
    /// The robot it moves.
    pub robot: String,
    /// When it starts and ends (s).
    pub start: f64,
    pub end: f64,
    /// The arm's motion: joint names and timed positions from the action's start.
    pub arm: Option<ArmMotion>,
    /// The base's motion: timed x, y, yaw from the action's start.
    pub base: Option<Vec<Timed>>,
}

/// An arm motion as the page interpolates it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmMotion {
    /// The URDF's joint names, in the order of each point's values.
    pub joint_names: Vec<String>,
    /// The points.
    pub points: Vec<Timed>,
}

/// Values at a time.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Timed {
    /// Seconds from the action's start.
    pub t: f64,
    /// The values.
    pub q: Vec<f64>,
}

fn seconds(stamp: &Stamp) -> f64 {
    f64::from(stamp.sec) + f64::from(stamp.nanosec) * 1e-9
}

fn pose_array(pose: &Pose3) -> PoseArray {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion();
    [t.x, t.y, t.z, q.i, q.j, q.k, q.w]
}

fn parts_of(shape: &Shape3, at: &Pose3, out: &mut Vec<ViewerPart>) {
    let shape = match shape {
        Shape3::Compound { parts } => {
            for (pose, part) in parts {
                parts_of(part, &(at * pose), out);
            }
            return;
        }
        Shape3::Box { half_extents: h } => PartShape::Box([2.0 * h.x, 2.0 * h.y, 2.0 * h.z]),
        Shape3::Sphere { radius } => PartShape::Sphere { radius: *radius },
        Shape3::Cylinder { half_height, radius } => {
            PartShape::Cylinder { radius: *radius, length: 2.0 * half_height }
        }
        Shape3::Capsule { half_length, radius } => {
            PartShape::Capsule { radius: *radius, length: 2.0 * half_length }
        }
        Shape3::ConvexHull { points } => PartShape::Hull(points.iter().map(|p| [p.x, p.y, p.z]).collect()),
    };
    out.push(ViewerPart { shape, pose: pose_array(at) });
}

/// A room's wall drawn as a kerb: walls as tall as the robot would hide the scene from every
/// view above it. (The floor, a slab below z = 0, is drawn whole.)
fn kerb(body: &mut ViewerBody) {
    const KERB: f64 = 0.12;
    if let ([part], true) = (body.parts.as_mut_slice(), body.pose[2] > 0.0) {
        if let PartShape::Box(size) = &mut part.shape {
            if size[2] > KERB {
                body.pose[2] += (KERB - size[2]) / 2.0;
                size[2] = KERB;
            }
        }
    }
}

/// The fill of a body: an item in its class's colour, as in the top view; the room grey; the
/// furniture wood.
fn colour(model: &Model, name: &str, class: &str, movable: bool) -> String {
    match model.scene.objects.iter().position(|o| o.name == name) {
        Some(o) if movable => class_colour(model, atamp_compiler::ir::ObjectId(o as u32)).to_string(),
        _ if class == "wall" => "#c8c8c0".to_string(),
        _ => "#b08d63".to_string(),
    }
}

/// Whether the viewer can play `model`'s plans: a spatial domain's, whose bodies have `pose3`
/// poses; a planar one is drawn from above.
pub fn playable(model: &Model) -> Result<(), TampError> {
    if model.spatial {
        return Ok(());
    }
    Err(TampError::model(
        format!(
            "the 3-D viewer plays domains whose bodies have `pose3` poses; `{}` is planar",
            model.domain.name
        ),
        "draw it from above instead: `--render FILE.svg`",
    ))
}

/// The viewer's plan of `plans`, carried out one after the other from the first one's start,
/// timed as `timed` (the trajectories of the same plans).
pub fn viewer_plan(
    model: &Model,
    plans: &[TampPlan],
    timed: &TrajectoryFile,
) -> Result<ViewerPlan, TampError> {
    playable(model)?;
    let first = plans.first().ok_or_else(|| TampError::model("no plans to draw", "give a task"))?;
    let mut bodies = bodies_of(model, first)?;
    let (robots, arms) = robots_of(model, first)?;
    // Each robot's base as the actions leave it, to place what it lets go of.
    let mut bases: Vec<[f64; 3]> = robots.iter().map(|r| r.base).collect();
    let mut actions = Vec::new();
    let mut offset = 0.0;
    for (plan, task) in plans.iter().zip(&timed.tasks) {
        let mut end_of_task: f64 = 0.0;
        for (step, action) in plan.steps.iter().zip(&task.actions) {
            let start = offset + action.start;
            let arm = action.arm.as_ref().map(arm_motion);
            let base = action.base.as_ref().map(base_motion);
            let duration = [arm.as_ref().map(|a| &a.points), base.as_ref()]
                .into_iter()
                .flatten()
                .filter_map(|points| points.last().map(|p| p.t))
                .fold(0.0, f64::max);
            let robot = step.motion.as_ref().map(|m| m.body.clone()).unwrap_or_default();
            if let (Some(motion), Some(r)) = (&step.motion, robots.iter().position(|x| x.name == robot)) {
                if motion.kind != MovedPart::Arm {
                    if let Some(last) = motion.path.last() {
                        bases[r] = [last[0], last[1], last[2]];
                    }
                }
                if let (Some(carried), Some(arm_motion)) = (&motion.carried, &arm) {
                    let at = |index: usize| start + arm_motion.points.get(index).map_or(0.0, |p| p.t);
                    if let Some(body) = bodies.iter_mut().find(|b| b.name == carried.item) {
                        // As the trajectory times it: a pick closes on the item at its first
                        // configuration holding it, a place lets go after its last.
                        if carried.from > 0 {
                            body.held.push(Hold {
                                robot: robot.clone(),
                                from: at(carried.from),
                                to: f64::INFINITY,
                                grip: pose_array(&carried.grip()),
                                rest: body.pose,
                            });
                        } else if let Some(hold) = body.held.last_mut() {
                            let [x, y, yaw] = bases[r];
                            let chain_base = pose3(x, y, 0.0, 0.0, 0.0, yaw) * arms[r].mount;
                            let q = &motion.path[carried.to.min(motion.path.len() - 1)];
                            let rest = carried
                                .held_pose(arms[r], &chain_base, q)
                                .map_err(|e| TampError::model(e.to_string(), "report this bug"))?;
                            hold.rest = pose_array(&rest);
                            hold.to = at(carried.to);
                        }
                    }
                }
            }
            actions.push(ViewerAction {
                task: task.task.clone(),
                action: action.action.clone(),
                cost: step.cost,
                robot,
                start,
                end: start + duration,
                arm,
                base,
            });
            end_of_task = end_of_task.max(action.start + duration);
        }
        offset += end_of_task;
    }
    for hold in bodies.iter_mut().flat_map(|b| b.held.iter_mut()) {
        hold.to = hold.to.min(offset);
    }
    let (floor, view) = framing(&bodies, &robots);
    let tasks: Vec<&str> = timed.tasks.iter().map(|t| t.task.as_str()).collect();
    Ok(ViewerPlan {
        title: format!("{}: {}", timed.planner, tasks.join(" then ")),
        duration: offset,
        floor,
        view,
        robots,
        bodies,
        actions,
    })
}

/// Every body in space where `plan` starts.
fn bodies_of(model: &Model, plan: &TampPlan) -> Result<Vec<ViewerBody>, TampError> {
    let situation = Situation::new(model, plan.start.clone(), &atamp_stdlib::Settings::default())?;
    let bodies = situation.scene.spatial.bodies().map(|(_, body)| {
        let mut parts = Vec::new();
        parts_of(&body.shape, &Pose3::identity(), &mut parts);
        let mut drawn = ViewerBody {
            name: body.name.clone(),
            colour: colour(model, &body.name, &body.class, body.is_movable()),
            movable: body.is_movable(),
            room: body.class == "wall",
            parts,
            pose: pose_array(&body.pose),
            held: Vec::new(),
        };
        if drawn.room {
            kerb(&mut drawn);
        }
        drawn
    });
    Ok(bodies.collect())
}

/// The robots with arms, where `plan` starts, and their arms in the same order.
fn robots_of<'m>(model: &'m Model, plan: &TampPlan) -> Result<(Vec<ViewerRobot>, Vec<&'m Arm>), TampError> {
    let (mut robots, mut arms) = (Vec::new(), Vec::new());
    for (robot, arm) in model.robots.iter().zip(&model.arms) {
        let Some(arm) = arm else { continue };
        let name = model.name(*robot).to_string();
        let path = model.domain.robots.iter().find(|r| r.object == *robot).and_then(|r| r.urdf.as_ref());
        let path = path
            .ok_or_else(|| TampError::model(format!("robot `{name}` has no URDF"), "give it `(:urdf …)`"))?;
        let urdf = std::fs::read_to_string(path).map_err(|e| {
            TampError::model(format!("cannot read {path}: {e}"), "check the robot's `(:urdf …)` path")
        })?;
        let base = plan.start.get(model.pose, &[*robot]).map(|p| model.floor_of(p)).unwrap_or([0.0; 3]);
        let names = arm.chain.joint_names(&arm.model).into_iter().map(str::to_string);
        let joints = names.zip(arm.conf.iter().copied()).collect();
        let tip = arm.model.links[arm.chain.tip].name.clone();
        robots.push(ViewerRobot { name, urdf, tip, base, joints });
        arms.push(arm);
    }
    Ok((robots, arms))
}

fn arm_motion(trajectory: &JointTrajectory) -> ArmMotion {
    ArmMotion {
        joint_names: trajectory.joint_names.clone(),
        points: trajectory
            .points
            .iter()
            .map(|p| Timed { t: seconds(&p.time_from_start), q: p.positions.clone() })
            .collect(),
    }
}

fn base_motion(path: &PathMessage) -> Vec<Timed> {
    let timed = |p: &crate::trajectory::PoseStamped| {
        let (position, o) = (&p.pose.position, &p.pose.orientation);
        Timed { t: seconds(&p.header.stamp), q: vec![position.x, position.y, 2.0 * o.z.atan2(o.w)] }
    };
    path.poses.iter().map(timed).collect()
}

/// A floor under everything and a view of the middle of it.
fn framing(bodies: &[ViewerBody], robots: &[ViewerRobot]) -> (Floor, View) {
    // The furniture, the items and the robots, not the room around them.
    let inside = bodies.iter().filter(|b| !b.room);
    let points = inside.map(|b| [b.pose[0], b.pose[1]]).chain(robots.iter().map(|r| [r.base[0], r.base[1]]));
    let (mut low, mut high) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            low[k] = low[k].min(p[k]);
            high[k] = high[k].max(p[k]);
        }
    }
    if !low[0].is_finite() {
        (low, high) = ([-1.0; 2], [1.0; 2]);
    }
    let centre = [(low[0] + high[0]) / 2.0, (low[1] + high[1]) / 2.0];
    let extent = (high[0] - low[0]).max(high[1] - low[1]);
    (
        Floor { centre, size: (extent + 2.0).ceil() },
        View { target: [centre[0], centre[1], 0.5], distance: (extent * 1.1).max(2.5) },
    )
}
