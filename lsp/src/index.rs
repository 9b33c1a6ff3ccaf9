//! Every name of a unit's files, found by walking their syntax trees: where each symbol is
//! declared and every place it is used, with its kind. Hover, navigation, rename, completion and
//! semantic tokens all read this one table.
//!
//! Global symbols (types, predicates, actions, objects, …) are keyed by kind and folded name, as
//! PDDL compares names; a variable by the place its binder declares it, so `?x` of one action is
//! not `?x` of another. A bare name in an argument or value position may be an object, a region
//! or a type: it is recorded as a value and resolved once every declaration is known.

use std::collections::BTreeMap;

use atamp_lang::ast::*;
use atamp_lang::Span;

/// What a name is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Kind {
    /// An object type.
    Type,
    /// A predicate, a test or a derived predicate.
    Predicate,
    /// A numeric function or a state variable.
    Function,
    /// An action.
    Action,
    /// A sampler.
    Sampler,
    /// A region (and the workspace).
    Region,
    /// An object, constant or robot.
    Object,
    /// A task of a task distribution.
    Task,
    /// A domain's name.
    Domain,
    /// The name of a problem, scene, task distribution, featurisation or module.
    Definition,
    /// A stdlib builtin, `std/NAME`.
    Builtin,
    /// A variable, `?x`.
    Variable,
    /// A requirement flag, `:typing`.
    Requirement,
    /// A stdlib module, `std/geometry2d`.
    Module,
}

impl Kind {
    /// The word for hovers and completion details.
    pub fn word(self) -> &'static str {
        match self {
            Kind::Type => "type",
            Kind::Predicate => "predicate",
            Kind::Function => "function",
            Kind::Action => "action",
            Kind::Sampler => "sampler",
            Kind::Region => "region",
            Kind::Object => "object",
            Kind::Task => "task",
            Kind::Domain => "domain",
            Kind::Definition => "definition",
            Kind::Builtin => "builtin",
            Kind::Variable => "variable",
            Kind::Requirement => "requirement",
            Kind::Module => "module",
        }
    }
}

/// Which symbol a name denotes.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Symbol {
    /// A symbol of the unit, by kind and folded name.
    Global(Kind, String),
    /// A variable, by the file and span of the binder that declares it.
    Variable {
        /// The file of the declaration.
        file: usize,
        /// Where the declaring `?x` is written.
        declared: (usize, usize),
    },
}

/// One place a name is written.
#[derive(Clone, Debug)]
pub struct Occurrence {
    /// The file, an index into the analysis's files.
    pub file: usize,
    /// Where the name is written.
    pub span: Span,
    /// What it denotes (`None` for a variable no binder declares).
    pub symbol: Option<Symbol>,
    /// Whether this is the declaration.
    pub declaration: bool,
}

/// A declared symbol, with what hovers and completion show of it.
#[derive(Clone, Debug)]
pub struct Declaration {
    /// What it is.
    pub kind: Kind,
    /// The name as written.
    pub name: String,
    /// The file.
    pub file: usize,
    /// Where the name is written.
    pub span: Span,
    /// Its signature as `.atamp` text: `(reached ?b - block)`, `?b - block`, `b1 - block`.
    pub signature: String,
    /// Its parameters' types, in order, for completing arguments (`None` where untyped).
    pub parameter_types: Vec<Option<String>>,
    /// The types a type or object derives from (for types: its parents; objects: its type).
    pub types: Vec<String>,
    /// A builtin's `:doc` line, as its module declares it.
    pub documentation: Option<String>,
}

/// Everything the walk found, over every file of a unit.
#[derive(Debug, Default)]
pub struct Index {
    /// Every occurrence, in file and source order.
    pub occurrences: Vec<Occurrence>,
    /// Every declaration of a global symbol.
    pub globals: BTreeMap<(Kind, String), Vec<Declaration>>,
    /// Every variable declaration, by its symbol.
    pub variables: BTreeMap<Symbol, Declaration>,
}

/// A name in a position where an object, region or type may stand; resolved after the walk.
const VALUE_KINDS: [Kind; 4] = [Kind::Object, Kind::Region, Kind::Type, Kind::Sampler];

