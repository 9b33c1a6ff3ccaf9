//! Compiler diagnostics: a kind carrying data, the file and span it concerns, and the words.
//!
//! Every kind has a stable code `atamp::<phase>::<kind>`, a message, and a help line with a
//! concrete fix; the book's diagnostics page lists them all.

use std::fmt;

use atamp_lang::{ParseError, Severity, Span};

/// A diagnostic of any phase, with the file it concerns.
#[derive(Clone, Debug)]
pub enum Diagnostic {
    /// A syntax error (or warning) in a file.
    Parse(FileId, ParseError),
    /// A semantic error (or warning).
    Compile(CompileError),
}

impl Diagnostic {
    /// The file it concerns.
    pub fn file(&self) -> FileId {
        match self {
            Diagnostic::Parse(file, _) => *file,
            Diagnostic::Compile(error) => error.file,
        }
    }

    /// How serious it is.
    pub fn severity(&self) -> Severity {
        match self {
            Diagnostic::Parse(_, error) => error.severity(),
            Diagnostic::Compile(error) => error.severity(),
        }
    }

    /// The diagnostic for rendering.
    pub fn as_miette(&self) -> &dyn miette::Diagnostic {
        match self {
            Diagnostic::Parse(_, error) => error,
            Diagnostic::Compile(error) => error,
        }
    }
}

/// Which of the files handed to the compiler a diagnostic concerns (an index into that list).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct FileId(pub usize);

/// What kind of name a diagnostic is about, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameKind {
    /// A type.
    Type,
    /// A predicate (or test).
    Predicate,
    /// A function or state variable.
    Function,
    /// An object or constant.
    Object,
    /// A variable.
    Variable,
    /// An action.
    Action,
    /// A sampler.
    Sampler,
    /// A region.
    Region,
    /// A domain.
    Domain,
    /// A definition (problem, task distribution, featurisation, scene).
    Definition,
    /// A task.
    Task,
    /// A stdlib builtin.
    Builtin,
    /// A stdlib module.
    Module,
}

impl NameKind {
    /// The word with its article: "an object", "a type".
    pub fn with_article(self) -> String {
        let word = self.word();
        let article = if word.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" };
        format!("{article} {word}")
    }

    /// The word for messages.
    pub fn word(self) -> &'static str {
        match self {
            NameKind::Type => "type",
            NameKind::Predicate => "predicate",
            NameKind::Function => "function",
            NameKind::Object => "object",
            NameKind::Variable => "variable",
            NameKind::Action => "action",
            NameKind::Sampler => "sampler",
            NameKind::Region => "region",
            NameKind::Domain => "domain",
            NameKind::Definition => "definition",
            NameKind::Task => "task",
            NameKind::Builtin => "builtin",
            NameKind::Module => "module",
        }
    }
}

