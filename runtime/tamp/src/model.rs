//! What refinement knows of a compiled domain and one of its scenes: which objects are bodies
//! and with what shapes (planar, or spatial where poses are `pose3`), which are robots and with
//! what arms, which the actions move, where the walls are, and the named regions. Built once per
//! domain and scene; every solve shares it.

use std::collections::BTreeMap;

use atamp_compiler::ir::{self, Change, FunctionId, ObjectId, ShapeDef, ShapeTarget, TypeId, ValueType};
use atamp_geometry::{pose2, pose3, Shape2, Shape3};
use atamp_stdlib::scene::Arm;
use atamp_stdlib::Region;
use nalgebra::{Point2, Vector2};

use crate::error::TampError;
use crate::regions::literal_region;
use crate::robots::build_robot;
use crate::shapes::{footprint, planar_shape, spatial_shape};

/// The name of the state variable that places bodies: `(pose ?b)`.
pub const POSE_FUNCTION: &str = "pose";
/// The root type, `types[0]` of every domain.
pub const ROOT_TYPE: &str = "object";
/// The type whose objects (and its subtypes') are robots.
pub const ROBOT_TYPE: &str = ir::ROBOT_TYPE;
/// How thick the walls around the workspace are, and the floor below it (m).
const WALL_THICKNESS: f64 = 0.2;
/// How tall the walls stand in a spatial domain (m): above any arm's reach.
const WALL_HEIGHT: f64 = 3.0;

/// A compiled domain and scene, read for refinement.
#[derive(Clone, Debug)]
pub struct Model {
    /// The domain.
    pub domain: ir::Domain,
    /// The scene: objects, explicit values and random placements.
    pub scene: ir::Scene,
    /// The task distribution of the domain, if the files hold one.
    pub tasks: Option<ir::TaskDistribution>,
    /// The `pose` state variable.
    pub pose: FunctionId,
    /// Whether bodies are placed in space (`pose` is a `pose3`) rather than in the plane.
    pub spatial: bool,
    /// Each object's shape on the floor: a planar body's own, a robot's base footprint, and in
    /// space a fixed body's footprint (which base motions avoid); `None` for other objects.
    pub shapes: Vec<Option<Shape2>>,
    /// Each object's solid in space, where bodies are spatial; `None` for robots and objects
    /// that are not bodies.
    pub solids: Vec<Option<Shape3>>,
    /// Whether an action's effect assigns each object's pose: such bodies are movable.
    pub movable: Vec<bool>,
    /// The robots, in object order: the domain's `(:robot …)` and the objects of type `robot`.
    pub robots: Vec<ObjectId>,
    /// Each robot's arm, in the order of `robots`.
    pub arms: Vec<Option<Arm>>,
    /// The workspace rectangle; walls enclose it.
    pub workspace: (Point2<f64>, Point2<f64>),
    /// Named regions, by their case as written ([`ir::region_case`]): a plain region by its
    /// name, a family's case for constants as `(NAME CONSTANT…)`: a `rect` is a region of the
    /// plane, a `box` of space. A family over variables is not here: the interpreter computes
    /// it.
    pub regions: BTreeMap<String, Region>,
    /// Each type with its ancestors, nearest first (itself first).
    pub lineage: Vec<Vec<TypeId>>,
}