impl Index {
    /// Indexes `files` (by their position in the slice).
    pub fn build(files: &[&File]) -> Index {
        let mut index = Index::default();
        let mut pending_values = Vec::new();
        for (file, parsed) in files.iter().enumerate() {
            let mut walker =
                Walker { file, index: &mut index, scopes: Vec::new(), values: &mut pending_values };
            for definition in &parsed.definitions {
                walker.definition(definition);
            }
        }
        // A bare value name is the object of that name if there is one, else a region, a type or
        // a sampler; a name nothing declares is taken as an (unknown) object.
        for (position, key) in pending_values {
            let kind = VALUE_KINDS
                .into_iter()
                .find(|kind| index.globals.contains_key(&(*kind, key.clone())))
                .unwrap_or(Kind::Object);
            index.occurrences[position].symbol = Some(Symbol::Global(kind, key));
        }
        index.occurrences.sort_by_key(|o| (o.file, o.span.start));
        index
    }

    /// The occurrence whose name covers byte `offset` of `file` (its end counts, so a cursor
    /// just after a name is on it).
    pub fn at(&self, file: usize, offset: usize) -> Option<&Occurrence> {
        let first = self.occurrences.partition_point(|o| (o.file, o.span.end) < (file, offset));
        self.occurrences[first..]
            .iter()
            .take_while(|o| o.file == file && o.span.start <= offset)
            .find(|o| o.span.start <= offset && offset <= o.span.end)
    }

    /// The declarations of `symbol` (several where a name is declared twice, or by two files).
    pub fn declarations(&self, symbol: &Symbol) -> Vec<&Declaration> {
        match symbol {
            Symbol::Global(kind, key) => {
                self.globals.get(&(*kind, key.clone())).map(|d| d.iter().collect()).unwrap_or_default()
            }
            Symbol::Variable { .. } => self.variables.get(symbol).into_iter().collect(),
        }
    }

    /// Every occurrence of `symbol`, declarations included.
    pub fn references<'a>(&'a self, symbol: &'a Symbol) -> impl Iterator<Item = &'a Occurrence> + 'a {
        self.occurrences.iter().filter(move |o| o.symbol.as_ref() == Some(symbol))
    }

    /// Every declaration of a global kind.
    pub fn of_kind(&self, kind: Kind) -> impl Iterator<Item = &Declaration> {
        self.globals
            .range((kind, String::new())..)
            .take_while(move |((k, _), _)| *k == kind)
            .flat_map(|(_, d)| d)
    }

    /// Whether type `type_` is `ancestor` or derives from it (`object` is every type's ancestor).
    pub fn is_subtype(&self, type_: &str, ancestor: &str) -> bool {
        if ancestor == "object" {
            return true;
        }
        let mut pending = vec![type_.to_string()];
        let mut seen = std::collections::BTreeSet::new();
        while let Some(current) = pending.pop() {
            if current == ancestor {
                return true;
            }
            if !seen.insert(current.clone()) {
                continue;
            }
            for declaration in self.globals.get(&(Kind::Type, current)).into_iter().flatten() {
                pending.extend(declaration.types.iter().cloned());
            }
        }
        false
    }
}

/// The walk over one file's definitions.
struct Walker<'a> {
    file: usize,
    index: &'a mut Index,
    /// The variables in scope, innermost last: folded name and declaring span.
    scopes: Vec<(String, Span)>,
    /// Value occurrences to resolve once every file is walked: position and folded name.
    values: &'a mut Vec<(usize, String)>,
}

