//! The continuous state (every state variable's value) and the situation refinement works in:
//! that state with the worlds of bodies built from it (the floor's, and in a spatial domain the
//! space's), kept in step on every change.

use std::collections::BTreeMap;

use atamp_compiler::ir::{self, FunctionId, ObjectId};
use atamp_geometry::{pose2, pose3, BodyId, Mobility, Region2};
use atamp_stdlib::{Scene, SceneRobot, Settings};
use serde::{Deserialize, Serialize};

use crate::error::TampError;
use crate::model::Model;

/// Every continuous state variable's value: `(function, arguments) → coordinates`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ContinuousState {
    /// The values, in a fixed order.
    pub values: BTreeMap<(FunctionId, Vec<ObjectId>), Vec<f64>>,
}

/// One value of a continuous state, by name: what plan and scene files hold.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NamedValue {
    /// The state variable, e.g. `pose`.
    pub function: String,
    /// Its arguments, e.g. `["b3"]`.
    pub arguments: Vec<String>,
    /// The coordinates (x, y, yaw for a pose2).
    pub value: Vec<f64>,
}

impl ContinuousState {
    /// The explicit values of a scene's `:init`.
    pub fn from_scene(scene: &ir::Scene, domain: &ir::Domain) -> ContinuousState {
        let mut values = BTreeMap::new();
        for value in &scene.values {
            let continuous = domain.functions.get(value.function.0 as usize).is_some_and(|f| f.continuous);
            if let (true, ir::Value::Vector(v)) = (continuous, &value.value) {
                values.insert((value.function, value.arguments.clone()), v.clone());
            }
        }
        ContinuousState { values }
    }

    /// A value.
    pub fn get(&self, function: FunctionId, arguments: &[ObjectId]) -> Option<&[f64]> {
        self.values.get(&(function, arguments.to_vec())).map(Vec::as_slice)
    }

    /// The values by name, in order.
    pub fn named(&self, model: &Model) -> Vec<NamedValue> {
        self.values
            .iter()
            .map(|((function, arguments), value)| NamedValue {
                function: model.domain.functions[function.0 as usize].name.clone(),
                arguments: arguments.iter().map(|a| model.name(*a).to_string()).collect(),
                value: value.clone(),
            })
            .collect()
    }