impl Model {
    /// Reads `scene` of `program` (its domain is the scene's), with the program's first task
    /// distribution of that domain.
    pub fn new(program: &ir::Program, scene: usize) -> Result<Model, TampError> {
        let scene = program.scenes.get(scene).cloned().ok_or_else(|| {
            TampError::model("the files define no scene", "add a `(define (scene NAME) (:domain D) …)`")
        })?;
        let domain = program.domains[scene.domain as usize].clone();
        let tasks = program.task_distributions.iter().find(|t| t.domain == scene.domain).cloned();
        let pose = domain
            .functions
            .iter()
            .position(|f| f.name == POSE_FUNCTION && f.continuous && f.parameters.len() == 1)
            .map(|i| FunctionId(i as u32))
            .ok_or_else(|| {
                TampError::model(
                    format!("domain `{}` has no `(pose ?b)` state variable", domain.name),
                    "declare `(:state (pose ?b - body) - pose2)`: refinement places bodies by it",
                )
            })?;
        let spatial = match domain.functions[pose.0 as usize].value {
            ValueType::Pose2 => false,
            ValueType::Pose3 => true,
            _ => {
                return Err(TampError::model(
                    "`pose` places bodies: it must be a `pose2` (in the plane) or a `pose3` (in space)",
                    "declare `(:state (pose ?b - body) - pose2)` or `… - pose3)`",
                ))
            }
        };
        let lineage = lineage(&domain);
        let workspace = match &domain.workspace {
            Some(ir::RegionSpec::Rect([x0, y0, x1, y1])) => (Point2::new(*x0, *y0), Point2::new(*x1, *y1)),
            _ => {
                return Err(TampError::model(
                    format!("domain `{}` has no planar `(:workspace (rect …))`", domain.name),
                    "add `(:workspace (rect X-MIN Y-MIN X-MAX Y-MAX))`: bodies and motions stay inside it",
                ))
            }
        };
        let mut regions = BTreeMap::new();
        for region in &domain.regions {
            let for_constants = region.arguments.iter().all(Option::is_some);
            // A family over variables, and a region with a computed part, are the
            // interpreter's to compute.
            let Some(built) = literal_region(&region.body).filter(|_| for_constants) else { continue };
            regions.insert(region.case(), built?);
        }
        let mut model = Model {
            shapes: Vec::new(),
            solids: Vec::new(),
            movable: Vec::new(),
            robots: Vec::new(),
            arms: Vec::new(),
            domain,
            scene,
            tasks,
            pose,
            spatial,
            workspace,
            regions,
            lineage,
        };
        model.robots = (0..model.scene.objects.len() as u32)
            .map(ObjectId)
            .filter(|o| model.is_a(*o, ROBOT_TYPE) || model.domain.robots.iter().any(|r| r.object == *o))
            .collect();
        model.movable = movable_objects(&model);
        let mut footprints = vec![None; model.scene.objects.len()];
        for robot in model.robots.clone() {
            let built = match model.domain.robots.iter().find(|r| r.object == robot) {
                Some(def) => build_robot(model.name(robot), def)?,
                None => crate::robots::BuiltRobot { arm: None, footprint: None },
            };
            model.arms.push(built.arm);
            footprints[robot.0 as usize] = built.footprint;
        }
        for (o, footprint) in footprints.into_iter().enumerate() {
            let object = ObjectId(o as u32);
            let (shape, solid) = model.shape_of(object, footprint)?;
            model.shapes.push(shape);
            model.solids.push(solid);
        }
        if model.robots.len() != 1 {
            return Err(TampError::model(
                format!(
                    "refinement needs one robot, scene `{}` has {}",
                    model.scene.name,
                    model.robots.len()
                ),
                "declare one object of type `robot`, e.g. `(:constants robot - robot)`",
            ));
        }
        Ok(model)
    }

    /// An object's name.
    pub fn name(&self, object: ObjectId) -> &str {
        self.scene.objects.get(object.0 as usize).map_or("?", |o| o.name.as_str())
    }

    /// The object called `name`.
    pub fn object(&self, name: &str) -> Option<ObjectId> {
        let name = name.to_ascii_lowercase();
        self.scene.objects.iter().position(|o| o.name == name).map(|i| ObjectId(i as u32))
    }

    /// A type's name.
    pub fn type_name(&self, type_: TypeId) -> &str {
        self.domain.types.get(type_.0 as usize).map_or("object", |t| t.name.as_str())
    }

    /// Whether `object` is of the type named `type_` or one of its subtypes.
    pub fn is_a(&self, object: ObjectId, type_: &str) -> bool {
        let Some(o) = self.scene.objects.get(object.0 as usize) else { return false };
        self.lineage[o.type_.0 as usize].iter().any(|t| self.type_name(*t) == type_)
    }

    /// Whether `object` lies in one of the types of `set`.
    pub fn in_types(&self, object: ObjectId, set: &ir::TypeSet) -> bool {
        let Some(o) = self.scene.objects.get(object.0 as usize) else { return false };
        self.lineage[o.type_.0 as usize].iter().any(|t| set.0.contains(t))
    }

    /// The objects within a type set, in id order.
    pub fn objects_in(&self, set: &ir::TypeSet) -> Vec<ObjectId> {
        (0..self.scene.objects.len() as u32).map(ObjectId).filter(|o| self.in_types(*o, set)).collect()
    }

    /// The one robot.
    pub fn robot(&self) -> ObjectId {
        self.robots[0]
    }

    /// The walls around the workspace: name and pose of each of four boxes, and their shapes.
    pub fn walls(&self) -> Vec<(String, Shape2, atamp_geometry::Pose2)> {
        self.wall_boxes()
            .into_iter()
            .map(|(name, [w, h], [x, y])| (name, Shape2::rectangle(w, h), pose2(x, y, 0.0)))
            .collect()
    }

    /// In a spatial domain, the walls as solids standing on the floor and the floor itself, a
    /// slab below z = 0 under the workspace and walls, so that no arm reaches through them;
    /// nothing in a planar domain.
    pub fn walls_in_space(&self) -> Vec<(String, Shape3, atamp_geometry::Pose3)> {
        if !self.spatial {
            return Vec::new();
        }
        let (min, max) = self.workspace;
        let t = WALL_THICKNESS;
        let floor = (
            "floor".to_string(),
            Shape3::cuboid(max.x - min.x + 2.0 * t, max.y - min.y + 2.0 * t, t),
            pose3((min.x + max.x) / 2.0, (min.y + max.y) / 2.0, -t / 2.0, 0.0, 0.0, 0.0),
        );
        let standing = self.wall_boxes().into_iter().map(|(name, [w, h], [x, y])| {
            (name, Shape3::cuboid(w, h, WALL_HEIGHT), pose3(x, y, WALL_HEIGHT / 2.0, 0.0, 0.0, 0.0))
        });
        std::iter::once(floor).chain(standing).collect()
    }

