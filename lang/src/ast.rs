//! The abstract syntax tree of `.atamp` files. Every node keeps the byte span it came from;
//! names keep the case they were written in, beside a key folded once (the compiler compares
//! keys, so names match ignoring case).

// A file has a few dozen sections at most, so keeping the large ones (actions) unboxed costs
// little memory and keeps pattern matching on the tree plain.
#![allow(clippy::large_enum_variant)]

use std::fmt;

use crate::fold::Folded;
use crate::span::Span;

/// A parsed file: its definitions in source order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct File {
    /// The `(define …)` forms of the file.
    pub definitions: Vec<Definition>,
}

/// One `(define …)` form.
#[derive(Clone, Debug, PartialEq)]
pub enum Definition {
    /// `(define (domain …) …)`
    Domain(Domain),
    /// `(define (problem …) …)`
    Problem(Problem),
    /// `(define (tasks …) …)`
    Tasks(TaskDistribution),
    /// `(define (features …) …)`
    Features(Featurisation),
    /// `(define (scene …) …)`
    Scene(Scene),
    /// `(define (module …) …)`
    Module(Module),
}

impl Definition {
    /// The definition's own name.
    pub fn name(&self) -> &Name {
        match self {
            Definition::Domain(d) => &d.name,
            Definition::Problem(p) => &p.name,
            Definition::Tasks(t) => &t.name,
            Definition::Features(f) => &f.name,
            Definition::Scene(s) => &s.name,
            Definition::Module(m) => &m.name,
        }
    }

    /// The span of the whole form.
    pub fn span(&self) -> Span {
        match self {
            Definition::Domain(d) => d.span,
            Definition::Problem(p) => p.span,
            Definition::Tasks(t) => t.span,
            Definition::Features(f) => f.span,
            Definition::Scene(s) => s.span,
            Definition::Module(m) => m.span,
        }
    }

    /// The keyword of the definition's header, `(define (KEYWORD NAME) …)`: `domain`, `scene`, ….
    pub fn keyword(&self) -> &'static str {
        match self {
            Definition::Domain(_) => "domain",
            Definition::Problem(_) => "problem",
            Definition::Tasks(_) => "tasks",
            Definition::Features(_) => "features",
            Definition::Scene(_) => "scene",
            Definition::Module(_) => "module",
        }
    }
}

/// A name as written: an object, type, predicate, action or definition name.
///
/// Built only by [`Name::new`], which folds its case once: [`Name::key`] is what the compiler
/// compares and looks names up by, `text` what messages show. `text` is not to be changed
/// afterwards (the key would go stale); build a new name instead.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Name {
    /// The text, in its original case.
    pub text: String,
    /// Where it was written.
    pub span: Span,
    folded: Folded,
}

impl Name {
    /// The name `text` written at `span`, its key folded now.
    pub fn new(text: String, span: Span) -> Name {
        Name { folded: Folded::of(&text), text, span }
    }

    /// The case-folded text, by which PDDL compares names: `Move` and `MOVE` are `move`.
    pub fn key(&self) -> &str {
        self.folded.key(&self.text)
    }

    /// Whether this name equals `other` ignoring ASCII case, as PDDL compares names.
    pub fn is(&self, other: &str) -> bool {
        self.text.eq_ignore_ascii_case(other)
    }
}

// Written by hand to print what the derive printed before names had keys: the key follows from
// the text, and the snapshot tests that print trees stay as they were.
impl fmt::Debug for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Name").field("text", &self.text).field("span", &self.span).finish()
    }
}

/// A variable such as `?x`; `text` excludes the `?`.
///
/// Like [`Name`], built only by [`Variable::new`], which folds its case once into
/// [`Variable::key`].
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Variable {
    /// The name after `?`, in its original case.
    pub text: String,
    /// Where it was written, `?` included.
    pub span: Span,
    folded: Folded,
}

impl Variable {
    /// The variable `?text` written at `span`, its key folded now.
    pub fn new(text: String, span: Span) -> Variable {
        Variable { folded: Folded::of(&text), text, span }
    }

    /// The case-folded name after `?`, by which variables are compared.
    pub fn key(&self) -> &str {
        self.folded.key(&self.text)
    }
}

// By hand for the same reason as `Name`'s.
impl fmt::Debug for Variable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Variable").field("text", &self.text).field("span", &self.span).finish()
    }
}