/// Everything the compiler can complain about.
#[derive(Clone, Debug, PartialEq)]
pub enum CompileErrorKind {
    /// A problem (or task distribution, featurisation, scene) names a domain none of the given
    /// files defines. A warning: a problem file checked alone is still worth checking.
    MissingDomain {
        /// The domain's name as written.
        domain: String,
        /// The kind of definition that names it.
        definition: &'static str,
    },
    /// A name that resolves to nothing of the kind expected.
    Unknown {
        /// What kind of name was expected.
        kind: NameKind,
        /// The name as written.
        name: String,
        /// The closest known name of that kind, if close.
        suggestion: Option<String>,
        /// What the name is instead, if it is something else (e.g. a type used as an object).
        actually: Option<NameKind>,
    },
    /// A name declared twice in one scope.
    Duplicate {
        /// What kind of name.
        kind: NameKind,
        /// The name as written.
        name: String,
    },
    /// A quantified variable or sampler binding with the name of a variable already in scope.
    ShadowedVariable {
        /// The variable's name, without `?`.
        name: String,
    },
    /// A type that is its own ancestor.
    CyclicType {
        /// The type's name.
        name: String,
    },
    /// A type name atamp reserves for continuous values or numbers.
    ReservedType {
        /// The name.
        name: String,
    },
    /// A predicate, function or test applied to the wrong number of arguments.
    Arity {
        /// What was applied.
        kind: NameKind,
        /// Its name.
        name: String,
        /// How many arguments it takes.
        expected: usize,
        /// How many it was given.
        found: usize,
    },
    /// An argument whose type cannot be the parameter's.
    ArgumentType {
        /// The argument as written.
        argument: String,
        /// Its type(s).
        found: String,
        /// The parameter's type(s).
        expected: String,
        /// The predicate or function.
        callee: String,
    },
    /// A variable where only objects may stand (`:init`, a problem's goal).
    VariableNotAllowed {
        /// The variable, without `?`.
        name: String,
        /// Where, for the message: "the initial state".
        place: &'static str,
    },
    /// An expression used as a number that is not one.
    NotNumeric {
        /// The expression as written (shortened).
        expression: String,
    },
    /// A value of the wrong type for a function or state variable.
    ValueType {
        /// The function.
        function: String,
        /// The type it holds.
        expected: String,
        /// The type of the value given.
        found: String,
    },
    /// A derived predicate set by an effect, or declared by `:derived` without being declared.
    DerivedInEffect {
        /// The predicate.
        name: String,
    },
    /// A geometric test set by an effect other than a negation of the test, or in `:init`.
    TestNotFluent {
        /// The test.
        name: String,
    },
    /// A continuous parameter that no `:sample` binds.
    UnboundContinuousParameter {
        /// The parameter, without `?`.
        name: String,
    },
    /// A `:sample` binding whose outputs do not match the sampler's.
    SampleMismatch {
        /// The sampler.
        sampler: String,
        /// What is wrong, in words.
        detail: String,
    },
    /// A problem without `:goal`.
    MissingGoal {
        /// The problem.
        problem: String,
    },
    /// A section a definition may have once given twice.
    DuplicateSection {
        /// The section keyword.
        section: String,
    },
    /// `(member-of ?x ?cs)` whose second argument is not a `(subset-of …)` task parameter.
    NotASubset {
        /// The argument as written.
        argument: String,
    },
    /// A shape size (a radius, a side, a height) that is zero or negative.
    NonPositiveSize {
        /// What the number sizes, e.g. "a disk's radius".
        what: &'static str,
        /// The number as written.
        size: String,
    },
    /// A rectangle or box region whose corners are swapped or equal on some axis: it holds no
    /// point, and sampling in it cannot succeed.
    EmptyRegion {
        /// The region's name, or `the workspace`.
        region: String,
    },
    /// A body whose pose in a scene's or problem's `:init` lies outside the domain's workspace.
    OutsideWorkspace {
        /// The body.
        body: String,
    },
    /// A task weight that is not positive.
    NonPositiveWeight {
        /// The weight as written.
        weight: String,
    },
    /// A requirement the file uses but does not declare (a warning: atamp reads what a file uses).
    MissingRequirement {
        /// The flag to add.
        flag: &'static str,
        /// What uses it, in words.
        used_by: &'static str,
    },
    /// A declared requirement the file never uses (a warning).
    UnusedRequirement {
        /// The flag as declared.
        flag: String,
    },
    /// A stdlib builtin whose module the domain does not import.
    NotImported {
        /// The builtin as called.
        builtin: String,
        /// The module declaring it.
        module: String,
    },
    /// A keyword option a builtin does not accept.
    UnknownOption {
        /// The option, without `:`.
        option: String,
        /// The builtin.
        builtin: String,
        /// The options it accepts.
        accepted: Vec<String>,
    },
    /// An expression of the wrong kind for its place (a motion where a truth value is needed).
    ExpressionKind {
        /// What the place needs, in words.
        expected: String,
        /// What the expression is, in words.
        found: String,
        /// The place, in words: "a test", "`:motion`".
        place: &'static str,
    },
    /// A feature that is not a builtin with a width.
    NotAFeature {
        /// The call as written.
        name: String,
    },
    /// A word in a builtin's signature that is not a kind, or a `:width` that is not one.
    InvalidSignature {
        /// What is wrong, in words.
        detail: String,
    },
    /// An imported file that cannot be found or read.
    UnresolvedImport {
        /// The path as written.
        path: String,
        /// Why, in words.
        reason: String,
    },
    /// An import that leads back to a file already being imported.
    ImportCycle {
        /// The path as written.
        path: String,
    },
    /// An imported file that holds something other than modules.
    ImportNotAModule {
        /// The path as written.
        path: String,
    },
    /// An `(:observe …)` of a predicate that is not a plain fluent (a test or a derived one).
    ObservedNotFluent {
        /// The predicate.
        name: String,
    },
    /// A predicate observed twice.
    ObservedTwice {
        /// The predicate.
        name: String,
    },
    /// A robot's `(:base TYPE)` that is not a base's configuration.
    RobotBase {
        /// The type as written.
        written: String,
    },
    /// A file a domain names (a robot's URDF) that cannot be found.
    MissingFile {
        /// The path as written.
        path: String,
        /// Why, in words.
        reason: String,
    },
    /// A cost that is a negative number.
    NegativeCost {
        /// The cost as written.
        cost: String,
    },
}

