//! Checking the definitions that refer to a domain: problems (objects, initial state, goal,
//! metric), scenes, task distributions and featurisations.

use std::collections::BTreeMap;

use atamp_lang::ast::{self, Definition, InitElement, ProblemSection, SceneSection};

use super::formula::{value_expression_type, Context, ExpressionType};
use super::reporter::Reporter;
use super::requirements::Usage;
use super::scope::Scope;
use super::symbols::DomainSymbols;
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{self, ObjectId, PredicateKind, TypeId, TypeSet, VariableType};
use crate::stdlib::Kind;

/// No builtins from files: definitions other than domains see the stdlib only.
fn no_local_builtins() -> &'static BTreeMap<String, crate::stdlib::Signature> {
    static EMPTY: std::sync::OnceLock<BTreeMap<String, crate::stdlib::Signature>> =
        std::sync::OnceLock::new();
    EMPTY.get_or_init(BTreeMap::new)
}

/// Where checked definitions go.
pub struct Outputs<'p> {
    /// Problems.
    pub problems: &'p mut Vec<ir::Problem>,
    /// Featurisations.
    pub featurisations: &'p mut Vec<ir::Featurisation>,
    /// Task distributions.
    pub task_distributions: &'p mut Vec<ir::TaskDistribution>,
    /// Scenes.
    pub scenes: &'p mut Vec<ir::Scene>,
}

/// Checks one non-domain definition, appending its IR to `outputs`.
pub fn check_definition(
    definition: &Definition,
    domains: &[ir::Domain],
    symbols: &[DomainSymbols],
    outputs: Outputs<'_>,
    reporter: &mut Reporter<'_>,
) {
    let (domain_name, noun) = match definition {
        Definition::Domain(_) | Definition::Module(_) => return,
        Definition::Problem(p) => (p.domain(), "problem"),
        Definition::Tasks(t) => (t.domain.as_ref(), "task distribution"),
        Definition::Features(f) => (f.domain.as_ref(), "featurisation"),
        Definition::Scene(s) => (
            s.sections.iter().find_map(|section| match section {
                SceneSection::Domain(name, _) => Some(name),
                _ => None,
            }),
            "scene",
        ),
    };
    let Some(domain_name) = domain_name else {
        reporter.error(
            CompileErrorKind::Unknown {
                kind: NameKind::Domain,
                name: format!("(the {noun} names none)"),
                suggestion: None,
                actually: None,
            },
            definition.name().span,
        );
        return;
    };
    let key = domain_name.key();
    let Some(index) = domains.iter().position(|d| d.name == key) else {
        reporter.error(
            CompileErrorKind::MissingDomain { domain: domain_name.text.clone(), definition: noun },
            domain_name.span,
        );
        return;
    };
    let (domain, table) = (&domains[index], &symbols[index]);
    match definition {
        Definition::Problem(problem) => {
            if let Some(checked) = check_problem(problem, index as u32, domain, table, reporter) {
                outputs.problems.push(checked);
            }
        }
        Definition::Scene(scene) => {
            outputs.scenes.push(check_scene(scene, index as u32, domain, table, reporter))
        }
        Definition::Tasks(tasks) => {
            outputs.task_distributions.push(check_tasks(tasks, index as u32, domain, table, reporter))
        }
        Definition::Features(features) => {
            let checked = check_features(features, index as u32, domain, table, reporter);
            outputs.featurisations.push(checked);
        }
        Definition::Domain(_) | Definition::Module(_) => {}
    }
}

/// The domain's constants followed by `groups`' objects, by name, and the type of each; a
/// constant listed again with the same type is accepted, as IPC problems sometimes do.
fn objects_of(
    groups: &[&ast::TypedNames],
    domain: &ir::Domain,
    table: &DomainSymbols,
    reporter: &mut Reporter<'_>,
) -> (Vec<ir::Object>, BTreeMap<String, ObjectId>, Vec<TypeId>) {
    let mut objects = domain.constants.clone();
    let mut by_name = table.constants.clone();
    for group_list in groups {
        for group in group_list.iter() {
            let type_ = match &group.type_ {
                None => TypeId(0),
                Some(t) => table.types.resolve(t, reporter).0.first().copied().unwrap_or(TypeId(0)),
            };
            for name in &group.items {
                let key = name.key().to_string();
                if let Some(existing) = by_name.get(&key) {
                    if objects[existing.0 as usize].type_ != type_ || !table.constants.contains_key(&key) {
                        reporter.error(
                            CompileErrorKind::Duplicate { kind: NameKind::Object, name: name.text.clone() },
                            name.span,
                        );
                    }
                    continue;
                }
                by_name.insert(key.clone(), ObjectId(objects.len() as u32));
                objects.push(ir::Object { name: key, type_ });
            }
        }
    }
    let types = objects.iter().map(|o| o.type_).collect();
    (objects, by_name, types)
}

