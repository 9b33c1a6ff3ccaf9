//! The typed intermediate representation: what the compiler hands the runtime, and the one
//! documented, versioned format between them (`book/src/reference/ir.md`).
//!
//! Names are resolved to indices, types to type sets, every variable to a slot of its action or
//! axiom; nothing here refers back to syntax. `atamp check --emit ir` prints it as RON.

mod continuous;
mod formula;

pub use continuous::*;
pub use formula::*;

use serde::{Deserialize, Serialize};

/// The IR's version; bump it on any change a reader would notice.
pub const IR_VERSION: u32 = 5;

/// The type whose objects are robots: `(:robot …)` declares its robot of this type when the
/// domain declares it, and refinement takes the objects of this type for robots.
pub const ROBOT_TYPE: &str = "robot";

/// Everything compiled from a set of files.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Program {
    /// [`IR_VERSION`] when written.
    pub version: u32,
    /// The domains, in the order their files were given.
    pub domains: Vec<Domain>,
    /// The problems; each names its domain by index.
    pub problems: Vec<Problem>,
    /// The graph featurisations, with the width of every feature.
    pub featurisations: Vec<Featurisation>,
    /// The task distributions.
    pub task_distributions: Vec<TaskDistribution>,
    /// The scenes and scene generators.
    pub scenes: Vec<Scene>,
}

/// A task distribution: tasks, each a goal over its parameters, with weights.
///
/// A task with parameters stands for one instance per binding (per object of a type, per
/// non-empty subset of classes); each instance carries its task's weight, and instances are
/// drawn in proportion to their weights. `share` is a task's weight over the sum of all tasks'
/// weights, for distributions without parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskDistribution {
    /// Its name, lower-cased.
    pub name: String,
    /// The index of its domain in [`Program::domains`].
    pub domain: u32,
    /// The tasks in order.
    pub tasks: Vec<Task>,
}

/// One task of a distribution.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Task {
    /// Its name, lower-cased.
    pub name: String,
    /// Its variables: the parameters first, then the goal's quantified variables.
    pub variables: Vec<Variable>,
    /// What each parameter ranges over.
    pub parameters: Vec<TaskParameter>,
    /// The goal.
    pub goal: Condition,
    /// The weight as written (1 when absent).
    pub weight: f64,
    /// The weight over the sum of the distribution's weights.
    pub share: f64,
}

/// What a task parameter ranges over.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TaskParameter {
    /// The objects of these types.
    Objects(TypeSet),
    /// The non-empty subsets of these classes.
    SubsetOf(Vec<TypeId>),
}

/// A scene: objects, explicit initial values, and random placements.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// Its name, lower-cased.
    pub name: String,
    /// The index of its domain in [`Program::domains`].
    pub domain: u32,
    /// All objects: the domain's constants first, then the scene's own.
    pub objects: Vec<Object>,
    /// True facts.
    pub init: Vec<GroundAtom>,
    /// Explicit values.
    pub values: Vec<GroundValue>,
    /// Random placements; a scene with any is a generator.
    pub placements: Vec<Placement>,
}

/// `(:place (?x - TYPE) :state (f ?x) :draw E :certifies E :attempts N)`
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Placement {
    /// The placed objects' variables.
    pub variables: Vec<Variable>,
    /// The state variable set, and its arguments.
    pub state: Option<(FunctionId, Vec<Argument>)>,
    /// How a value is drawn.
    pub draw: Expression,
    /// What a drawn value must satisfy.
    pub certifies: Option<Expression>,
    /// Draws before giving up.
    pub attempts: u32,
}

