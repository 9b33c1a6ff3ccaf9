//! The benchmark scenes, as plain descriptions that serialise to JSON, so that atamp's planner
//! and a peer planner (OMPL, through `bench/motion/ompl_peer.py`) build the identical problem
//! from one file: a rigid planar robot crossing a walled room with ten boxes, and an arm
//! reaching into a box-shaped shelf. The arm's links are covered by spheres (see
//! [`atamp_robot::covering_spheres`]) so a peer can check them exactly as parry does.

use atamp_geometry::{pose2, Mobility, Pose3, Shape2, Shape3, World2, World3};
use atamp_robot::{covering_spheres, Chain, IkOptions, IkTarget, JointKind, RobotModel};
use nalgebra::{Point2, Point3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::error::MotionError;
use crate::joint_space::JointSpace;
use crate::obstacles::Obstacles;
use crate::se2::Se2Space;
use crate::space::ConfigurationSpace;

/// A box of the plane: centre, yaw and half extents.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanarBox {
    /// Its name.
    pub name: String,
    /// Centre x, y (m) and yaw (rad).
    pub pose: [f64; 3],
    /// Half width and half height (m).
    pub half: [f64; 2],
    /// Whether it is movable.
    pub movable: bool,
}

/// A planar motion problem: a robot made of disks among boxes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanarScene {
    /// The rectangle the robot's origin stays in: x min, y min, x max, y max (m).
    pub bounds: [f64; 4],
    /// The robot's disks in its frame: x, y, radius (m).
    pub robot_disks: Vec<[f64; 3]>,
    /// Walls and boxes.
    pub boxes: Vec<PlanarBox>,
    /// Start (x, y, θ).
    pub start: [f64; 3],
    /// Goal (x, y, θ).
    pub goal: [f64; 3],
    /// The most any point of the robot moves between two edge checks (m).
    pub resolution: f64,
    /// The planners' step (range), in the SE(2) metric |Δp| + |Δθ|.
    pub step_size: f64,
}

/// A walled 10 m × 6 m room split by a wall with a 1.2 m doorway, ten boxes of 0.4–0.8 m at
/// various headings, and a 0.7 m × 0.4 m robot (two disks) crossing from one corner to the other.
pub fn room_with_boxes() -> PlanarScene {
    let wall = |name: &str, x: f64, y: f64, w: f64, h: f64| PlanarBox {
        name: name.to_string(),
        pose: [x, y, 0.0],
        half: [w / 2.0, h / 2.0],
        movable: false,
    };
    let mut boxes = vec![
        wall("wall-south", 5.0, -0.05, 10.2, 0.1),
        wall("wall-north", 5.0, 6.05, 10.2, 0.1),
        wall("wall-west", -0.05, 3.0, 0.1, 6.2),
        wall("wall-east", 10.05, 3.0, 0.1, 6.2),
        wall("divider-low", 5.0, 1.1, 0.1, 2.2),
        wall("divider-high", 5.0, 4.7, 0.1, 2.6),
    ];
    let layout = [
        (2.0, 1.5, 0.3, 0.6, 0.6),
        (3.0, 3.0, 0.0, 0.8, 0.4),
        (1.5, 4.5, 0.7, 0.5, 0.5),
        (3.8, 5.0, 0.2, 0.6, 0.6),
        (4.2, 1.0, 1.0, 0.5, 0.7),
        (6.0, 2.0, 0.4, 0.6, 0.6),
        (6.5, 4.0, 0.0, 0.8, 0.5),
        (7.5, 1.2, 0.9, 0.6, 0.6),
        (8.2, 3.2, 0.3, 0.5, 0.8),
        (8.5, 4.6, 0.6, 0.6, 0.6),
    ];
    for (i, (x, y, yaw, w, h)) in layout.into_iter().enumerate() {
        boxes.push(PlanarBox {
            name: format!("box{i}"),
            pose: [x, y, yaw],
            half: [w / 2.0, h / 2.0],
            movable: true,
        });
    }
    PlanarScene {
        bounds: [0.0, 0.0, 10.0, 6.0],
        robot_disks: vec![[0.15, 0.0, 0.2], [-0.15, 0.0, 0.2]],
        boxes,
        start: [0.8, 0.8, 0.0],
        goal: [9.2, 5.3, std::f64::consts::FRAC_PI_2],
        resolution: 0.05,
        step_size: 1.5,
    }
}

impl PlanarScene {
    /// The scene's world.
    pub fn world(&self) -> Result<World2, MotionError> {
        let mut world = World2::new();
        for b in &self.boxes {
            let mobility = if b.movable { Mobility::Movable } else { Mobility::Fixed };
            let shape = Shape2::rectangle(2.0 * b.half[0], 2.0 * b.half[1]);
            let class = if b.movable { "box" } else { "wall" };
            world.add(&b.name, class, shape, pose2(b.pose[0], b.pose[1], b.pose[2]), mobility)?;
        }
        Ok(world)
    }