/// A number literal, with its text kept so the formatter never rewrites it.
#[derive(Clone, Debug, PartialEq)]
pub struct Number {
    /// The value.
    pub value: f64,
    /// The literal as written.
    pub text: String,
    /// Where it was written.
    pub span: Span,
}

/// A string literal; `value` excludes the quotes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StringLiteral {
    /// The contents between the quotes.
    pub value: String,
    /// Where it was written, quotes included.
    pub span: Span,
}

/// A type reference: a name or `(either …)`.
#[derive(Clone, Debug, PartialEq)]
pub enum TypeRef {
    /// A single type.
    Name(Name),
    /// `(either T1 T2 …)`
    Either {
        /// The alternatives.
        types: Vec<Name>,
        /// The whole `(either …)` form.
        span: Span,
    },
}

/// Items of a typed list sharing one type (`a b - t`); `type_` is `None` when the group ends
/// the list without a type (PDDL's implicit `object`).
#[derive(Clone, Debug, PartialEq)]
pub struct TypedGroup<T> {
    /// The items.
    pub items: Vec<T>,
    /// Their type, if written.
    pub type_: Option<TypeRef>,
    /// Where the group was written.
    pub span: Span,
}

/// A typed list of names.
pub type TypedNames = Vec<TypedGroup<Name>>;
/// A typed list of variables.
pub type TypedVariables = Vec<TypedGroup<Variable>>;

/// `(NAME ?x - TYPE …)`: the signature of a predicate, function, state variable or test.
#[derive(Clone, Debug, PartialEq)]
pub struct AtomSkeleton {
    /// The predicate or function name.
    pub name: Name,
    /// Its parameters.
    pub parameters: TypedVariables,
    /// The whole form.
    pub span: Span,
}

/// Function or state-variable signatures sharing a value type: `(f ?x) (g) - number`.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionGroup {
    /// The signatures.
    pub functions: Vec<AtomSkeleton>,
    /// The value type after `-`, if written.
    pub value_type: Option<Name>,
    /// Where the group was written.
    pub span: Span,
}

/// A variable or an object name as an argument.
#[derive(Clone, Debug, PartialEq)]
pub enum Term {
    /// `?x`
    Variable(Variable),
    /// An object or constant.
    Name(Name),
}

impl Term {
    /// Where the term was written.
    pub fn span(&self) -> Span {
        match self {
            Term::Variable(v) => v.span,
            Term::Name(n) => n.span,
        }
    }
}

/// `(PREDICATE TERM…)`
#[derive(Clone, Debug, PartialEq)]
pub struct Atom {
    /// The predicate.
    pub predicate: Name,
    /// The arguments.
    pub arguments: Vec<Term>,
    /// The whole form.
    pub span: Span,
}

/// A condition: PDDL's goal description.
#[derive(Clone, Debug, PartialEq)]
pub enum Condition {
    /// `(and …)`
    And(Vec<Condition>, Span),
    /// `(or …)`
    Or(Vec<Condition>, Span),
    /// `(not …)`
    Not(Box<Condition>, Span),
    /// `(imply A B)`
    Imply(Box<Condition>, Box<Condition>, Span),
    /// `(exists (…) …)`
    Exists(TypedVariables, Box<Condition>, Span),
    /// `(forall (…) …)`
    Forall(TypedVariables, Box<Condition>, Span),
    /// `(= A B)`, `(< A B)` …
    Compare(Comparison, Box<Expression>, Box<Expression>, Span),
    /// `(PREDICATE …)`
    Atom(Atom),
}

impl Condition {
    /// Where the condition was written.
    pub fn span(&self) -> Span {
        match self {
            Condition::And(_, s)
            | Condition::Or(_, s)
            | Condition::Not(_, s)
            | Condition::Imply(_, _, s)
            | Condition::Exists(_, _, s)
            | Condition::Forall(_, _, s)
            | Condition::Compare(_, _, _, s) => *s,
            Condition::Atom(a) => a.span,
        }
    }
}

/// A comparison operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Comparison {
    /// `=`
    Equal,
    /// `<`
    Less,
    /// `<=`
    LessEqual,
    /// `>`
    Greater,
    /// `>=`
    GreaterEqual,
}