/// Checks an `:init` list; returns its facts and values. A body's pose outside the domain's
/// literal `workspace` is reported there, where the file shows it.
fn check_init(
    elements: &[InitElement],
    workspace: Option<&ir::RegionSpec>,
    context: &mut Context<'_, '_>,
) -> (Vec<ir::GroundAtom>, Vec<ir::GroundValue>) {
    let mut facts = Vec::new();
    let mut values = Vec::new();
    for element in elements {
        match element {
            InitElement::Fact(atom) => {
                let Some((checked, kind)) = context.atom(atom) else { continue };
                if kind == PredicateKind::Test {
                    context.reporter.error(
                        CompileErrorKind::TestNotFluent { name: atom.predicate.text.clone() },
                        atom.span,
                    );
                }
                facts.push(ir::GroundAtom {
                    predicate: checked.predicate,
                    arguments: ground(&checked.arguments),
                });
            }
            InitElement::Value(target, value, span) => {
                if let Some(checked) = check_value(target, value, *span, context) {
                    check_inside(&checked, target, workspace, value.span(), context);
                    values.push(checked);
                }
            }
        }
    }
    facts.sort();
    facts.dedup();
    (facts, values)
}

/// Reports a pose of continuous state (a body's, a robot's home) whose position lies outside a
/// literal rectangle or box workspace.
fn check_inside(
    checked: &ir::GroundValue,
    target: &ast::FunctionTerm,
    workspace: Option<&ir::RegionSpec>,
    span: atamp_lang::Span,
    context: &mut Context<'_, '_>,
) {
    let Some(function) = context.functions.get(checked.function.0 as usize) else { return };
    let ir::Value::Vector(coordinates) = &checked.value else { return };
    let (lower, upper): (&[f64], &[f64]) = match (workspace, &function.value) {
        (Some(ir::RegionSpec::Rect(r)), ir::ValueType::Pose2) => (&r[..2], &r[2..]),
        (Some(ir::RegionSpec::Box(b)), ir::ValueType::Pose3) => (&b[..3], &b[3..]),
        _ => return,
    };
    if !function.continuous || target.arguments.is_empty() {
        return;
    }
    let inside = lower.iter().zip(upper).zip(coordinates).all(|((lo, hi), x)| lo <= x && x <= hi);
    if !inside {
        let body = target.arguments.first().map(|a| match a {
            ast::Term::Name(n) => n.text.clone(),
            ast::Term::Variable(v) => format!("?{}", v.text),
        });
        let body = body.unwrap_or_default();
        context.reporter.error(CompileErrorKind::OutsideWorkspace { body }, span);
    }
}

fn ground(arguments: &[ir::Argument]) -> Vec<ObjectId> {
    arguments
        .iter()
        .map(|a| match a {
            ir::Argument::Object(o) => *o,
            ir::Argument::Variable(_) => ObjectId(0),
        })
        .collect()
}

/// Checks `(= (FUNCTION OBJECT…) VALUE)`.
fn check_value(
    target: &ast::FunctionTerm,
    value: &ast::Expression,
    span: atamp_lang::Span,
    context: &mut Context<'_, '_>,
) -> Option<ir::GroundValue> {
    let (id, function, arguments) = context.function_target(target)?;
    let (lowered, found) = context.expression(value);
    let expected = value_expression_type(&function.value);
    let constant = match (&expected, &found, &lowered) {
        (ExpressionType::Number, ExpressionType::Number, ir::Expression::Number(n)) => {
            Some(ir::Value::Number(*n))
        }
        (
            ExpressionType::Object(want),
            ExpressionType::Object(have),
            ir::Expression::Argument(ir::Argument::Object(o)),
        ) if context.symbols.types.within(have, want) => Some(ir::Value::Object(*o)),
        (ExpressionType::Value(want), ExpressionType::Value(have), ir::Expression::Call(_, parts))
            if want == have =>
        {
            let numbers: Option<Vec<f64>> = parts
                .iter()
                .map(|p| match p {
                    ir::Expression::Number(n) => Some(*n),
                    _ => None,
                })
                .collect();
            numbers.map(ir::Value::Vector)
        }
        _ => None,
    };
    let Some(value) = constant else {
        let describe = |t: &ExpressionType| match t {
            ExpressionType::Object(set) => {
                format!("an object of type {}", context.symbols.types.describe(set))
            }
            ExpressionType::Unknown => "not a constant".to_string(),
            other => other.words(),
        };
        // A literal of the right kind with a part that is not a number (`(pose2 NaN 0 0)`):
        // that part has its own error already, and "a `pose2` is not a `pose2`" would only
        // confuse.
        if matches!((&expected, &found), (ExpressionType::Value(a), ExpressionType::Value(b)) if a == b) {
            return None;
        }
        let (expected, found) = (describe(&expected), describe(&found));
        context.reporter.error(
            CompileErrorKind::ValueType { function: target.function.text.clone(), expected, found },
            span,
        );
        return None;
    };
    Some(ir::GroundValue { function: id, arguments: ground(&arguments), value })
}

