//! What builtins compute on: a planar world (floors, bases, boxes), a spatial world (shelves,
//! items), the robots, the domain's classes, named regions, and the settings of the queries.

use std::collections::BTreeMap;
use std::sync::Arc;

use atamp_geometry::{
    pose3, yaw_of, BodyId, Dimension, Pose2, Pose3, Probe, Region2, Shape2, Shape3, Spatial, World2, World3,
};
use atamp_motion::PlannerOptions;
use atamp_robot::{Chain, IkOptions, RobotModel};
use nalgebra::{Point2, Point3};

use crate::error::BuiltinError;
use crate::memo::Memo;
use crate::value::Region;

/// A robot's arm: its kinematics, where it is mounted, where it is, and its gripper.
#[derive(Clone, Debug)]
pub struct Arm {
    /// The robot's model.
    pub model: RobotModel,
    /// The chain from the mount to the gripper's frame.
    pub chain: Chain,
    /// The chain base's pose in the robot's base frame.
    pub mount: Pose3,
    /// The arm's current configuration.
    pub conf: Vec<f64>,
    /// The gripper's shape in the chain tip's frame, its x axis the approach direction.
    pub gripper: Shape3,
}

/// A robot of the scene: a body of the planar world (its base footprint) and perhaps an arm.
#[derive(Clone, Debug)]
pub struct SceneRobot {
    /// Its name, also the name of its base body in the planar world.
    pub name: String,
    /// Its arm, if it has one.
    pub arm: Option<Arm>,
    /// The item its gripper holds and the item's pose in the gripper's frame: set by the arm
    /// motion that picks it up, cleared by the one that sets it down. Base motions carry it with
    /// the arm in its carry configuration.
    pub holding: Option<(String, Pose3)>,
}

impl SceneRobot {
    /// After an arm motion of this robot: holding what a pick took hold of, empty-handed after
    /// a place; a motion that handles no item changes nothing.
    pub fn after_arm_motion(&mut self, motion: &crate::value::Motion) {
        use crate::value::Handling;
        if let Some(pending) = &motion.pending {
            match &pending.handling {
                Handling::Picks { item, grip } if pending.round_trip => {
                    self.holding = Some((item.clone(), *grip))
                }
                Handling::Places { .. } => self.holding = None,
                _ => {}
            }
        } else if let Some(carried) = &motion.carried {
            self.holding =
                (carried.to + 1 == motion.path.len()).then(|| (carried.item.clone(), carried.grip));
        }
    }
}

/// How finely and how long the builtins' queries work.
#[derive(Clone, Debug)]
pub struct Settings {
    /// The area base motions and routes stay in.
    pub area: Region2,
    /// The most any robot point moves between two edge checks (m).
    pub resolution: f64,
    /// The same for arm motions (m): finer, since an arm passes by shelves a few centimetres
    /// thick, which a coarser check could step over.
    pub arm_resolution: f64,
    /// The grid step of route queries (m).
    pub route_resolution: f64,
    /// The motion planner's settings (the seed is drawn from the call's random stream).
    pub planner: PlannerOptions,
    /// The inverse-kinematics solver's settings.
    pub ik: IkOptions,
    /// How far before a grasp an arm's straight approach starts (m): the pre-grasp stands
    /// this far back along the gripper's approach axis.
    pub approach: f64,
    /// How high a pick lifts an item off what it stands on before drawing it back (m).
    pub lift: f64,
    /// How many candidate poses or IK solutions a builtin draws before giving up.
    pub attempts: usize,
    /// Whether arm motions check their waypoints only (IK at the pre-grasp and the grasp, the
    /// straight approach between them) and leave the path from the current configuration to be
    /// planned later: an arm motion changes whether a plan is feasible, not what it costs, so a
    /// decision ranks its candidates on these checks and plans arm paths for the one it keeps.
    pub defer_arm_paths: bool,
    /// The iterations an arm's path search may take (its other settings are `planner`'s): arm
    /// paths are planned only for plans a decision keeps, so they can search longer than a
    /// drive, which every candidate plans.
    pub arm_iterations: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            area: Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(10.0, 10.0) },
            resolution: 0.05,
            arm_resolution: 0.01,
            route_resolution: 0.1,
            planner: PlannerOptions::default(),
            ik: IkOptions::default(),
            approach: 0.1,
            lift: 0.02,
            attempts: 32,
            defer_arm_paths: false,
            arm_iterations: 20000,
        }
    }
}