/// An effect.
#[derive(Clone, Debug, PartialEq)]
pub enum Effect {
    /// `(and …)`
    And(Vec<Effect>, Span),
    /// `(forall (…) …)`
    Forall(TypedVariables, Box<Effect>, Span),
    /// `(when CONDITION EFFECT)`
    When(Condition, Box<Effect>, Span),
    /// `(not ATOM)`
    Delete(Atom, Span),
    /// `ATOM`
    Add(Atom),
    /// `(increase (total-cost) 1)`, `(assign (pose ?o) ?p)` …
    Numeric(Assignment, Box<FunctionTerm>, Expression, Span),
}

impl Effect {
    /// Where the effect was written.
    pub fn span(&self) -> Span {
        match self {
            Effect::And(_, s)
            | Effect::Forall(_, _, s)
            | Effect::When(_, _, s)
            | Effect::Delete(_, s)
            | Effect::Numeric(_, _, _, s) => *s,
            Effect::Add(a) => a.span,
        }
    }
}

/// An assignment operator of a numeric or continuous effect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assignment {
    /// `assign`
    Assign,
    /// `increase`
    Increase,
    /// `decrease`
    Decrease,
    /// `scale-up`
    ScaleUp,
    /// `scale-down`
    ScaleDown,
}

/// `(FUNCTION TERM…)`; `parenthesised` is false for a bare `total-cost`.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionTerm {
    /// The function or state variable.
    pub function: Name,
    /// Its arguments.
    pub arguments: Vec<Term>,
    /// Whether it was written in parentheses.
    pub parenthesised: bool,
    /// Where it was written.
    pub span: Span,
}

/// A numeric or continuous expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Expression {
    /// A number.
    Number(Number),
    /// `?x`
    Variable(Variable),
    /// An object, constant or zero-argument name.
    Name(Name),
    /// A string, e.g. a file path.
    String(StringLiteral),
    /// `(+ A B)` …
    Arithmetic(ArithmeticOperator, Vec<Expression>, Span),
    /// `(f ARG… :OPTION VALUE)`, boxed so that the common expressions stay small.
    Call(Box<Call>),
}

impl Expression {
    /// Where the expression was written.
    pub fn span(&self) -> Span {
        match self {
            Expression::Number(n) => n.span,
            Expression::Variable(v) => v.span,
            Expression::Name(n) => n.span,
            Expression::String(s) => s.span,
            Expression::Arithmetic(_, _, s) => *s,
            Expression::Call(c) => c.span,
        }
    }
}

/// An arithmetic operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArithmeticOperator {
    /// `+`
    Add,
    /// `-`
    Subtract,
    /// `*`
    Multiply,
    /// `/`
    Divide,
}

/// A function, state variable, value constructor or stdlib builtin applied to arguments.
#[derive(Clone, Debug, PartialEq)]
pub struct Call {
    /// The callee, possibly qualified (`std/path-length`).
    pub function: Name,
    /// Positional arguments in order.
    pub arguments: Vec<Expression>,
    /// Keyword options such as `:ignore same-class`, in order.
    pub options: Vec<KeywordArgument>,
    /// The whole form.
    pub span: Span,
}

/// `:OPTION VALUE` or a bare `:FLAG`.
#[derive(Clone, Debug, PartialEq)]
pub struct KeywordArgument {
    /// The key without `:`.
    pub key: Name,
    /// Its value, if any.
    pub value: Option<Expression>,
    /// Where it was written.
    pub span: Span,
}

// -------------------------------------------------------------------------------------------
// Domains
// -------------------------------------------------------------------------------------------

/// `(define (domain NAME) …)`
#[derive(Clone, Debug, PartialEq)]
pub struct Domain {
    /// The domain's name.
    pub name: Name,
    /// Its sections in source order.
    pub sections: Vec<DomainSection>,
    /// The whole form.
    pub span: Span,
}

/// A requirement flag such as `:strips`; `text` keeps the leading `:`.
#[derive(Clone, Debug, PartialEq)]
pub struct Requirement {
    /// The flag as written.
    pub text: String,
    /// Where it was written.
    pub span: Span,
}