    /// The state named values describe.
    pub fn from_named(model: &Model, named: &[NamedValue]) -> Result<ContinuousState, TampError> {
        let mut values = BTreeMap::new();
        for value in named {
            let function = model
                .domain
                .functions
                .iter()
                .position(|f| f.name == value.function && f.continuous)
                .ok_or_else(|| {
                    TampError::model(
                        format!("no state variable `{}` in domain `{}`", value.function, model.domain.name),
                        "write values of the domain's `:state` variables only",
                    )
                })?;
            let arguments = value
                .arguments
                .iter()
                .map(|a| {
                    model.object(a).ok_or_else(|| {
                        TampError::model(
                            format!("no object `{a}` in scene `{}`", model.scene.name),
                            "use the scene's objects",
                        )
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            values.insert((FunctionId(function as u32), arguments), value.value.clone());
        }
        Ok(ContinuousState { values })
    }
}

/// A continuous state with its worlds: what builtins see.
#[derive(Debug)]
pub struct Situation {
    /// The values.
    pub state: ContinuousState,
    /// The world, regions and settings builtins compute on.
    pub scene: Scene,
    /// Each object's body on the floor, once it has a pose.
    bodies: Vec<Option<BodyId>>,
    /// Each object's body in space, once it has a pose.
    solids: Vec<Option<BodyId>>,
}

impl Clone for Situation {
    fn clone(&self) -> Self {
        Situation {
            state: self.state.clone(),
            scene: clone_scene(&self.scene),
            bodies: self.bodies.clone(),
            solids: self.solids.clone(),
        }
    }
}

fn clone_scene(scene: &Scene) -> Scene {
    Scene {
        planar: scene.planar.clone(),
        spatial: scene.spatial.clone(),
        robots: scene.robots.clone(),
        classes: scene.classes.clone(),
        supertypes: scene.supertypes.clone(),
        regions: scene.regions.clone(),
        solids: scene.solids.clone(),
        settings: scene.settings.clone(),
        memo: scene.memo.clone(),
        route_variant: scene.route_variant,
    }
}

impl Situation {
    /// The situation of `state`: walls, then every body with a pose, in object order; robots
    /// with their arms.
    pub fn new(model: &Model, state: ContinuousState, settings: &Settings) -> Result<Situation, TampError> {
        let mut scene = Scene::default();
        for (name, shape, pose) in model.walls() {
            scene.planar.add(&name, "wall", shape, pose, Mobility::Fixed)?;
        }
        for (name, shape, pose) in model.walls_in_space() {
            scene.spatial.add(&name, "wall", shape, pose, Mobility::Fixed)?;
        }
        scene.robots = model
            .robots
            .iter()
            .zip(&model.arms)
            .map(|(r, arm)| SceneRobot { name: model.name(*r).to_string(), arm: arm.clone(), holding: None })
            .collect();
        // One-hot columns are the domain's types but the root `object`, as the compiler counts
        // `:width classes`; a domain with no declared types has the root's one column.
        scene.classes = match model.domain.types.len() {
            0 | 1 => vec![crate::model::ROOT_TYPE.to_string()],
            _ => model.domain.types.iter().skip(1).map(|t| t.name.clone()).collect(),
        };
        for (t, lineage) in model.lineage.iter().enumerate() {
            let ancestors = lineage.iter().skip(1).map(|a| model.type_name(*a).to_string()).collect();
            scene.supertypes.insert(model.domain.types[t].name.clone(), ancestors);
        }
        let solids = model.solids.iter().enumerate().filter_map(|(o, solid)| {
            solid.as_ref().map(|solid| (model.name(ObjectId(o as u32)).to_string(), solid.clone()))
        });
        scene.solids = std::sync::Arc::new(solids.collect());
        for (name, region) in &model.regions {
            scene.regions.insert(name.clone(), region.clone());
        }
        let (min, max) = model.workspace;
        scene.settings = Settings { area: Region2::Rect { min, max }, ..settings.clone() };
        let mut situation = Situation {
            state: ContinuousState::default(),
            scene,
            bodies: vec![None; model.scene.objects.len()],
            solids: vec![None; model.scene.objects.len()],
        };
        for ((function, arguments), value) in state.values {
            situation.assign(model, function, &arguments, value)?;
        }
        Ok(situation)
    }

    /// Sets a state variable; a `pose` moves (or first places) its body.
    pub fn assign(
        &mut self,
        model: &Model,
        function: FunctionId,
        arguments: &[ObjectId],
        value: Vec<f64>,
    ) -> Result<(), TampError> {
        if let ([object], true) = (arguments, function == model.pose) {
            self.place(model, *object, &value)?;
        }
        self.state.values.insert((function, arguments.to_vec()), value);
        Ok(())
    }

    /// Puts an object's body where its pose says: on the floor at the pose's x, y and yaw (a
    /// `pose3`'s sixth coordinate), and in space at the whole `pose3`.
    fn place(&mut self, model: &Model, object: ObjectId, value: &[f64]) -> Result<(), TampError> {
        let o = object.0 as usize;
        let c = |i: usize| coordinate(value, i);
        let class = model.type_name(model.scene.objects[o].type_);
        let mobility = if model.movable[o] { Mobility::Movable } else { Mobility::Fixed };
        if let Some(Some(shape)) = model.shapes.get(o) {
            let [x, y, yaw] = model.floor_of(value);
            let at = pose2(x, y, yaw);
            match self.bodies[o] {
                Some(id) => self.scene.planar.set_pose(id, at)?,
                None => {
                    let id = self.scene.planar.add(model.name(object), class, shape.clone(), at, mobility)?;
                    self.bodies[o] = Some(id);
                }
            }
        }
        if let Some(Some(solid)) = model.solids.get(o) {
            let at = pose3(c(0), c(1), c(2), c(3), c(4), c(5));
            match self.solids[o] {
                Some(id) => self.scene.spatial.set_pose(id, at)?,
                None => {
                    let id =
                        self.scene.spatial.add(model.name(object), class, solid.clone(), at, mobility)?;
                    self.solids[o] = Some(id);
                }
            }
        }
        Ok(())
    }

    /// Pairs of bodies that overlap, by name: a scene written by hand may have some, and no
    /// plan can start from it. Walls may touch each other, and in space fixed bodies may (a
    /// shelf the cabinet's side).
    pub fn overlaps(&self) -> Result<Vec<(String, String)>, TampError> {
        let world = &self.scene.planar;
        let mut pairs = Vec::new();
        for (id, body) in world.bodies() {
            for other in world.collisions(&body.probe, &body.pose, |o, b| {
                o > id && !(b.class == "wall" && body.class == "wall")
            })? {
                pairs.push((body.name.clone(), world.body(other)?.name.clone()));
            }
        }
        let space = &self.scene.spatial;
        for (id, body) in space.bodies() {
            for other in space
                .collisions(&body.probe, &body.pose, |o, b| o > id && (b.is_movable() || body.is_movable()))?
            {
                pairs.push((body.name.clone(), space.body(other)?.name.clone()));
            }
        }
        Ok(pairs)
    }

    /// Records what the arm motion `motion` of `robot` leaves in its gripper.
    pub fn after_arm_motion(&mut self, robot: &str, motion: &atamp_stdlib::Motion) {
        if let Some(robot) = self.scene.robots.iter_mut().find(|r| r.name == robot) {
            robot.after_arm_motion(motion);
        }
    }

    /// The body of an object in space, if it has one.
    pub fn solid(&self, object: ObjectId) -> Option<BodyId> {
        self.solids.get(object.0 as usize).copied().flatten()
    }

    /// The body of an object, if it has one.
    pub fn body(&self, object: ObjectId) -> Option<BodyId> {
        self.bodies.get(object.0 as usize).copied().flatten()
    }
}

fn coordinate(value: &[f64], index: usize) -> f64 {
    value.get(index).copied().unwrap_or(0.0)
}