/// One compiler diagnostic.
#[derive(Clone, Debug, PartialEq)]
pub struct CompileError {
    /// What went wrong.
    pub kind: CompileErrorKind,
    /// The file it concerns.
    pub file: FileId,
    /// Where in that file.
    pub span: Span,
}

impl CompileError {
    /// A diagnostic of `kind` at `span` of `file`.
    pub fn new(kind: CompileErrorKind, file: FileId, span: Span) -> CompileError {
        CompileError { kind, file, span }
    }

    /// The stable code, `atamp::<phase>::<kind>`.
    pub fn code(&self) -> &'static str {
        use CompileErrorKind as K;
        match &self.kind {
            K::MissingDomain { .. } => "atamp::link::missing_domain",
            K::Unknown { kind, .. } => match kind {
                NameKind::Type => "atamp::resolve::unknown_type",
                NameKind::Predicate => "atamp::resolve::unknown_predicate",
                NameKind::Function => "atamp::resolve::unknown_function",
                NameKind::Object => "atamp::resolve::unknown_object",
                NameKind::Variable => "atamp::resolve::unknown_variable",
                NameKind::Action => "atamp::resolve::unknown_action",
                NameKind::Sampler => "atamp::resolve::unknown_sampler",
                NameKind::Region => "atamp::resolve::unknown_region",
                NameKind::Domain => "atamp::resolve::unknown_domain",
                NameKind::Definition => "atamp::resolve::unknown_definition",
                NameKind::Task => "atamp::resolve::unknown_task",
                NameKind::Builtin => "atamp::resolve::unknown_builtin",
                NameKind::Module => "atamp::resolve::unknown_module",
            },
            K::Duplicate { kind, .. } => match kind {
                NameKind::Type => "atamp::resolve::duplicate_type",
                NameKind::Predicate => "atamp::resolve::duplicate_predicate",
                NameKind::Function => "atamp::resolve::duplicate_function",
                NameKind::Object => "atamp::resolve::duplicate_object",
                NameKind::Variable => "atamp::resolve::duplicate_variable",
                NameKind::Action => "atamp::resolve::duplicate_action",
                NameKind::Sampler => "atamp::resolve::duplicate_sampler",
                NameKind::Region => "atamp::resolve::duplicate_region",
                NameKind::Domain => "atamp::resolve::duplicate_domain",
                NameKind::Definition => "atamp::resolve::duplicate_definition",
                NameKind::Task => "atamp::resolve::duplicate_task",
                NameKind::Builtin => "atamp::resolve::duplicate_builtin",
                NameKind::Module => "atamp::resolve::duplicate_module",
            },
            K::ShadowedVariable { .. } => "atamp::resolve::shadowed_variable",
            K::CyclicType { .. } => "atamp::resolve::cyclic_type",
            K::ReservedType { .. } => "atamp::resolve::reserved_type",
            K::Arity { .. } => "atamp::types::arity",
            K::ArgumentType { .. } => "atamp::types::argument_type",
            K::VariableNotAllowed { .. } => "atamp::types::variable_not_allowed",
            K::NotNumeric { .. } => "atamp::types::not_numeric",
            K::ValueType { .. } => "atamp::types::value_type",
            K::DerivedInEffect { .. } => "atamp::types::derived_in_effect",
            K::TestNotFluent { .. } => "atamp::types::test_not_fluent",
            K::UnboundContinuousParameter { .. } => "atamp::types::unbound_continuous_parameter",
            K::SampleMismatch { .. } => "atamp::types::sample_mismatch",
            K::MissingGoal { .. } => "atamp::check::missing_goal",
            K::DuplicateSection { .. } => "atamp::check::duplicate_section",
            K::NonPositiveWeight { .. } => "atamp::tasks::non_positive_weight",
            K::NonPositiveSize { .. } => "atamp::types::non_positive_size",
            K::EmptyRegion { .. } => "atamp::types::empty_region",
            K::OutsideWorkspace { .. } => "atamp::scene::outside_workspace",
            K::NotASubset { .. } => "atamp::tasks::not_a_subset",
            K::MissingRequirement { .. } => "atamp::requirements::missing",
            K::UnusedRequirement { .. } => "atamp::requirements::unused",
            K::NegativeCost { .. } => "atamp::types::negative_cost",
            K::NotImported { .. } => "atamp::resolve::not_imported",
            K::UnknownOption { .. } => "atamp::types::unknown_option",
            K::ExpressionKind { .. } => "atamp::types::expression_kind",
            K::NotAFeature { .. } => "atamp::features::not_a_feature",
            K::InvalidSignature { .. } => "atamp::stdlib::invalid_signature",
            K::UnresolvedImport { .. } => "atamp::resolve::unresolved_import",
            K::MissingFile { .. } => "atamp::resolve::missing_file",
            K::RobotBase { .. } => "atamp::types::robot_base",
            K::ObservedNotFluent { .. } => "atamp::types::observed_not_fluent",
            K::ObservedTwice { .. } => "atamp::resolve::observed_twice",
            K::ImportCycle { .. } => "atamp::resolve::import_cycle",
            K::ImportNotAModule { .. } => "atamp::resolve::import_not_a_module",
        }
    }

    /// How serious it is.
    pub fn severity(&self) -> Severity {
        use CompileErrorKind as K;
        match self.kind {
            K::MissingDomain { .. } | K::MissingRequirement { .. } | K::UnusedRequirement { .. } => {
                Severity::Warning
            }
            _ => Severity::Error,
        }
    }

    /// The help line: a concrete fix.
    pub fn help(&self) -> String {
        use CompileErrorKind as K;
        match &self.kind {
            K::MissingDomain { domain, .. } => {
                format!("pass the file defining `{domain}` too, e.g. `atamp check domain.pddl problem.pddl`")
            }
            K::Unknown { suggestion: Some(s), .. } => format!("did you mean `{s}`?"),
            K::Unknown { kind, actually: Some(actually), name, .. } => {
                format!("`{name}` is {}, not {}", actually.with_article(), kind.with_article())
            }
            K::Unknown { kind: NameKind::Variable, name, .. } => {
                format!("add `{name}` to the parameters, or bind it with `forall` or `exists`")
            }
            K::Unknown { kind: NameKind::Domain, .. } => {
                "check the domain's name, or pass the file that defines it".to_string()
            }
            K::Unknown { kind, name, .. } => {
                format!("declare the {} `{name}`, or check its spelling", kind.word())
            }
            K::Duplicate { kind, name } => {
                format!("rename or remove one of the two {}s named `{name}`", kind.word())
            }
            K::ShadowedVariable { name } => {
                format!("rename this `?{name}`: an enclosing variable already has the name")
            }
            K::CyclicType { name } => format!("break the cycle: `{name}` cannot be its own ancestor"),
            K::ReservedType { name } => {
                format!("`{name}` is atamp's built-in value type; choose another name")
            }
            K::Arity { expected, .. } => {
                format!("give exactly {expected} argument{}", if *expected == 1 { "" } else { "s" })
            }
            K::ArgumentType { expected, .. } => format!("pass an argument of type {expected}"),
            K::VariableNotAllowed { .. } => "use an object here: variables are not bound".to_string(),
            K::NotNumeric { .. } => {
                "use a number, a numeric function such as `(total-cost)`, or arithmetic".to_string()
            }
            K::ValueType { expected, .. } => format!("give {expected}"),
            K::DerivedInEffect { name } => {
                format!("derived predicates follow from their rules; remove `{name}` from the effect")
            }
            K::TestNotFluent { name } => {
                format!("tests are computed from geometry; an effect may only clear one: `(not ({name} …))`")
            }
            K::UnboundContinuousParameter { name } => {
                format!("add `:sample (?{name} SAMPLER ARG…)` to bind it during refinement")
            }
            K::SampleMismatch { sampler, .. } => {
                format!("bind the outputs of `{sampler}` to parameters of the types it declares")
            }
            K::MissingGoal { .. } => "add `(:goal CONDITION)`".to_string(),
            K::DuplicateSection { section } => format!("merge the two `{section}` sections"),
            K::NonPositiveSize { .. } => "sizes are lengths in metres: give a number above 0".to_string(),
            K::EmptyRegion { .. } => {
                "write the corner of smallest coordinates first: `(rect X-MIN Y-MIN X-MAX Y-MAX)`".to_string()
            }
            K::OutsideWorkspace { .. } => {
                "move the body inside the domain's `(:workspace …)`, or make the workspace larger".to_string()
            }
            K::NonPositiveWeight { .. } => {
                "weights are relative frequencies: give a number above 0".to_string()
            }
            K::NotASubset { argument } => format!(
                "`member-of` tests membership in a class subset: declare `{argument} - (subset-of CLASS…)`"
            ),
            K::MissingRequirement { flag, .. } => format!("add `{flag}` to `(:requirements …)`"),
            K::UnusedRequirement { flag } => format!("remove `{flag}` from `(:requirements …)`"),
            K::NegativeCost { .. } => "action costs must be zero or more".to_string(),
            K::NotImported { module, .. } => format!("add `{module}` to the domain's `(:import …)`"),
            K::UnknownOption { accepted, .. } if accepted.is_empty() => {
                "this builtin takes no options".to_string()
            }
            K::UnknownOption { accepted, .. } => {
                let list: Vec<String> = accepted.iter().map(|a| format!("`:{a}`")).collect();
                format!("it accepts {}", list.join(", "))
            }
            K::ExpressionKind { expected, .. } => format!("give {expected} here"),
            K::UnresolvedImport { .. } => {
                "imports are relative to the importing file's folder; check the path".to_string()
            }
            K::MissingFile { .. } => {
                "a robot's `(:urdf \"FILE\")` is relative to the folder of the file that declares it".to_string()
            }
            K::ObservedNotFluent { name } => format!(
                "observe a predicate of `(:predicates …)`; `{name}` is decided otherwise (a test by its body, a derived predicate by its rule)"
            ),
            K::ObservedTwice { name } => format!("keep one `(:observe ({name} …) …)`"),
            K::RobotBase { .. } => {
                "write `(:base pose2)` for a base that drives on the floor, or leave `:base` out for a robot that stays put".to_string()
            }
            K::ImportCycle { .. } => "remove one import of the cycle; a module cannot import itself".to_string(),
            K::ImportNotAModule { .. } => {
                "an imported file holds `(define (module …))` forms only; pass domains and problems to `atamp check`".to_string()
            }
            K::NotAFeature { .. } => {
                "features are stdlib builtins with a `:width`, such as `(std/distance ?x ?y)`".to_string()
            }
            K::InvalidSignature { .. } => {
                "kinds are object, real, pose2, pose3, pose, conf, region, type, word, bool and motion; \
                 a width is a whole number, `classes` or `pose`"
                    .to_string()
            }
        }
    }
}