/// A context for a problem-level formula over `objects`.
fn context<'a, 'e>(
    table: &'a DomainSymbols,
    domain: &'a ir::Domain,
    by_name: &'a BTreeMap<String, ObjectId>,
    object_types: &'a [TypeId],
    usage: &'a mut Usage,
    reporter: &'a mut Reporter<'e>,
    place: Option<&'static str>,
) -> Context<'a, 'e> {
    Context {
        symbols: table,
        predicates: &domain.predicates,
        functions: &domain.functions,
        objects: by_name,
        object_types,
        scope: Scope::default(),
        reporter,
        ground_only: place,
        usage,
        in_precondition: false,
        subset_variables: Vec::new(),
        imports: None,
        local_builtins: no_local_builtins(),
    }
}

/// Reports a section given more than once.
fn once(
    seen: &mut Vec<&'static str>,
    section: &'static str,
    span: atamp_lang::Span,
    reporter: &mut Reporter<'_>,
) {
    if seen.contains(&section) {
        reporter.error(CompileErrorKind::DuplicateSection { section: section.to_string() }, span);
    }
    seen.push(section);
}

fn check_problem(
    problem: &ast::Problem,
    domain_index: u32,
    domain: &ir::Domain,
    table: &DomainSymbols,
    reporter: &mut Reporter<'_>,
) -> Option<ir::Problem> {
    let groups: Vec<&ast::TypedNames> = problem
        .sections
        .iter()
        .filter_map(|s| match s {
            ProblemSection::Objects(o, _) => Some(o),
            _ => None,
        })
        .collect();
    let (objects, by_name, object_types) = objects_of(&groups, domain, table, reporter);
    let mut usage = Usage::default();
    let mut init = (Vec::new(), Vec::new());
    let mut goal = None;
    let mut goal_variables = Vec::new();
    let mut metric = None;
    let mut seen = Vec::new();
    for section in &problem.sections {
        match section {
            ProblemSection::Domain(_, span) => once(&mut seen, ":domain", *span, reporter),
            ProblemSection::Init(elements, span) => {
                once(&mut seen, ":init", *span, reporter);
                let mut c = context(
                    table,
                    domain,
                    &by_name,
                    &object_types,
                    &mut usage,
                    reporter,
                    Some("the initial state"),
                );
                init = check_init(elements, domain.workspace.as_ref(), &mut c);
            }
            ProblemSection::Goal(condition, span) => {
                once(&mut seen, ":goal", *span, reporter);
                let mut c = context(
                    table,
                    domain,
                    &by_name,
                    &object_types,
                    &mut usage,
                    reporter,
                    Some("a problem's goal"),
                );
                goal = Some(c.condition(condition));
                goal_variables = std::mem::take(&mut c.scope.variables);
            }
            ProblemSection::Metric(optimization, expression, span) => {
                once(&mut seen, ":metric", *span, reporter);
                let mut c =
                    context(table, domain, &by_name, &object_types, &mut usage, reporter, Some("the metric"));
                let (lowered, type_) = c.expression(expression);
                if !matches!(type_, ExpressionType::Number | ExpressionType::Unknown) {
                    reporter.error(
                        CompileErrorKind::NotNumeric { expression: "the metric".into() },
                        expression.span(),
                    );
                }
                metric = Some(ir::Metric {
                    minimize: *optimization == ast::Optimization::Minimize,
                    expression: lowered,
                });
            }
            ProblemSection::Objects(..) | ProblemSection::Requirements(..) => {}
        }
    }
    let Some(goal) = goal else {
        reporter
            .error(CompileErrorKind::MissingGoal { problem: problem.name.text.clone() }, problem.name.span);
        return None;
    };
    Some(ir::Problem {
        name: problem.name.key().to_string(),
        domain: domain_index,
        objects,
        init: init.0,
        values: init.1,
        goal,
        goal_variables,
        metric,
    })
}