    /// Each wall's name, size (x, y) and centre.
    fn wall_boxes(&self) -> Vec<(String, [f64; 2], [f64; 2])> {
        let (min, max) = self.workspace;
        let (w, h, t) = (max.x - min.x, max.y - min.y, WALL_THICKNESS);
        let centre = Vector2::new((min.x + max.x) / 2.0, (min.y + max.y) / 2.0);
        vec![
            ("wall-south".into(), [w + 2.0 * t, t], [centre.x, min.y - t / 2.0]),
            ("wall-north".into(), [w + 2.0 * t, t], [centre.x, max.y + t / 2.0]),
            ("wall-west".into(), [t, h], [min.x - t / 2.0, centre.y]),
            ("wall-east".into(), [t, h], [max.x + t / 2.0, centre.y]),
        ]
    }

    /// The coordinates of `pose` for a body standing on the floor at x, y and yaw: those three
    /// in the plane, a `pose3` at height 0 turned by yaw in space.
    pub fn pose_on_floor(&self, floor: &[f64]) -> Vec<f64> {
        let c = |i: usize| floor.get(i).copied().unwrap_or(0.0);
        if self.spatial {
            vec![c(0), c(1), 0.0, 0.0, 0.0, c(2)]
        } else {
            floor.to_vec()
        }
    }

    /// Where on the floor a body's pose puts it: x, y and yaw (a `pose3`'s sixth coordinate).
    pub fn floor_of(&self, pose: &[f64]) -> [f64; 3] {
        let c = |i: usize| pose.get(i).copied().unwrap_or(0.0);
        if self.spatial {
            [c(0), c(1), c(5)]
        } else {
            [c(0), c(1), c(2)]
        }
    }

    /// Whether `object` is a robot.
    pub fn is_robot(&self, object: ObjectId) -> bool {
        self.robots.contains(&object)
    }

    /// An object's shape on the floor and its solid in space. A robot stands on the floor: its
    /// declared shape is planar, else it is its URDF base's `footprint`. In a planar domain every
    /// body is planar; in a spatial one bodies are solids, and a fixed solid also covers its
    /// footprint on the floor.
    fn shape_of(
        &self,
        object: ObjectId,
        footprint_of_robot: Option<Shape2>,
    ) -> Result<(Option<Shape2>, Option<Shape3>), TampError> {
        let declared = self.declared_shape(object);
        if self.is_robot(object) {
            let planar = declared.map(|def| planar_shape(&def.shape)).transpose()?;
            return Ok((planar.or(footprint_of_robot), None));
        }
        let Some(def) = declared else { return Ok((None, None)) };
        if !self.spatial {
            return Ok((Some(planar_shape(&def.shape)?), None));
        }
        let solid = spatial_shape(&def.shape)?;
        let on_floor = (!self.movable[object.0 as usize]).then(|| footprint(&solid));
        Ok((on_floor, Some(solid)))
    }

    /// The shape declared for `object`: its own, else its nearest type's that has one.
    fn declared_shape(&self, object: ObjectId) -> Option<&ShapeDef> {
        let own = self.domain.shapes.iter().find(|s| s.target == ShapeTarget::Object(object));
        let type_ = self.scene.objects[object.0 as usize].type_;
        own.or_else(|| {
            self.lineage[type_.0 as usize]
                .iter()
                .find_map(|t| self.domain.shapes.iter().find(|s| s.target == ShapeTarget::Type(*t)))
        })
    }
}

/// Each type with its ancestors, breadth-first from itself.
fn lineage(domain: &ir::Domain) -> Vec<Vec<TypeId>> {
    (0..domain.types.len())
        .map(|t| {
            let mut out = vec![TypeId(t as u32)];
            let mut next = 0;
            while next < out.len() {
                for parent in &domain.types[out[next].0 as usize].parents {
                    if !out.contains(parent) {
                        out.push(*parent);
                    }
                }
                next += 1;
            }
            out
        })
        .collect()
}

/// Objects whose pose some action assigns: those the robot may move.
fn movable_objects(model: &Model) -> Vec<bool> {
    let mut movable = vec![false; model.scene.objects.len()];
    for action in &model.domain.actions {
        for effect in &action.effects {
            let Change::Assign { function, arguments, .. } = &effect.change else { continue };
            if *function != model.pose {
                continue;
            }
            let objects = match arguments.first() {
                Some(ir::Argument::Object(o)) => vec![*o],
                Some(ir::Argument::Variable(slot)) => {
                    match action.variables.get(*slot as usize).map(|v| &v.type_) {
                        Some(ir::VariableType::Objects(set)) => model.objects_in(set),
                        _ => Vec::new(),
                    }
                }
                None => Vec::new(),
            };
            for o in objects {
                movable[o.0 as usize] = true;
            }
        }
    }
    movable
}