/// A section of a domain.
#[derive(Clone, Debug, PartialEq)]
pub enum DomainSection {
    /// `(:requirements …)`
    Requirements(Vec<Requirement>, Span),
    /// `(:types …)`
    Types(TypedNames, Span),
    /// `(:constants …)`
    Constants(TypedNames, Span),
    /// `(:predicates …)`
    Predicates(Vec<AtomSkeleton>, Span),
    /// `(:functions …)`
    Functions(Vec<FunctionGroup>, Span),
    /// `(:action …)`
    Action(Action),
    /// `(:derived …)`
    Derived(Derived),
    /// `(:import …)`
    Import(Vec<ModulePath>, Span),
    /// `(:robot …)`
    Robot(Robot),
    /// `(:state …)`
    State(Vec<FunctionGroup>, Span),
    /// `(:shape …)`
    Shape(ShapeDecl),
    /// `(:region …)`
    Region(RegionDecl),
    /// `(:workspace …)`
    Workspace(RegionBody, Span),
    /// `(:test …)`
    Test(TestDecl),
    /// `(:observe (PREDICATE ?x - TYPE …) EXPRESSION)`, in a test's shape: the head names a
    /// declared predicate.
    Observe(TestDecl),
    /// `(:sampler …)`
    Sampler(Sampler),
}

/// `(:action NAME …)`
#[derive(Clone, Debug, PartialEq)]
pub struct Action {
    /// The action's name.
    pub name: Name,
    /// `:parameters`, empty when absent.
    pub parameters: TypedVariables,
    /// `:precondition`; `None` when absent or `()`.
    pub precondition: Option<Condition>,
    /// `:effect`; `None` when absent or `()`.
    pub effect: Option<Effect>,
    /// `:sample` bindings, in order.
    pub samples: Vec<SampleBinding>,
    /// `:motion`
    pub motion: Option<Expression>,
    /// `:cost`
    pub cost: Option<Expression>,
    /// The whole form.
    pub span: Span,
}

/// `(?out… SAMPLER ARG…)`: continuous parameters bound by a sampler during refinement.
#[derive(Clone, Debug, PartialEq)]
pub struct SampleBinding {
    /// The parameters the sampler binds.
    pub outputs: Vec<Variable>,
    /// The sampler.
    pub sampler: Name,
    /// Its inputs.
    pub arguments: Vec<Term>,
    /// The whole form.
    pub span: Span,
}

/// `(:derived (NAME …) CONDITION)`
#[derive(Clone, Debug, PartialEq)]
pub struct Derived {
    /// The derived predicate.
    pub head: AtomSkeleton,
    /// When it holds.
    pub condition: Condition,
    /// The whole form.
    pub span: Span,
}

/// A module to import: a stdlib module (`std/geometry2d`) or a relative file.
#[derive(Clone, Debug, PartialEq)]
pub enum ModulePath {
    /// `std/NAME`
    Module(Name),
    /// `"relative/file.atamp"`
    File(StringLiteral),
}

/// `(:robot NAME (:urdf …) (:base …) (:arm …))`
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// The robot's name, an object of the domain.
    pub name: Name,
    /// The URDF file, relative to this file.
    pub urdf: Option<StringLiteral>,
    /// The value type of its mobile base, e.g. `pose2`.
    pub base: Option<Name>,
    /// The chain the arm moves, from link to link.
    pub arm: Option<(Name, Name)>,
    /// The arm's configuration while the base moves, one value per joint of the arm.
    pub carry: Option<Vec<Number>>,
    /// The whole form.
    pub span: Span,
}

/// `(:shape TYPE-OR-OBJECT SHAPE)`
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeDecl {
    /// The type or object the shape belongs to.
    pub target: Name,
    /// The shape.
    pub shape: Shape,
    /// The whole form.
    pub span: Span,
}

/// A shape in its body's frame. Lengths in metres.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// `(disk RADIUS)`
    Disk(Number, Span),
    /// `(box X Y)` or `(box X Y Z)`: full side lengths.
    Box(Vec<Number>, Span),
    /// `(cylinder RADIUS HEIGHT)`
    Cylinder(Number, Number, Span),
    /// `(capsule RADIUS HEIGHT)`
    Capsule(Number, Number, Span),
    /// `(hull (X Y) …)`: the convex hull of points.
    Hull(Vec<Vec<Number>>, Span),
    /// `(compound (at POSE SHAPE) …)`
    Compound(Vec<(PoseLiteral, Shape)>, Span),
    /// `(link ROBOT LINK)`: a URDF link's collision geometry.
    Link(Name, Name, Span),
}

/// `(pose2 X Y THETA)` or `(pose3 X Y Z ROLL PITCH YAW)`
#[derive(Clone, Debug, PartialEq)]
pub struct PoseLiteral {
    /// `pose2` or `pose3`, as written.
    pub kind: Name,
    /// The coordinates.
    pub values: Vec<Number>,
    /// The whole form.
    pub span: Span,
}