impl fmt::Display for CompileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use CompileErrorKind as K;
        match &self.kind {
            K::MissingDomain { domain, definition } => write!(
                f,
                "the domain `{domain}` of this {definition} is not among the files checked; \
                 checked on its own"
            ),
            K::Unknown { kind, name, .. } => write!(f, "unknown {} `{name}`", kind.word()),
            K::Duplicate { kind, name } => write!(f, "the {} `{name}` is declared twice", kind.word()),
            K::ShadowedVariable { name } => write!(f, "`?{name}` shadows a variable of the same name"),
            K::CyclicType { name } => write!(f, "the type `{name}` is its own ancestor"),
            K::ReservedType { name } => write!(f, "`{name}` cannot be declared as an object type"),
            K::Arity { kind, name, expected, found } => write!(
                f,
                "the {} `{name}` takes {expected} argument{}, but {found} {} given",
                kind.word(),
                if *expected == 1 { "" } else { "s" },
                if *found == 1 { "was" } else { "were" }
            ),
            K::ArgumentType { argument, found, expected, callee } => {
                write!(f, "`{argument}` is of type {found}, but `{callee}` expects {expected} here")
            }
            K::VariableNotAllowed { name, place } => write!(f, "variable `?{name}` in {place}"),
            K::NotNumeric { expression } => write!(f, "`{expression}` is not a number"),
            K::ValueType { function, expected, found } => {
                write!(f, "`{function}` holds {expected}, but this value is {found}")
            }
            K::DerivedInEffect { name } => write!(f, "the derived predicate `{name}` is set by an effect"),
            K::TestNotFluent { name } => write!(f, "the test `{name}` is set as if it were a fact"),
            K::UnboundContinuousParameter { name } => {
                write!(f, "the continuous parameter `?{name}` is never sampled")
            }
            K::SampleMismatch { sampler, detail } => write!(f, "`{sampler}` {detail}"),
            K::MissingGoal { problem } => write!(f, "the problem `{problem}` has no goal"),
            K::DuplicateSection { section } => write!(f, "`{section}` is given twice"),
            K::NonPositiveWeight { weight } => write!(f, "task weight `{weight}` is not positive"),
            K::NonPositiveSize { what, size } => write!(f, "{what} `{size}` is not positive"),
            K::EmptyRegion { region } => {
                write!(f, "{region} holds no point: its corners are swapped or equal")
            }
            K::OutsideWorkspace { body } => write!(f, "`{body}` starts outside the workspace"),
            K::NotASubset { argument } => write!(f, "`{argument}` is not a `(subset-of …)` task parameter"),
            K::MissingRequirement { flag, used_by } => {
                write!(f, "{used_by} needs `{flag}`, which is not declared")
            }
            K::UnusedRequirement { flag } => write!(f, "`{flag}` is declared but not used"),
            K::NegativeCost { cost } => write!(f, "negative action cost `{cost}`"),
            K::NotImported { builtin, module } => {
                write!(f, "`{builtin}` is declared in `{module}`, which is not imported")
            }
            K::UnknownOption { option, builtin, .. } => write!(f, "`{builtin}` has no option `:{option}`"),
            K::ExpressionKind { expected, found, place } => {
                write!(f, "{place} needs {expected}, but this is {found}")
            }
            K::NotAFeature { name } => write!(f, "`{name}` is not a feature"),
            K::UnresolvedImport { path, reason } => write!(f, "cannot import `{path}`: {reason}"),
            K::MissingFile { path, reason } => write!(f, "cannot find `{path}`: {reason}"),
            K::ObservedNotFluent { name } => {
                write!(f, "`{name}` is not a fluent predicate, so it cannot be observed")
            }
            K::ObservedTwice { name } => write!(f, "`{name}` is observed twice"),
            K::RobotBase { written } => {
                write!(f, "a robot's base moves in `pose2`, not `{written}`")
            }
            K::ImportCycle { path } => write!(f, "importing `{path}` leads back to a file being imported"),
            K::ImportNotAModule { path } => write!(f, "`{path}` holds definitions other than modules"),
            K::InvalidSignature { detail } => write!(f, "{detail}"),
        }
    }
}

impl std::error::Error for CompileError {}

impl miette::Diagnostic for CompileError {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(CompileError::code(self)))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(CompileError::severity(self).into())
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(CompileError::help(self)))
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let label = miette::LabeledSpan::new_primary_with_span(None, self.span);
        Some(Box::new(std::iter::once(label)))
    }
}
