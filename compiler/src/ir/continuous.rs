//! The continuous parts of a domain: shapes, the workspace, regions, geometric tests, samplers,
//! and what an action samples and moves. The compiler checks them; refinement interprets them.

use serde::{Deserialize, Serialize};

use super::{Argument, Expression, ObjectId, PredicateId, TypeId, ValueType, Variable};

/// A shape in its body's frame; lengths in metres.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ShapeSpec {
    /// A disk (planar) or sphere of this radius.
    Disk(f64),
    /// A box with these full side lengths (two in the plane, three in space).
    Box(Vec<f64>),
    /// A cylinder: radius, height.
    Cylinder(f64, f64),
    /// A capsule: radius, height.
    Capsule(f64, f64),
    /// The convex hull of points.
    Hull(Vec<Vec<f64>>),
    /// Parts at poses (their coordinates) in the body's frame.
    Compound(Vec<(Vec<f64>, ShapeSpec)>),
    /// A robot link's collision geometry: robot, link.
    Link(String, String),
}

/// Whose shape a `(:shape …)` gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShapeTarget {
    /// Every object of the type and its subtypes, unless a more specific shape is given.
    Type(TypeId),
    /// One constant.
    Object(ObjectId),
}

/// `(:shape TARGET SHAPE)`
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShapeDef {
    /// Whose shape it is.
    pub target: ShapeTarget,
    /// The shape.
    pub shape: ShapeSpec,
}

/// `(:robot NAME (:urdf FILE) (:base TYPE) (:arm FROM TO))`: a robot whose links, joints and
/// collision geometry come from a URDF file, read when a scene is refined.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotDef {
    /// The robot's object (a constant of the domain).
    pub object: ObjectId,
    /// The URDF file: the path as the source provider located it, from the folder of the file
    /// that declares the robot.
    pub urdf: Option<String>,
    /// The value type of the base's configuration (`pose2`: a base that drives on the floor);
    /// `None` for a robot that stays where it is.
    pub base: Option<ValueType>,
    /// The arm's kinematic chain, from its first link to the gripper's.
    pub arm: Option<(String, String)>,
    /// The arm's configuration while the base moves, one value per movable joint of the chain.
    #[serde(default)]
    pub carry: Option<Vec<f64>>,
}

/// What a region covers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum RegionSpec {
    /// An axis-aligned rectangle: x-min, y-min, x-max, y-max.
    Rect([f64; 4]),
    /// An axis-aligned box: x-min, y-min, z-min, x-max, y-max, z-max.
    Box([f64; 6]),
    /// The points of any of its parts.
    Union(Vec<RegionSpec>),
    /// A stdlib call computing the region, over the region's parameters.
    Call(Expression),
}

/// `(:region NAME BODY)`, or one region of a family: `(:region (inside cabinet) BODY)` is the
/// family `inside`'s case for `cabinet`, and `(:region (near ?o - item) (CALL …))` a family
/// computed for any item.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionDef {
    /// Its name, lower-cased.
    pub name: String,
    /// The number of parameters (0 for a plain region).
    pub parameters: u32,
    /// Per parameter, the constant this case is for (lower-cased), or `None` for a variable:
    /// `["cabinet"]` for `(inside cabinet)`; empty for a plain region. Each case is kept once.
    pub arguments: Vec<Option<String>>,
    /// What it covers.
    pub body: RegionSpec,
}

impl RegionDef {
    /// The case as written: `floor`, `(inside cabinet)`, `(near ?)` for a variable; see
    /// [`region_case`].
    pub fn case(&self) -> String {
        region_case(&self.name, &self.arguments)
    }
}

/// A region's case as written, from its name and per parameter its constant (`None`, a
/// variable, writes `?`): `floor`, `(inside cabinet)`. Diagnostics name cases by it, and the
/// runtime keys the regions of its cases by it.
pub fn region_case(name: &str, arguments: &[Option<String>]) -> String {
    if arguments.is_empty() {
        return name.to_string();
    }
    let words: Vec<&str> = arguments.iter().map(|a| a.as_deref().unwrap_or("?")).collect();
    format!("({name} {})", words.join(" "))
}

/// `(:test (NAME ?x …) BODY)`: how refinement decides a test predicate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TestDef {
    /// The predicate it decides.
    pub predicate: PredicateId,
    /// Its variables, the predicate's parameters first.
    pub variables: Vec<Variable>,
    /// A boolean stdlib expression over the variables.
    pub body: Expression,
}

/// `(:sampler NAME :inputs … :outputs … :draw … :certifies …)`
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SamplerDef {
    /// Its name, lower-cased.
    pub name: String,
    /// Its variables: the inputs (`0..inputs`), then the outputs.
    pub variables: Vec<Variable>,
    /// How many of `variables` are inputs.
    pub inputs: u32,
    /// How a value is drawn (the value of the one output).
    pub draw: Option<Expression>,
    /// What a drawn value must satisfy, over inputs and outputs.
    pub certifies: Option<Expression>,
}

/// `:sample (?out… SAMPLER ARG…)` of an action.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SampleUse {
    /// The sampler's index in [`super::Domain::samplers`].
    pub sampler: u32,
    /// Its inputs, as arguments of the action.
    pub arguments: Vec<Argument>,
    /// The action's slots it binds, in the sampler's output order.
    pub outputs: Vec<u32>,
}