    /// The robot's shape.
    pub fn robot(&self) -> Shape2 {
        Shape2::Compound {
            parts: self
                .robot_disks
                .iter()
                .map(|d| (pose2(d[0], d[1], 0.0), Shape2::Disk { radius: d[2] }))
                .collect(),
        }
    }

    /// The robot's configuration space in `world` (built by [`PlanarScene::world`]).
    pub fn space<'w>(&self, world: &'w World2, obstacles: Obstacles) -> Result<Se2Space<'w>, MotionError> {
        let [x0, y0, x1, y1] = self.bounds;
        Se2Space::new(
            world,
            &self.robot(),
            Point2::new(x0, y0),
            Point2::new(x1, y1),
            self.resolution,
            obstacles,
        )
    }
}

/// A joint of the arm scene's chain, in the form a peer's forward kinematics reads.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmJoint {
    /// Its name.
    pub name: String,
    /// `fixed`, `revolute`, `continuous` or `prismatic`.
    pub kind: String,
    /// Origin translation in the parent link's frame (m).
    pub origin_xyz: [f64; 3],
    /// Origin rotation as a quaternion x, y, z, w.
    pub origin_xyzw: [f64; 4],
    /// Unit axis in the joint frame.
    pub axis: [f64; 3],
    /// Position limits, absent for fixed and continuous joints.
    pub limits: Option<[f64; 2]>,
}

/// A ball on the arm: the joint whose child link carries it, its centre in that link's frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmSphere {
    /// Index into the scene's joints.
    pub joint: usize,
    /// Centre in the link frame (m).
    pub center: [f64; 3],
    /// Radius (m).
    pub radius: f64,
}

/// An axis-aligned box of space.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AxisBox {
    /// Its name.
    pub name: String,
    /// Centre (m).
    pub center: [f64; 3],
    /// Half extents (m).
    pub half: [f64; 3],
}

/// An arm motion problem: a chain of joints covered by spheres, among axis-aligned boxes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmScene {
    /// The chain's joints, base first (fixed ones included).
    pub joints: Vec<ArmJoint>,
    /// The chain base's pose in the world: translation and quaternion x, y, z, w.
    pub base_xyz: [f64; 3],
    /// The chain base's rotation.
    pub base_xyzw: [f64; 4],
    /// The balls covering the links.
    pub spheres: Vec<ArmSphere>,
    /// The shelf's boards.
    pub boxes: Vec<AxisBox>,
    /// Start configuration, one value per movable joint.
    pub start: Vec<f64>,
    /// Goal configuration.
    pub goal: Vec<f64>,
    /// The most any point of the arm moves between two edge checks (m).
    pub resolution: f64,
    /// The planners' step (range) in joint space (rad).
    pub step_size: f64,
    /// Per movable joint, the bound on how far it moves the arm's surface per radian (m/rad).
    pub reach: Vec<f64>,
}

/// The arm scene built, for atamp's planner: the sphere-covered robot, its chain and its world.
pub struct ArmProblem {
    /// The robot with sphere collisions on the chain's links.
    pub model: RobotModel,
    /// The chain.
    pub chain: Chain,
    /// The chain base's pose.
    pub base: Pose3,
    /// The shelf.
    pub world: World3,
}

impl ArmProblem {
    /// The arm's configuration space.
    pub fn space(&self, resolution: f64) -> Result<JointSpace<'_>, MotionError> {
        JointSpace::new(&self.model, &self.chain, self.base, &self.world, resolution, Obstacles::all())
    }
}

fn shelf_boards() -> Vec<AxisBox> {
    let board = |name: &str, center: [f64; 3], size: [f64; 3]| AxisBox {
        name: name.to_string(),
        center,
        half: [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0],
    };
    // A shelf 0.4 m deep and 0.9 m wide, its open face 0.75 m in front of the world's origin, with boards
    // at 0.55, 0.85 and 1.15 m: two compartments 0.26 m high.
    vec![
        board("shelf-bottom", [0.95, 0.0, 0.55], [0.44, 0.94, 0.04]),
        board("shelf-middle", [0.95, 0.0, 0.85], [0.44, 0.94, 0.04]),
        board("shelf-top", [0.95, 0.0, 1.15], [0.44, 0.94, 0.04]),
        board("shelf-back", [1.19, 0.0, 0.85], [0.04, 0.94, 0.64]),
        board("shelf-left", [0.95, 0.45, 0.85], [0.44, 0.04, 0.64]),
        board("shelf-right", [0.95, -0.45, 0.85], [0.44, 0.04, 0.64]),
    ]
}