/// Everything builtins see.
#[derive(Debug, Default)]
pub struct Scene {
    /// Bodies on the floor: robot bases, boxes, walls, furniture footprints.
    pub planar: World2,
    /// Bodies in space: shelves, tables, items.
    pub spatial: World3,
    /// The robots.
    pub robots: Vec<SceneRobot>,
    /// The domain's object types, in the order of one-hot columns.
    pub classes: Vec<String>,
    /// Each type's ancestors, for queries that select bodies of a type and its subtypes.
    pub supertypes: BTreeMap<String, Vec<String>>,
    /// Named regions (room floors, shelves' insides).
    pub regions: BTreeMap<String, Region>,
    /// The solid of every spatial body, placed or not, by name: a sampler that sets a body
    /// down before it stands anywhere (a scene generator's first draw) reads its shape here.
    pub solids: Arc<BTreeMap<String, Shape3>>,
    /// The queries' settings.
    pub settings: Settings,
    /// Answers of the builtins that depend on nothing but their arguments and the world.
    pub memo: Memo,
    /// Which of the routes that cross the fewest movable bodies the obstruction queries name
    /// (`std/obstructs-visit` and its kin): 0 the shortest; any other value breaks ties between
    /// routes crossing equally many by weights it draws for the bodies, so that plans refined
    /// under different variants may move different bodies where more than one set clears the
    /// way. A refinement planner sets it per solve.
    pub route_variant: u64,
}

/// Where an object is: in the plane, in space, or both.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Placement {
    /// A body of the planar world.
    Planar(BodyId),
    /// A body of the spatial world.
    Spatial(BodyId),
}

impl Scene {
    /// The robot with this name.
    pub fn robot(&self, name: &str) -> Result<&SceneRobot, BuiltinError> {
        self.robots
            .iter()
            .find(|r| r.name == name)
            .ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
    }

    /// Whether `class` is `type_` or one of its subtypes.
    pub fn is_a(&self, class: &str, type_: &str) -> bool {
        class == type_
            || self.supertypes.get(class).is_some_and(|ancestors| ancestors.iter().any(|a| a == type_))
    }

    /// The body named `name`, the planar world's first.
    pub(crate) fn placement(&self, name: &str) -> Result<Placement, BuiltinError> {
        if let Some(id) = self.planar.find(name) {
            return Ok(Placement::Planar(id));
        }
        self.spatial
            .find(name)
            .map(Placement::Spatial)
            .ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
    }

    /// The solid of the spatial body called `name`: its body's, else the one it has unplaced
    /// (in `solids`).
    pub fn solid(&self, name: &str) -> Result<&Shape3, BuiltinError> {
        if let Some(id) = self.spatial.find(name) {
            return Ok(&self.spatial.body(id)?.shape);
        }
        self.solids.get(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))
    }

    /// The corners of a spatial body's bounding box about its own origin, upright: placed or not
    /// (a body not placed yet has its shape in `solids`).
    pub fn upright_bounds(&self, name: &str) -> Result<(Point3<f64>, Point3<f64>), BuiltinError> {
        let bounds = match self.spatial.find(name) {
            Some(id) => self.spatial.body(id)?.probe.bounds(&Pose3::identity()),
            None => {
                let shape =
                    self.solids.get(name).ok_or_else(|| BuiltinError::UnknownObject(name.to_string()))?;
                Probe::<Spatial>::new(shape)?.bounds(&Pose3::identity())
            }
        };
        let (low, high) = Spatial::bounds_corners(&bounds);
        Ok((Point3::from(low), Point3::from(high)))
    }

    /// A robot's base pose in the plane.
    pub fn base_pose(&self, robot: &str) -> Result<Pose2, BuiltinError> {
        let id = self.planar.find(robot).ok_or_else(|| BuiltinError::UnknownObject(robot.to_string()))?;
        Ok(self.planar.body(id)?.pose)
    }

    /// The floor a robot's base covers as it drives: its footprint, which holds the arm in its
    /// carry configuration, and the disk about the item it holds there, seen from above.
    /// Furniture covers its own footprint on the floor, so a drive this shape passes touches
    /// nothing in space either.
    pub fn base_shape(&self, robot: &str) -> Result<Shape2, BuiltinError> {
        let id = self.planar.find(robot).ok_or_else(|| BuiltinError::UnknownObject(robot.to_string()))?;
        let shape = self.planar.body(id)?.shape.clone();
        let scene_robot = self.robot(robot)?;
        let (Some(arm), Some((item, grip))) = (&scene_robot.arm, &scene_robot.holding) else {
            return Ok(shape);
        };
        let solid = self.solid(item)?;
        let held = arm.mount * arm.chain.tip_pose(&arm.model, &arm.conf)? * grip;
        let (centre, radius) = Spatial::bounding_sphere(Probe::<Spatial>::new(solid)?.collider(), &held);
        let disk = (atamp_geometry::pose2(centre.x, centre.y, 0.0), Shape2::Disk { radius });
        Ok(Shape2::Compound { parts: vec![(atamp_geometry::pose2(0.0, 0.0, 0.0), shape), disk] })
    }

    /// A robot's base pose in space: its planar pose on the floor (z = 0).
    pub fn base_pose3(&self, robot: &str) -> Result<Pose3, BuiltinError> {
        let base = self.base_pose(robot)?;
        Ok(pose3(base.translation.x, base.translation.y, 0.0, 0.0, 0.0, yaw_of(&base)))
    }
}