impl Walker<'_> {
    fn occurrence(&mut self, span: Span, symbol: Option<Symbol>, declaration: bool) {
        self.index.occurrences.push(Occurrence { file: self.file, span, symbol, declaration });
    }

    fn reference(&mut self, kind: Kind, name: &Name) {
        self.occurrence(name.span, Some(Symbol::Global(kind, name.key().to_string())), false);
    }

    fn value(&mut self, name: &Name) {
        self.values.push((self.index.occurrences.len(), name.key().to_string()));
        self.occurrence(name.span, None, false);
    }

    fn declare(&mut self, kind: Kind, name: &Name, signature: String, detail: Detail) {
        self.occurrence(name.span, Some(Symbol::Global(kind, name.key().to_string())), true);
        let declaration = Declaration {
            kind,
            name: name.text.clone(),
            file: self.file,
            span: name.span,
            signature,
            parameter_types: detail.parameter_types,
            types: detail.types,
            documentation: detail.documentation,
        };
        self.index.globals.entry((kind, name.key().to_string())).or_default().push(declaration);
    }

    fn definition(&mut self, definition: &Definition) {
        match definition {
            Definition::Domain(domain) => {
                self.declare(
                    Kind::Domain,
                    &domain.name,
                    format!("(domain {})", domain.name.text),
                    Detail::default(),
                );
                for section in &domain.sections {
                    self.domain_section(section);
                }
            }
            Definition::Problem(problem) => {
                self.declare(
                    Kind::Definition,
                    &problem.name,
                    format!("(problem {})", problem.name.text),
                    Detail::default(),
                );
                for section in &problem.sections {
                    self.problem_section(section);
                }
            }
            Definition::Tasks(tasks) => {
                self.declare(
                    Kind::Definition,
                    &tasks.name,
                    format!("(tasks {})", tasks.name.text),
                    Detail::default(),
                );
                if let Some(domain) = &tasks.domain {
                    self.reference(Kind::Domain, domain);
                }
                for task in &tasks.tasks {
                    self.task(task);
                }
            }
            Definition::Features(features) => {
                self.declare(
                    Kind::Definition,
                    &features.name,
                    format!("(features {})", features.name.text),
                    Detail::default(),
                );
                if let Some(domain) = &features.domain {
                    self.reference(Kind::Domain, domain);
                }
                for nodes in &features.nodes {
                    let depth = self.scopes.len();
                    self.bind(&nodes.variables);
                    for name in &nodes.include {
                        self.value(name);
                    }
                    for call in &nodes.features {
                        self.call(call);
                    }
                    self.scopes.truncate(depth);
                }
                for edges in &features.edges {
                    let depth = self.scopes.len();
                    self.bind(&edges.variables);
                    for call in &edges.features {
                        self.call(call);
                    }
                    self.scopes.truncate(depth);
                }
            }
            Definition::Scene(scene) => {
                self.declare(
                    Kind::Definition,
                    &scene.name,
                    format!("(scene {})", scene.name.text),
                    Detail::default(),
                );
                for section in &scene.sections {
                    self.scene_section(section);
                }
            }
            Definition::Module(module) => {
                self.declare(
                    Kind::Module,
                    &module.name,
                    format!("(module {})", module.name.text),
                    Detail::default(),
                );
                for path in &module.imports {
                    self.module_path(path);
                }
                for builtin in &module.builtins {
                    self.builtin(&module.name, builtin);
                }
            }
        }
    }

    fn domain_section(&mut self, section: &DomainSection) {
        match section {
            DomainSection::Requirements(flags, _) => self.requirements(flags),
            DomainSection::Types(groups, _) => self.typed_names(groups, Kind::Type),
            DomainSection::Constants(groups, _) => self.typed_names(groups, Kind::Object),
            DomainSection::Predicates(skeletons, _) => {
                for skeleton in skeletons {
                    self.skeleton(Kind::Predicate, skeleton, None);
                }
            }
            DomainSection::Functions(groups, _) | DomainSection::State(groups, _) => {
                for group in groups {
                    for skeleton in &group.functions {
                        let result = group.value_type.as_ref().map(|t| t.text.as_str());
                        self.skeleton(Kind::Function, skeleton, result);
                    }
                    if let Some(type_) = &group.value_type {
                        self.value_type(type_);
                    }
                }
            }
            DomainSection::Action(action) => self.action(action),
            DomainSection::Derived(derived) => {
                let depth = self.scopes.len();
                self.reference(Kind::Predicate, &derived.head.name);
                self.bind(&derived.head.parameters);
                self.condition(&derived.condition);
                self.scopes.truncate(depth);
            }
            DomainSection::Import(paths, _) => {
                for path in paths {
                    self.module_path(path);
                }
            }
            DomainSection::Robot(robot) => {
                let signature = format!("(:robot {})", robot.name.text);
                self.declare(
                    Kind::Object,
                    &robot.name,
                    signature,
                    Detail { types: vec!["robot".into()], ..Detail::default() },
                );
            }
            DomainSection::Shape(shape) => self.value(&shape.target),
            DomainSection::Region(region) => {
                let depth = self.scopes.len();
                let mut parameter_types = Vec::new();
                for argument in &region.parameters {
                    match argument {
                        RegionArgument::Variables(group) => {
                            parameter_types
                                .extend(group.items.iter().map(|_| type_text(group.type_.as_ref())));
                        }
                        RegionArgument::Constant(_) => parameter_types.push(None),
                    }
                }
                let signature = format!("(:region {})", region.name.text);
                self.declare(
                    Kind::Region,
                    &region.name,
                    signature,
                    Detail { parameter_types, ..Detail::default() },
                );
                for argument in &region.parameters {
                    match argument {
                        RegionArgument::Variables(group) => self.bind(std::slice::from_ref(group)),
                        RegionArgument::Constant(name) => self.value(name),
                    }
                }
                self.region_body(&region.body);
                self.scopes.truncate(depth);
            }
            DomainSection::Workspace(body, _) => self.region_body(body),
            DomainSection::Test(test) => {
                let depth = self.scopes.len();
                self.skeleton(Kind::Predicate, &test.head, None);
                self.bind(&test.head.parameters);
                self.expression(&test.body);
                self.scopes.truncate(depth);
            }
            DomainSection::Observe(observation) => {
                let depth = self.scopes.len();
                self.reference(Kind::Predicate, &observation.head.name);
                self.bind(&observation.head.parameters);
                self.expression(&observation.body);
                self.scopes.truncate(depth);
            }
            DomainSection::Sampler(sampler) => {
                let depth = self.scopes.len();
                let inputs = typed_variables_text(&sampler.inputs);
                let outputs = typed_variables_text(&sampler.outputs);
                let signature =
                    format!("(:sampler {} :inputs ({inputs}) :outputs ({outputs}))", sampler.name.text);
                let parameter_types = parameter_types(&sampler.inputs);
                self.declare(
                    Kind::Sampler,
                    &sampler.name,
                    signature,
                    Detail { parameter_types, ..Detail::default() },
                );
                self.bind(&sampler.inputs);
                self.bind(&sampler.outputs);
                for expression in sampler.draw.iter().chain(&sampler.certifies) {
                    self.expression(expression);
                }
                self.scopes.truncate(depth);
            }
        }
    }

    fn problem_section(&mut self, section: &ProblemSection) {
        match section {
            ProblemSection::Domain(name, _) => self.reference(Kind::Domain, name),
            ProblemSection::Requirements(flags, _) => self.requirements(flags),
            ProblemSection::Objects(groups, _) => self.typed_names(groups, Kind::Object),
            ProblemSection::Init(elements, _) => self.init(elements),
            ProblemSection::Goal(condition, _) => self.condition(condition),
            ProblemSection::Metric(_, expression, _) => self.expression(expression),
        }
    }

    fn scene_section(&mut self, section: &SceneSection) {
        match section {
            SceneSection::Domain(name, _) => self.reference(Kind::Domain, name),
            SceneSection::Objects(groups, _) => self.typed_names(groups, Kind::Object),
            SceneSection::Init(elements, _) => self.init(elements),
            SceneSection::Place(placement) => {
                let depth = self.scopes.len();
                self.bind(&placement.variables);
                if let Some(state) = &placement.state {
                    self.function_term(state);
                }
                for expression in placement.draw.iter().chain(&placement.certifies) {
                    self.expression(expression);
                }
                self.scopes.truncate(depth);
            }
        }
    }

    fn task(&mut self, task: &TaskDecl) {
        let depth = self.scopes.len();
        let mut parts = Vec::new();
        let mut parameter_types = Vec::new();
        for group in &task.parameters {
            let type_ = match &group.type_ {
                Some(TaskParameterType::Type(type_)) => Some(type_ref_text(type_)),
                Some(TaskParameterType::SubsetOf(names, _)) => {
                    let names: Vec<&str> = names.iter().map(|n| n.text.as_str()).collect();
                    Some(format!("(subset-of {})", names.join(" ")))
                }
                None => None,
            };
            let variables: Vec<String> = group.variables.iter().map(|v| format!("?{}", v.text)).collect();
            parts.push(match &type_ {
                Some(type_) => format!("{} - {type_}", variables.join(" ")),
                None => variables.join(" "),
            });
            let simple = match &group.type_ {
                Some(TaskParameterType::Type(TypeRef::Name(name))) => Some(name.key().to_string()),
                _ => None,
            };
            parameter_types.extend(group.variables.iter().map(|_| simple.clone()));
        }
        let signature = format!("(:task ({} {}))", task.name.text, parts.join(" ")).replace(" ))", "))");
        self.declare(Kind::Task, &task.name, signature, Detail { parameter_types, ..Detail::default() });
        for group in &task.parameters {
            let type_ = match &group.type_ {
                Some(TaskParameterType::Type(type_)) => Some(type_ref_text(type_)),
                _ => None,
            };
            for variable in &group.variables {
                self.bind_one(variable, type_.as_deref());
            }
            match &group.type_ {
                Some(TaskParameterType::Type(type_)) => self.type_ref(type_),
                Some(TaskParameterType::SubsetOf(names, _)) => {
                    for name in names {
                        self.reference(Kind::Type, name);
                    }
                }
                None => {}
            }
        }
        if let Some(goal) = &task.goal {
            self.condition(goal);
        }
        self.scopes.truncate(depth);
    }

    fn action(&mut self, action: &Action) {
        let depth = self.scopes.len();
        let signature = format!(
            "(:action {} :parameters ({}))",
            action.name.text,
            typed_variables_text(&action.parameters)
        );
        let parameter_types = parameter_types(&action.parameters);
        self.declare(Kind::Action, &action.name, signature, Detail { parameter_types, ..Detail::default() });
        self.bind(&action.parameters);
        for sample in &action.samples {
            for output in &sample.outputs {
                self.variable(output);
            }
            self.reference(Kind::Sampler, &sample.sampler);
            for argument in &sample.arguments {
                self.term(argument);
            }
        }
        if let Some(precondition) = &action.precondition {
            self.condition(precondition);
        }
        if let Some(effect) = &action.effect {
            self.effect(effect);
        }
        for expression in action.motion.iter().chain(&action.cost) {
            self.expression(expression);
        }
        self.scopes.truncate(depth);
    }

    fn builtin(&mut self, module: &Name, builtin: &Builtin) {
        let depth = self.scopes.len();
        let name = &builtin.signature.name;
        // Builtins are called by their module's namespace: `std/near-pose` for `std/samplers`.
        let namespace = module.text.split('/').next().unwrap_or("std");
        let called = Name::new(format!("{namespace}/{}", name.text), name.span);
        let result = builtin.result.as_ref().map_or(String::new(), |r| format!(" - {}", r.text));
        let signature =
            format!("({} {}){result}", called.text, typed_variables_text(&builtin.signature.parameters))
                .replace(" )", ")");
        let parameter_types = parameter_types(&builtin.signature.parameters);
        let documentation = builtin.doc.as_ref().map(|doc| doc.value.clone());
        self.declare(
            Kind::Builtin,
            &called,
            signature,
            Detail { parameter_types, types: Vec::new(), documentation },
        );
        self.bind(&builtin.signature.parameters);
        self.scopes.truncate(depth);
    }

    fn module_path(&mut self, path: &ModulePath) {
        if let ModulePath::Module(name) = path {
            self.reference(Kind::Module, name);
        }
    }

    fn requirements(&mut self, flags: &[Requirement]) {
        for flag in flags {
            let key = flag.text.to_ascii_lowercase();
            self.occurrence(flag.span, Some(Symbol::Global(Kind::Requirement, key)), false);
        }
    }

    /// `a b - t c - u`: declarations of `kind` (types or objects) and references to their types.
    fn typed_names(&mut self, groups: &TypedNames, kind: Kind) {
        for group in groups {
            let types = match &group.type_ {
                Some(TypeRef::Name(name)) => vec![name.key().to_string()],
                Some(TypeRef::Either { types, .. }) => types.iter().map(|t| t.key().to_string()).collect(),
                None if kind == Kind::Type => Vec::new(),
                None => vec!["object".to_string()],
            };
            let type_text = group.type_.as_ref().map(type_ref_text);
            for item in &group.items {
                let signature = match &type_text {
                    Some(type_) => format!("{} - {type_}", item.text),
                    None => item.text.clone(),
                };
                self.declare(kind, item, signature, Detail { types: types.clone(), ..Detail::default() });
            }
            if let Some(type_) = &group.type_ {
                self.type_ref(type_);
            }
        }
    }

    /// A predicate's or function's declaration with its typed parameters (a scope of their own).
    fn skeleton(&mut self, kind: Kind, skeleton: &AtomSkeleton, result: Option<&str>) {
        let depth = self.scopes.len();
        let parameters = typed_variables_text(&skeleton.parameters);
        let head = if parameters.is_empty() {
            format!("({})", skeleton.name.text)
        } else {
            format!("({} {parameters})", skeleton.name.text)
        };
        let signature = match result {
            Some(result) => format!("{head} - {result}"),
            None => head,
        };
        let parameter_types = parameter_types(&skeleton.parameters);
        self.declare(kind, &skeleton.name, signature, Detail { parameter_types, ..Detail::default() });
        self.bind(&skeleton.parameters);
        self.scopes.truncate(depth);
    }

    fn value_type(&mut self, name: &Name) {
        // `number`, `pose2`, … are atamp's value types, not declared ones; a declared type
        // name here is a reference to it.
        if self.index.globals.contains_key(&(Kind::Type, name.key().to_string())) {
            self.reference(Kind::Type, name);
        }
    }

    fn type_ref(&mut self, type_: &TypeRef) {
        match type_ {
            TypeRef::Name(name) => self.type_name(name),
            TypeRef::Either { types, .. } => {
                for name in types {
                    self.type_name(name);
                }
            }
        }
    }

    fn type_name(&mut self, name: &Name) {
        // Value types (`pose2`, `real`) are atamp's own, not declared ones: leave them to the
        // semantic tokens' plain words unless a domain declares the name.
        const VALUE_TYPES: [&str; 8] =
            ["number", "real", "pose", "pose2", "pose3", "conf", "region", "motion"];
        if VALUE_TYPES.contains(&name.key())
            && !self.index.globals.contains_key(&(Kind::Type, name.key().to_string()))
        {
            return;
        }
        self.reference(Kind::Type, name);
    }

    /// Declares typed variables in the current scope.
    fn bind(&mut self, groups: &[TypedGroup<Variable>]) {
        for group in groups {
            let type_ = type_text(group.type_.as_ref());
            for variable in &group.items {
                self.bind_one(variable, type_.as_deref());
            }
            if let Some(type_) = &group.type_ {
                self.type_ref(type_);
            }
        }
    }

    fn bind_one(&mut self, variable: &Variable, type_: Option<&str>) {
        let symbol = Symbol::Variable { file: self.file, declared: (variable.span.start, variable.span.end) };
        self.occurrence(variable.span, Some(symbol.clone()), true);
        let signature = match type_ {
            Some(type_) => format!("?{} - {type_}", variable.text),
            None => format!("?{}", variable.text),
        };
        let declaration = Declaration {
            kind: Kind::Variable,
            name: format!("?{}", variable.text),
            file: self.file,
            span: variable.span,
            signature,
            parameter_types: Vec::new(),
            types: type_.map(|t| vec![t.to_ascii_lowercase()]).unwrap_or_default(),
            documentation: None,
        };
        self.index.variables.insert(symbol, declaration);
        self.scopes.push((variable.key().to_string(), variable.span));
    }

    fn variable(&mut self, variable: &Variable) {
        let declared = self.scopes.iter().rev().find(|(key, _)| key == variable.key()).map(|(_, span)| *span);
        let symbol =
            declared.map(|span| Symbol::Variable { file: self.file, declared: (span.start, span.end) });
        self.occurrence(variable.span, symbol, false);
    }

    fn term(&mut self, term: &Term) {
        match term {
            Term::Variable(variable) => self.variable(variable),
            Term::Name(name) => self.value(name),
        }
    }

    fn atom(&mut self, atom: &Atom) {
        self.reference(Kind::Predicate, &atom.predicate);
        for argument in &atom.arguments {
            self.term(argument);
        }
    }

    fn function_term(&mut self, term: &FunctionTerm) {
        self.reference(Kind::Function, &term.function);
        for argument in &term.arguments {
            self.term(argument);
        }
    }

    fn init(&mut self, elements: &[InitElement]) {
        for element in elements {
            match element {
                InitElement::Fact(atom) => self.atom(atom),
                InitElement::Value(term, value, _) => {
                    self.function_term(term);
                    self.expression(value);
                }
            }
        }
    }

    fn condition(&mut self, condition: &Condition) {
        match condition {
            Condition::And(parts, _) | Condition::Or(parts, _) => {
                for part in parts {
                    self.condition(part);
                }
            }
            Condition::Not(inner, _) => self.condition(inner),
            Condition::Imply(premise, conclusion, _) => {
                self.condition(premise);
                self.condition(conclusion);
            }
            Condition::Exists(variables, inner, _) | Condition::Forall(variables, inner, _) => {
                let depth = self.scopes.len();
                self.bind(variables);
                self.condition(inner);
                self.scopes.truncate(depth);
            }
            Condition::Compare(_, left, right, _) => {
                self.expression(left);
                self.expression(right);
            }
            Condition::Atom(atom) => self.atom(atom),
        }
    }

    fn effect(&mut self, effect: &Effect) {
        match effect {
            Effect::And(parts, _) => {
                for part in parts {
                    self.effect(part);
                }
            }
            Effect::Forall(variables, inner, _) => {
                let depth = self.scopes.len();
                self.bind(variables);
                self.effect(inner);
                self.scopes.truncate(depth);
            }
            Effect::When(condition, inner, _) => {
                self.condition(condition);
                self.effect(inner);
            }
            Effect::Delete(atom, _) | Effect::Add(atom) => self.atom(atom),
            Effect::Numeric(_, target, value, _) => {
                self.function_term(target);
                self.expression(value);
            }
        }
    }

    fn expression(&mut self, expression: &Expression) {
        match expression {
            Expression::Number(_) | Expression::String(_) => {}
            Expression::Variable(variable) => self.variable(variable),
            Expression::Name(name) => self.value(name),
            Expression::Arithmetic(_, parts, _) => {
                for part in parts {
                    self.expression(part);
                }
            }
            Expression::Call(call) => self.call(call),
        }
    }

    fn call(&mut self, call: &Call) {
        if call.function.text.contains('/') {
            self.reference(Kind::Builtin, &call.function);
        } else if self.index.globals.contains_key(&(Kind::Predicate, call.function.key().to_string()))
            && !self.index.globals.contains_key(&(Kind::Function, call.function.key().to_string()))
        {
            // A test called as a value, e.g. in a certificate.
            self.reference(Kind::Predicate, &call.function);
        } else {
            self.reference(Kind::Function, &call.function);
        }
        for argument in &call.arguments {
            self.expression(argument);
        }
        for option in &call.options {
            if let Some(value) = &option.value {
                self.expression(value);
            }
        }
    }

    fn region_body(&mut self, body: &RegionBody) {
        match body {
            RegionBody::Call(call) => self.call(call),
            RegionBody::Union(parts, _) => parts.iter().for_each(|part| self.region_body(part)),
            RegionBody::Rect(..) | RegionBody::Box(..) => {}
        }
    }
}