/// `(:region TARGET BODY)`
#[derive(Clone, Debug, PartialEq)]
pub struct RegionDecl {
    /// The region's name.
    pub name: Name,
    /// Parameters of a region family such as `(inside ?c - container)`; empty for a plain name.
    pub parameters: Vec<RegionArgument>,
    /// What it covers.
    pub body: RegionBody,
    /// The whole form.
    pub span: Span,
}

/// A parameter of a region family.
#[derive(Clone, Debug, PartialEq)]
pub enum RegionArgument {
    /// Typed variables, `?c - container`.
    Variables(TypedGroup<Variable>),
    /// A constant, as in `(inside cabinet)`.
    Constant(Name),
}

/// What a region covers.
#[derive(Clone, Debug, PartialEq)]
pub enum RegionBody {
    /// `(rect X-MIN Y-MIN X-MAX Y-MAX)`
    Rect([Number; 4], Span),
    /// `(box X-MIN Y-MIN Z-MIN X-MAX Y-MAX Z-MAX)`
    Box([Number; 6], Span),
    /// `(union REGION…)`: the points of any of its parts.
    Union(Vec<RegionBody>, Span),
    /// A stdlib function computing the region.
    Call(Call),
}

/// `(:test (NAME ?x - TYPE …) EXPRESSION)`
#[derive(Clone, Debug, PartialEq)]
pub struct TestDecl {
    /// The test's signature.
    pub head: AtomSkeleton,
    /// The stdlib computation deciding it.
    pub body: Expression,
    /// The whole form.
    pub span: Span,
}

/// `(:sampler NAME :inputs … :outputs … :draw … :certifies …)`
#[derive(Clone, Debug, PartialEq)]
pub struct Sampler {
    /// The sampler's name.
    pub name: Name,
    /// `:inputs`
    pub inputs: TypedVariables,
    /// `:outputs`
    pub outputs: TypedVariables,
    /// `:draw`
    pub draw: Option<Expression>,
    /// `:certifies`
    pub certifies: Option<Expression>,
    /// The whole form.
    pub span: Span,
}

// -------------------------------------------------------------------------------------------
// Problems
// -------------------------------------------------------------------------------------------

/// `(define (problem NAME) …)`
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The problem's name.
    pub name: Name,
    /// Its sections in source order.
    pub sections: Vec<ProblemSection>,
    /// The whole form.
    pub span: Span,
}

impl Problem {
    /// The domain named by `(:domain …)`, if the problem has one.
    pub fn domain(&self) -> Option<&Name> {
        self.sections.iter().find_map(|section| match section {
            ProblemSection::Domain(name, _) => Some(name),
            _ => None,
        })
    }
}

/// A section of a problem.
#[derive(Clone, Debug, PartialEq)]
pub enum ProblemSection {
    /// `(:domain NAME)`
    Domain(Name, Span),
    /// `(:requirements …)`
    Requirements(Vec<Requirement>, Span),
    /// `(:objects …)`
    Objects(TypedNames, Span),
    /// `(:init …)`
    Init(Vec<InitElement>, Span),
    /// `(:goal …)`
    Goal(Condition, Span),
    /// `(:metric …)`
    Metric(Optimization, Expression, Span),
}

/// A fact or value of `:init`.
#[derive(Clone, Debug, PartialEq)]
pub enum InitElement {
    /// `(PREDICATE OBJECT…)`
    Fact(Atom),
    /// `(= (FUNCTION OBJECT…) VALUE)`
    Value(FunctionTerm, Expression, Span),
}

/// `minimize` or `maximize`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Optimization {
    /// `minimize`
    Minimize,
    /// `maximize`
    Maximize,
}

// -------------------------------------------------------------------------------------------
// Task distributions, featurisations, scenes
// -------------------------------------------------------------------------------------------

/// `(define (tasks NAME) (:domain D) (:task …)…)`
#[derive(Clone, Debug, PartialEq)]
pub struct TaskDistribution {
    /// The distribution's name.
    pub name: Name,
    /// `(:domain D)`
    pub domain: Option<Name>,
    /// The tasks in order.
    pub tasks: Vec<TaskDecl>,
    /// The whole form.
    pub span: Span,
}