/// A graph featurisation: which features make the node and edge tensors, and their widths.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Featurisation {
    /// Its name, lower-cased.
    pub name: String,
    /// The index of its domain in [`Program::domains`].
    pub domain: u32,
    /// The variables of `:nodes`, numbered into slots from 0: the objects of the first one's
    /// types are nodes, and node features refer to the node as slot 0.
    pub node_variables: Vec<Variable>,
    /// The objects that are nodes whatever their type (`:include`), in the order written.
    pub node_include: Vec<ObjectId>,
    /// The node features, in column order.
    pub node_features: Vec<Feature>,
    /// The variables of `:edges`, numbered into slots from 0: an edge joins a node of the first
    /// one's types (slot 0, the source) to another of the second one's (slot 1, the target).
    pub edge_variables: Vec<Variable>,
    /// The edge features, in column order.
    pub edge_features: Vec<Feature>,
    /// Columns of the node tensor: the sum of the node features' widths.
    pub node_width: u32,
    /// Columns of the edge tensor.
    pub edge_width: u32,
}

/// One feature: a stdlib builtin applied to the node or edge variables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Feature {
    /// The builtin, e.g. `std/distance`.
    pub builtin: String,
    /// Its arguments and options, as the runtime evaluates them.
    pub arguments: Vec<Expression>,
    /// The columns it fills.
    pub width: u32,
}

impl Program {
    /// A program with nothing in it.
    pub fn empty() -> Program {
        Program {
            version: IR_VERSION,
            domains: Vec::new(),
            problems: Vec::new(),
            featurisations: Vec::new(),
            task_distributions: Vec::new(),
            scenes: Vec::new(),
        }
    }
}

/// Index of a type in [`Domain::types`]; `0` is `object`, the root.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct TypeId(pub u32);

/// A union of types (PDDL's `either`); a single type is a set of one.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct TypeSet(pub Vec<TypeId>);

/// Index of a predicate in [`Domain::predicates`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct PredicateId(pub u32);

/// Index of a function in [`Domain::functions`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct FunctionId(pub u32);

/// Index of an object: the domain's constants first, then the problem's own objects.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct ObjectId(pub u32);

/// A domain: its vocabulary and its actions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Domain {
    /// The domain's name, lower-cased.
    pub name: String,
    /// The requirement flags as declared, lower-cased.
    pub requirements: Vec<String>,
    /// The object types; `types[0]` is `object`.
    pub types: Vec<Type>,
    /// Objects every problem has; their ids are `0..constants.len()`.
    pub constants: Vec<Object>,
    /// Predicates, including derived ones and geometric tests.
    pub predicates: Vec<Predicate>,
    /// Numeric functions and continuous state variables.
    pub functions: Vec<Function>,
    /// The actions.
    pub actions: Vec<Action>,
    /// Rules of derived predicates.
    pub axioms: Vec<Axiom>,
    /// Fluent predicates observed at the start of every task, each by a boolean stdlib
    /// expression over its parameters (in a test's shape).
    #[serde(default)]
    pub observations: Vec<TestDef>,
    /// Robots declared with `(:robot …)`, in the order written.
    pub robots: Vec<RobotDef>,
    /// Body shapes, by type or constant.
    pub shapes: Vec<ShapeDef>,
    /// The area bodies and motions stay in; walls enclose it.
    pub workspace: Option<RegionSpec>,
    /// Named regions.
    pub regions: Vec<RegionDef>,
    /// How each geometric test is decided.
    pub tests: Vec<TestDef>,
    /// The samplers of continuous values.
    pub samplers: Vec<SamplerDef>,
}

impl Domain {
    /// Whether an `(:observe …)` decides `predicate` at the start of every task.
    pub fn is_observed(&self, predicate: PredicateId) -> bool {
        self.observations.iter().any(|o| o.predicate == predicate)
    }
}

/// An object type.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Type {
    /// Its name, lower-cased.
    pub name: String,
    /// Its parent types (more than one when declared `- (either …)`); empty only for `object`.
    pub parents: Vec<TypeId>,
}

/// A named object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Object {
    /// Its name, lower-cased.
    pub name: String,
    /// Its type.
    pub type_: TypeId,
}

/// Where a predicate's truth comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PredicateKind {
    /// Set by `:init` and by action effects.
    Fluent,
    /// Defined by `:derived` rules.
    Derived,
    /// A geometric test computed by refinement from the continuous state.
    Test,
}