/// What a declaration records besides its name and signature.
#[derive(Default)]
struct Detail {
    parameter_types: Vec<Option<String>>,
    types: Vec<String>,
    documentation: Option<String>,
}

fn type_ref_text(type_: &TypeRef) -> String {
    match type_ {
        TypeRef::Name(name) => name.text.clone(),
        TypeRef::Either { types, .. } => {
            let names: Vec<&str> = types.iter().map(|t| t.text.as_str()).collect();
            format!("(either {})", names.join(" "))
        }
    }
}

fn type_text(type_: Option<&TypeRef>) -> Option<String> {
    type_.map(type_ref_text)
}

/// `?a ?b - t ?c`: a typed variable list as written, groups joined by spaces.
pub fn typed_variables_text(groups: &[TypedGroup<Variable>]) -> String {
    let parts: Vec<String> = groups
        .iter()
        .map(|group| {
            let variables: Vec<String> = group.items.iter().map(|v| format!("?{}", v.text)).collect();
            match &group.type_ {
                Some(type_) => format!("{} - {}", variables.join(" "), type_ref_text(type_)),
                None => variables.join(" "),
            }
        })
        .collect();
    parts.join(" ")
}

/// The folded type of each parameter, in order (`None` for untyped ones and `either`).
fn parameter_types(groups: &[TypedGroup<Variable>]) -> Vec<Option<String>> {
    groups
        .iter()
        .flat_map(|group| {
            let type_ = match &group.type_ {
                Some(TypeRef::Name(name)) => Some(name.key().to_string()),
                _ => None,
            };
            group.items.iter().map(move |_| type_.clone())
        })
        .collect()
}