fn check_scene(
    scene: &ast::Scene,
    domain_index: u32,
    domain: &ir::Domain,
    table: &DomainSymbols,
    reporter: &mut Reporter<'_>,
) -> ir::Scene {
    let groups: Vec<&ast::TypedNames> = scene
        .sections
        .iter()
        .filter_map(|s| match s {
            SceneSection::Objects(o, _) => Some(o),
            _ => None,
        })
        .collect();
    let (objects, by_name, object_types) = objects_of(&groups, domain, table, reporter);
    let mut usage = Usage::default();
    let mut checked = ir::Scene {
        name: scene.name.key().to_string(),
        domain: domain_index,
        objects: objects.clone(),
        init: Vec::new(),
        values: Vec::new(),
        placements: Vec::new(),
    };
    for section in &scene.sections {
        match section {
            SceneSection::Init(elements, _) => {
                let mut c =
                    context(table, domain, &by_name, &object_types, &mut usage, reporter, Some("a scene"));
                let (facts, values) = check_init(elements, domain.workspace.as_ref(), &mut c);
                checked.init.extend(facts);
                checked.values.extend(values);
            }
            SceneSection::Place(place) => {
                let mut c = context(table, domain, &by_name, &object_types, &mut usage, reporter, None);
                c.scope.declare(&place.variables, &table.types, c.reporter);
                let state = place
                    .state
                    .as_ref()
                    .and_then(|state| c.function_target(state).map(|(id, _, arguments)| (id, arguments)));
                let draw = place.draw.as_ref().map(|d| c.expression(d).0);
                let certifies = place.certifies.as_ref().map(|e| c.expect(e, Kind::Bool, "`:certifies`"));
                let attempts = place.attempts.as_ref().map_or(1000, |n| n.value.max(1.0) as u32);
                checked.placements.push(ir::Placement {
                    variables: std::mem::take(&mut c.scope.variables),
                    state,
                    draw: draw.unwrap_or(ir::Expression::Number(0.0)),
                    certifies,
                    attempts,
                });
            }
            SceneSection::Domain(..) | SceneSection::Objects(..) => {}
        }
    }
    checked
}

fn check_tasks(
    tasks: &ast::TaskDistribution,
    domain_index: u32,
    domain: &ir::Domain,
    table: &DomainSymbols,
    reporter: &mut Reporter<'_>,
) -> ir::TaskDistribution {
    let object_types: Vec<TypeId> = domain.constants.iter().map(|c| c.type_).collect();
    let mut usage = Usage::default();
    let mut names: Vec<String> = Vec::new();
    let mut checked = Vec::new();
    for task in &tasks.tasks {
        let key = task.name.key().to_string();
        if names.contains(&key) {
            reporter.error(
                CompileErrorKind::Duplicate { kind: NameKind::Task, name: task.name.text.clone() },
                task.name.span,
            );
        }
        names.push(key.clone());
        let mut c = context(table, domain, &table.constants, &object_types, &mut usage, reporter, None);
        let mut parameters = Vec::new();
        for group in &task.parameters {
            let (type_, parameter) = match &group.type_ {
                None => {
                    let set = TypeSet(vec![TypeId(0)]);
                    (VariableType::Objects(set.clone()), ir::TaskParameter::Objects(set))
                }
                Some(ast::TaskParameterType::Type(t)) => {
                    let set = table.types.resolve(t, c.reporter);
                    (VariableType::Objects(set.clone()), ir::TaskParameter::Objects(set))
                }
                Some(ast::TaskParameterType::SubsetOf(classes, _)) => {
                    let either = ast::TypeRef::Either { types: classes.clone(), span: group.span };
                    let set = table.types.resolve(&either, c.reporter);
                    (VariableType::Objects(set.clone()), ir::TaskParameter::SubsetOf(set.0))
                }
            };
            let first = c.scope.mark();
            for variable in &group.variables {
                let slot = c.scope.declare_one(variable, type_.clone(), first, c.reporter);
                if matches!(group.type_, Some(ast::TaskParameterType::SubsetOf(..))) {
                    c.subset_variables.push(slot);
                }
                parameters.push(parameter.clone());
            }
        }
        let goal = task.goal.as_ref().map_or(ir::Condition::True, |g| c.condition(g));
        let variables = std::mem::take(&mut c.scope.variables);
        let weight = match &task.weight {
            Some(weight) if weight.value.is_nan() || weight.value <= 0.0 => {
                reporter
                    .error(CompileErrorKind::NonPositiveWeight { weight: weight.text.clone() }, weight.span);
                1.0
            }
            Some(weight) => weight.value,
            None => 1.0,
        };
        checked.push(ir::Task { name: key, variables, parameters, goal, weight, share: 0.0 });
    }
    let total: f64 = checked.iter().map(|t| t.weight).sum();
    for task in &mut checked {
        task.share = task.weight / total;
    }
    ir::TaskDistribution { name: tasks.name.key().to_string(), domain: domain_index, tasks: checked }
}