/// A predicate's signature.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Predicate {
    /// Its name, lower-cased.
    pub name: String,
    /// The type of each argument.
    pub parameters: Vec<TypeSet>,
    /// Where its truth comes from.
    pub kind: PredicateKind,
}

/// The type of a function's value.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ValueType {
    /// A number (PDDL's `number`, atamp's `real`).
    Number,
    /// An object of a type (object fluents).
    Object(TypeId),
    /// A 2-D pose (x, y, θ).
    Pose2,
    /// A 3-D pose (x, y, z, roll, pitch, yaw).
    Pose3,
    /// A robot configuration.
    Conf,
}

/// A function's signature.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Function {
    /// Its name, lower-cased.
    pub name: String,
    /// The type of each argument.
    pub parameters: Vec<TypeSet>,
    /// The type of its value.
    pub value: ValueType,
    /// Whether it is continuous state (`:state`) rather than a PDDL function.
    pub continuous: bool,
}

/// A variable of an action or axiom: a parameter or a quantified variable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Its name without `?`, lower-cased.
    pub name: String,
    /// The objects it ranges over, or a continuous value type.
    pub type_: VariableType,
}

/// What a variable ranges over.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum VariableType {
    /// Objects of these types.
    Objects(TypeSet),
    /// A continuous value, bound by a sampler during refinement.
    Value(ValueType),
}

/// An action schema.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Action {
    /// Its name, lower-cased.
    pub name: String,
    /// Its variables: the parameters first (`0..parameters`), then every quantified variable.
    pub variables: Vec<Variable>,
    /// How many of `variables` are parameters.
    pub parameters: u32,
    /// The precondition.
    pub precondition: Condition,
    /// The effects, flattened: each with its own quantified variables and condition.
    pub effects: Vec<Effect>,
    /// The cost expression, from `:cost` or from increases of `total-cost`.
    pub cost: Option<Expression>,
    /// The samplers binding its continuous parameters, in order.
    pub samples: Vec<SampleUse>,
    /// The motion refinement plans for it.
    pub motion: Option<Expression>,
}

/// A rule `head :- body` of a derived predicate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axiom {
    /// The derived predicate.
    pub predicate: PredicateId,
    /// Its variables: the head's first, then the body's quantified ones.
    pub variables: Vec<Variable>,
    /// The head's arity.
    pub parameters: u32,
    /// When the head holds.
    pub body: Condition,
}

/// A problem: objects, initial state, goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Problem {
    /// Its name, lower-cased.
    pub name: String,
    /// The index of its domain in [`Program::domains`].
    pub domain: u32,
    /// All objects: the domain's constants first, then the problem's own.
    pub objects: Vec<Object>,
    /// The true facts of the initial state.
    pub init: Vec<GroundAtom>,
    /// Initial values of functions.
    pub values: Vec<GroundValue>,
    /// The goal, over objects and the goal's own quantified variables.
    pub goal: Condition,
    /// The variables the goal's quantifiers bind, by slot.
    pub goal_variables: Vec<Variable>,
    /// The metric, if any; `minimize` is `true` unless the file says `maximize`.
    pub metric: Option<Metric>,
}

/// A fact over objects.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct GroundAtom {
    /// The predicate.
    pub predicate: PredicateId,
    /// Its arguments.
    pub arguments: Vec<ObjectId>,
}

/// The initial value of a function at objects.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundValue {
    /// The function.
    pub function: FunctionId,
    /// Its arguments.
    pub arguments: Vec<ObjectId>,
    /// The value.
    pub value: Value,
}

/// A constant value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Value {
    /// A number.
    Number(f64),
    /// An object.
    Object(ObjectId),
    /// A pose or configuration: its coordinates, SI units.
    Vector(Vec<f64>),
}

/// `(:metric minimize EXPRESSION)`
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metric {
    /// Whether the expression is minimised (else maximised).
    pub minimize: bool,
    /// The expression.
    pub expression: Expression,
}