/// Which arm reaches into the shelf.
#[derive(Clone, Debug)]
pub struct ArmSetup<'a> {
    /// The robot.
    pub robot: &'a RobotModel,
    /// The chain's base link.
    pub base_link: &'a str,
    /// The chain's tip link: the gripper's frame, its x axis pointing out of the hand.
    pub tip_link: &'a str,
    /// The chain base's pose in the world.
    pub mount: Pose3,
    /// The start configuration, clear of the shelf.
    pub start: Vec<f64>,
}

/// An arm (the benchmark uses Fetch's seven arm joints), its links covered by spheres, reaching
/// from its start into the shelf's lower compartment. The goal is an IK solution, collision-free,
/// for the tip 0.2 m inside the compartment, level, pointing in; it is found once with a fixed
/// seed, so the scene is the same on every run.
pub fn shelf_reach(setup: &ArmSetup<'_>) -> Result<(ArmScene, ArmProblem), MotionError> {
    let mut model = setup.robot.clone();
    let chain = Chain::new(&model, setup.base_link, setup.tip_link)?;
    // Only the chain's own links are covered: what hangs off it (the fingers) has its shapes
    // taken away, so that the scene's checker, which the peer reproduces from the balls alone,
    // has nothing else to check.
    for (link, mount) in chain.moved_links(&model).into_iter().enumerate() {
        if mount.is_some_and(|(carrier, _)| carrier != link) {
            model.links[link].collisions.clear();
        }
    }
    let mut spheres = Vec::new();
    for (index, &j) in chain.joints.iter().enumerate() {
        let link = model.joints[j].child;
        let mut balls = Vec::new();
        for (origin, shape) in &model.links[link].collisions {
            balls.extend(covering_spheres(shape, origin));
        }
        for ball in &balls {
            spheres.push(ArmSphere { joint: index, center: ball.center.coords.into(), radius: ball.radius });
        }
        model.links[link].collisions = balls
            .iter()
            .map(|b| {
                (Pose3::translation(b.center.x, b.center.y, b.center.z), Shape3::Sphere { radius: b.radius })
            })
            .collect();
    }
    let mount = setup.mount;
    let boxes = shelf_boards();
    let mut world = World3::new();
    for b in &boxes {
        let shape = Shape3::cuboid(2.0 * b.half[0], 2.0 * b.half[1], 2.0 * b.half[2]);
        let pose = Pose3::translation(b.center[0], b.center[1], b.center[2]);
        world.add(&b.name, "shelf", shape, pose, Mobility::Fixed)?;
    }
    let problem = ArmProblem { model, chain, base: mount, world };
    let resolution = 0.02;
    let space = problem.space(resolution)?;
    let start = setup.start.clone();
    // The gripper frame 0.2 m inside the lower compartment, level, pointing into the shelf.
    let inside = mount.inverse() * Point3::new(0.98, -0.1, 0.70);
    let target = IkTarget { position: inside.coords, orientation: Some(mount.rotation.inverse()) };
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut goal = None;
    for _ in 0..200 {
        let initial = atamp_robot::ik::random_configuration(space.limits(), &mut rng);
        let options = IkOptions { restarts: 0, ..IkOptions::default() };
        if let Some(q) =
            atamp_robot::solve_ik(&problem.model, &problem.chain, &target, &initial, &options, &mut rng)?
        {
            if space.is_valid(&q)? {
                goal = Some(q);
                break;
            }
        }
    }
    let goal = goal.ok_or(MotionError::NoGoal)?;
    let reach = space.shapes().reach.clone();
    let joints = problem
        .chain
        .joints
        .iter()
        .map(|&j| {
            let joint = &problem.model.joints[j];
            let q = joint.origin.rotation.quaternion();
            ArmJoint {
                name: joint.name.clone(),
                kind: match joint.kind {
                    JointKind::Fixed => "fixed",
                    JointKind::Revolute => "revolute",
                    JointKind::Continuous => "continuous",
                    JointKind::Prismatic => "prismatic",
                }
                .to_string(),
                origin_xyz: joint.origin.translation.vector.into(),
                origin_xyzw: [q.i, q.j, q.k, q.w],
                axis: joint.axis.into_inner().into(),
                limits: joint.limits.map(|(lower, upper)| [lower, upper]),
            }
        })
        .collect();
    let q = mount.rotation.quaternion();
    let scene = ArmScene {
        joints,
        base_xyz: mount.translation.vector.into(),
        base_xyzw: [q.i, q.j, q.k, q.w],
        spheres,
        boxes,
        start,
        goal,
        resolution,
        step_size: 1.5,
        reach,
    };
    Ok((scene, problem))
}