fn check_features(
    features: &ast::Featurisation,
    domain_index: u32,
    domain: &ir::Domain,
    table: &DomainSymbols,
    reporter: &mut Reporter<'_>,
) -> ir::Featurisation {
    let object_types: Vec<TypeId> = domain.constants.iter().map(|c| c.type_).collect();
    let mut usage = Usage::default();
    let mut node_features = Vec::new();
    let mut edge_features = Vec::new();
    // Every section numbers its variables from slot 0; the IR keeps the first section's, which
    // is the one a featurisation has.
    let mut node_variables = None;
    let mut node_include = Vec::new();
    let mut edge_variables = None;
    for nodes in &features.nodes {
        let mut c = context(table, domain, &table.constants, &object_types, &mut usage, reporter, None);
        c.scope.declare(&nodes.variables, &table.types, c.reporter);
        for name in &nodes.include {
            let term = ast::Term::Name(name.clone());
            if let ir::Argument::Object(object) = c.argument(&term, &TypeSet(vec![TypeId(0)]), ":include") {
                if !node_include.contains(&object) {
                    node_include.push(object);
                }
            }
        }
        for feature in &nodes.features {
            node_features.extend(check_feature(feature, domain, &mut c));
        }
        node_variables.get_or_insert_with(|| c.scope.variables.clone());
    }
    for edges in &features.edges {
        let mut c = context(table, domain, &table.constants, &object_types, &mut usage, reporter, None);
        c.scope.declare(&edges.variables, &table.types, c.reporter);
        for feature in &edges.features {
            edge_features.extend(check_feature(feature, domain, &mut c));
        }
        edge_variables.get_or_insert_with(|| c.scope.variables.clone());
    }
    let width = |list: &[ir::Feature]| list.iter().map(|f| f.width).sum();
    ir::Featurisation {
        name: features.name.key().to_string(),
        domain: domain_index,
        node_width: width(&node_features),
        edge_width: width(&edge_features),
        node_variables: node_variables.unwrap_or_default(),
        node_include,
        node_features,
        edge_variables: edge_variables.unwrap_or_default(),
        edge_features,
    }
}

/// Whether the domain's state holds 3-D poses (`pose3`), which sets the width of pose features.
fn is_spatial(domain: &ir::Domain) -> bool {
    domain.functions.iter().any(|f| f.continuous && f.value == ir::ValueType::Pose3)
}

/// Checks one feature call: a stdlib builtin with a width; returns it with its width.
fn check_feature(feature: &ast::Call, domain: &ir::Domain, c: &mut Context<'_, '_>) -> Option<ir::Feature> {
    let (lowered, _) = c.expression(&ast::Expression::Call(Box::new(feature.clone())));
    let key = feature.function.key();
    let Some(signature) = crate::stdlib::stdlib().builtins.get(key) else {
        // An unknown builtin was reported by the expression check.
        if !key.starts_with("std/") {
            c.reporter
                .error(CompileErrorKind::NotAFeature { name: feature.function.text.clone() }, feature.span);
        }
        return None;
    };
    let Some(width) = signature.width else {
        c.reporter.error(CompileErrorKind::NotAFeature { name: feature.function.text.clone() }, feature.span);
        return None;
    };
    let width = match width {
        crate::stdlib::Width::Fixed(n) => n,
        // One column per declared object type (every type but the root `object`).
        crate::stdlib::Width::Classes => (domain.types.len().saturating_sub(1)).max(1) as u32,
        crate::stdlib::Width::Pose => match is_spatial(domain) {
            true => 6,
            false => 3,
        },
        crate::stdlib::Width::Position => match is_spatial(domain) {
            true => 3,
            false => 2,
        },
    };
    let arguments = match lowered {
        ir::Expression::Call(_, arguments) => arguments,
        _ => Vec::new(),
    };
    Some(ir::Feature { builtin: key.to_string(), arguments, width })
}