/// `(:task (NAME PARAMETER…) :goal CONDITION :weight W)`
#[derive(Clone, Debug, PartialEq)]
pub struct TaskDecl {
    /// The task's name.
    pub name: Name,
    /// Its parameters.
    pub parameters: Vec<TaskParameterGroup>,
    /// `:goal`
    pub goal: Option<Condition>,
    /// `:weight`; uniform when absent.
    pub weight: Option<Number>,
    /// The whole form.
    pub span: Span,
}

/// Task parameters sharing one type.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskParameterGroup {
    /// The variables.
    pub variables: Vec<Variable>,
    /// Their type, if written.
    pub type_: Option<TaskParameterType>,
    /// Where the group was written.
    pub span: Span,
}

/// The type of a task parameter.
#[derive(Clone, Debug, PartialEq)]
pub enum TaskParameterType {
    /// Ranges over the objects of a type.
    Type(TypeRef),
    /// `(subset-of A B …)`: ranges over the non-empty subsets of these classes.
    SubsetOf(Vec<Name>, Span),
}

/// `(define (features NAME) (:domain D) (:nodes …) (:edges …))`
#[derive(Clone, Debug, PartialEq)]
pub struct Featurisation {
    /// The featurisation's name.
    pub name: Name,
    /// `(:domain D)`
    pub domain: Option<Name>,
    /// `(:nodes …)` sections.
    pub nodes: Vec<NodeSet>,
    /// `(:edges …)` sections.
    pub edges: Vec<EdgeSet>,
    /// The whole form.
    pub span: Span,
}

/// `(:nodes (?x - TYPE) :include (OBJECT…) FEATURE…)`
#[derive(Clone, Debug, PartialEq)]
pub struct NodeSet {
    /// The variables ranging over node entities.
    pub variables: TypedVariables,
    /// Named objects that are nodes too.
    pub include: Vec<Name>,
    /// The node features, in tensor-column order.
    pub features: Vec<Call>,
    /// The whole form.
    pub span: Span,
}

/// `(:edges (?x ?y - TYPE) FEATURE…)`
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeSet {
    /// The variables ranging over edge endpoints.
    pub variables: TypedVariables,
    /// The edge features, in tensor-column order.
    pub features: Vec<Call>,
    /// The whole form.
    pub span: Span,
}

/// `(define (scene NAME) …)`: a continuous initial state, explicit or generated.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The scene's name.
    pub name: Name,
    /// Its sections in source order.
    pub sections: Vec<SceneSection>,
    /// The whole form.
    pub span: Span,
}

/// A section of a scene.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneSection {
    /// `(:domain NAME)`
    Domain(Name, Span),
    /// `(:objects …)`
    Objects(TypedNames, Span),
    /// `(:init …)`
    Init(Vec<InitElement>, Span),
    /// `(:place …)`: a random placement, which makes the scene a generator.
    Place(Placement),
}

/// `(:place (?b - TYPE) :state (pose ?b) :draw … :certifies … :attempts N)`
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// The objects placed.
    pub variables: TypedVariables,
    /// The state variable set for each.
    pub state: Option<FunctionTerm>,
    /// How a value is drawn.
    pub draw: Option<Expression>,
    /// What a drawn value must satisfy.
    pub certifies: Option<Expression>,
    /// Draws before giving up.
    pub attempts: Option<Number>,
    /// The whole form.
    pub span: Span,
}

/// `(define (module std/NAME) (:builtin …)…)`: declarations of functions the runtime implements.
#[derive(Clone, Debug, PartialEq)]
pub struct Module {
    /// The module's name, e.g. `std/geometry2d`.
    pub name: Name,
    /// The modules it imports (relative files), whose builtins it re-exports.
    pub imports: Vec<ModulePath>,
    /// Its builtins in order.
    pub builtins: Vec<Builtin>,
    /// The whole form.
    pub span: Span,
}

/// `(:builtin (NAME ?x - KIND …) - RESULT :width N :options (WORD…) :doc "…")`
#[derive(Clone, Debug, PartialEq)]
pub struct Builtin {
    /// The signature.
    pub signature: AtomSkeleton,
    /// The result kind, if written.
    pub result: Option<Name>,
    /// The number of feature columns it produces, for feature builtins: a number, or a word
    /// (`classes`, `pose`) for a width the domain decides.
    pub width: Option<Expression>,
    /// The keyword options it accepts.
    pub options: Vec<Name>,
    /// Its documentation line.
    pub doc: Option<StringLiteral>,
    /// The whole form.
    pub span: Span,
}
