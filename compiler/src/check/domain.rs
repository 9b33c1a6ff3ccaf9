//! Checking a domain: its vocabulary first (types, constants, predicates, functions, tests,
//! samplers, regions, robots), then every action, axiom, test body and sampler against it.

use atamp_lang::ast::{self, DomainSection};

use super::formula::{Context, ExpressionType};
use super::reporter::{suggest, Reporter};
use super::requirements::{check_requirements, Usage};
use super::scope::Scope;
use super::symbols::{DomainSymbols, SamplerSignature};
use super::types::{value_type, TypeTable};
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{self, ObjectId, PredicateKind, TypeId, TypeSet, ValueType, VariableType};
use crate::stdlib::{stdlib, Kind, Signature};
use std::collections::BTreeMap;

/// Checks one domain, returning its IR and its symbols (for its problems).
///
/// `imported` holds the builtins the domain's relative imports bring; `None` when no source
/// provider resolved them, which makes every relative import an error.
pub fn check_domain(
    domain: &ast::Domain,
    imported: Option<&BTreeMap<String, Signature>>,
    reporter: &mut Reporter<'_>,
) -> (ir::Domain, DomainSymbols) {
    let mut usage = Usage::default();
    let type_sections: Vec<&ast::TypedNames> = domain
        .sections
        .iter()
        .filter_map(|s| match s {
            DomainSection::Types(t, _) => Some(t),
            _ => None,
        })
        .collect();
    let types = TypeTable::build(&type_sections, reporter);
    usage.typing |= types.types.len() > 1;
    let mut symbols = DomainSymbols { types, ..DomainSymbols::default() };
    let mut ir_domain = ir::Domain {
        name: domain.name.text.to_ascii_lowercase(),
        requirements: Vec::new(),
        types: Vec::new(),
        constants: Vec::new(),
        predicates: Vec::new(),
        functions: Vec::new(),
        actions: Vec::new(),
        axioms: Vec::new(),
        shapes: Vec::new(),
        workspace: None,
        regions: Vec::new(),
        tests: Vec::new(),
        samplers: Vec::new(),
    };
    declare_vocabulary(domain, &mut symbols, &mut ir_domain, reporter);
    let n_actions = domain.sections.iter().filter(|s| matches!(s, DomainSection::Action(_))).count();
    ir_domain.actions.reserve_exact(n_actions);
    let sampler_order = sampler_order(domain);

    let imports = check_imports(domain, imported.is_some(), reporter);
    let no_builtins = BTreeMap::new();
    let local_builtins = imported.unwrap_or(&no_builtins);
    let object_types: Vec<TypeId> = ir_domain.constants.iter().map(|c| c.type_).collect();
    let constants = symbols.constants.clone();
    for section in &domain.sections {
        let mut context = Context {
            symbols: &symbols,
            predicates: &ir_domain.predicates,
            functions: &ir_domain.functions,
            objects: &constants,
            object_types: &object_types,
            scope: Scope::default(),
            reporter,
            ground_only: None,
            usage: &mut usage,
            in_precondition: false,
            subset_variables: Vec::new(),
            imports: Some(&imports),
            local_builtins,
        };
        match section {
            DomainSection::Action(action) => {
                let checked = check_action(action, &sampler_order, &mut context);
                ir_domain.actions.push(checked);
            }
            DomainSection::Shape(shape) => {
                if let Some(def) = check_shape(shape, context.symbols, context.reporter) {
                    ir_domain.shapes.push(def);
                }
            }
            DomainSection::Workspace(body, _) => {
                ir_domain.workspace = Some(region_spec(body, &mut context));
            }
            DomainSection::Region(region) => {
                for argument in &region.parameters {
                    if let ast::RegionArgument::Variables(group) = argument {
                        context.scope.declare(&vec![group.clone()], &symbols.types, context.reporter);
                    }
                }
                let body = region_spec(&region.body, &mut context);
                let name = region.name.text.to_ascii_lowercase();
                if !ir_domain.regions.iter().any(|r| r.name == name) {
                    let parameters = region.parameters.len() as u32;
                    ir_domain.regions.push(ir::RegionDef { name, parameters, body });
                }
            }
            DomainSection::Derived(derived) => {
                context.usage.derived = true;
                if let Some(axiom) = check_axiom(derived, &mut context) {
                    ir_domain.axioms.push(axiom);
                }
            }
            DomainSection::Test(test) => {
                context.scope.declare(&test.head.parameters, &symbols.types, context.reporter);
                let body = context.expect(&test.body, Kind::Bool, "a test");
                if let Some(&predicate) = symbols.predicates.get(&test.head.name.text.to_ascii_lowercase()) {
                    if !ir_domain.tests.iter().any(|t| t.predicate == predicate) {
                        let variables = std::mem::take(&mut context.scope.variables);
                        ir_domain.tests.push(ir::TestDef { predicate, variables, body });
                    }
                }
            }
            DomainSection::Sampler(sampler) => {
                let inputs = context.scope.declare(&sampler.inputs, &symbols.types, context.reporter);
                let outputs = context.scope.declare(&sampler.outputs, &symbols.types, context.reporter);
                let mut draw_ir = None;
                if let Some(draw) = &sampler.draw {
                    // A sampler of one continuous output draws a value of that type.
                    let kind = match outputs.as_slice() {
                        [slot] => match &context.scope.variables[*slot as usize].type_ {
                            VariableType::Value(ValueType::Pose2) => Some(Kind::Pose2),
                            VariableType::Value(ValueType::Pose3) => Some(Kind::Pose3),
                            VariableType::Value(ValueType::Conf) => Some(Kind::Conf),
                            VariableType::Value(ValueType::Number) => Some(Kind::Real),
                            _ => None,
                        },
                        _ => None,
                    };
                    draw_ir = Some(match kind {
                        Some(kind) => context.expect(draw, kind, "`:draw`"),
                        None => context.expression(draw).0,
                    });
                }
                let certifies =
                    sampler.certifies.as_ref().map(|c| context.expect(c, Kind::Bool, "`:certifies`"));
                let name = sampler.name.text.to_ascii_lowercase();
                if !ir_domain.samplers.iter().any(|s| s.name == name) {
                    ir_domain.samplers.push(ir::SamplerDef {
                        name,
                        variables: std::mem::take(&mut context.scope.variables),
                        inputs: inputs.len() as u32,
                        draw: draw_ir,
                        certifies,
                    });
                }
            }
            _ => {}
        }
    }
    ir_domain.requirements = check_requirements(&domain.sections, &usage, reporter);
    ir_domain.types = symbols.types.types.clone();
    (ir_domain, symbols)
}

/// The stdlib modules a domain imports, reporting unknown ones.
fn check_imports(domain: &ast::Domain, resolved: bool, reporter: &mut Reporter<'_>) -> Vec<String> {
    let known = &stdlib().modules;
    let mut imports = Vec::new();
    for section in &domain.sections {
        let DomainSection::Import(paths, _) = section else { continue };
        for path in paths {
            // Relative files were read through the source provider before checking; stdlib
            // modules are embedded and checked here.
            let name = match path {
                ast::ModulePath::Module(name) => name,
                ast::ModulePath::File(file) if !resolved => {
                    reporter.error(
                        CompileErrorKind::UnresolvedImport {
                            path: file.value.clone(),
                            reason: "no source provider was given to read it".into(),
                        },
                        file.span,
                    );
                    continue;
                }
                ast::ModulePath::File(_) => continue,
            };
            if known.iter().any(|m| name.is(m)) {
                imports.push(name.text.to_ascii_lowercase());
            } else {
                reporter.error(
                    CompileErrorKind::Unknown {
                        kind: NameKind::Module,
                        name: name.text.clone(),
                        suggestion: suggest(&name.text, known.iter().map(String::as_str)),
                        actually: None,
                    },
                    name.span,
                );
            }
        }
    }
    imports
}

/// Declares every name of the domain, in an order that lets sections refer to each other.
fn declare_vocabulary(
    domain: &ast::Domain,
    symbols: &mut DomainSymbols,
    ir_domain: &mut ir::Domain,
    reporter: &mut Reporter<'_>,
) {
    for section in &domain.sections {
        match section {
            DomainSection::Constants(groups, _) => {
                for group in groups {
                    let type_ = group_type(&symbols.types, group.type_.as_ref(), reporter);
                    for name in &group.items {
                        declare_object(symbols, ir_domain, name, type_, reporter);
                    }
                }
            }
            DomainSection::Robot(robot) => {
                declare_object(symbols, ir_domain, &robot.name, TypeId(0), reporter)
            }
            _ => {}
        }
    }
    for section in &domain.sections {
        match section {
            DomainSection::Predicates(skeletons, _) => {
                for skeleton in skeletons {
                    declare_predicate(symbols, ir_domain, skeleton, PredicateKind::Fluent, reporter);
                }
            }
            DomainSection::Test(test) => {
                declare_predicate(symbols, ir_domain, &test.head, PredicateKind::Test, reporter)
            }
            DomainSection::Functions(groups, _) | DomainSection::State(groups, _) => {
                let continuous = matches!(section, DomainSection::State(..));
                for group in groups {
                    let value =
                        function_value(&symbols.types, group.value_type.as_ref(), continuous, reporter);
                    for skeleton in &group.functions {
                        declare_function(symbols, ir_domain, skeleton, value.clone(), continuous, reporter);
                    }
                }
            }
            DomainSection::Region(region) => declare_region(symbols, region, reporter),
            DomainSection::Sampler(sampler) => declare_sampler(symbols, sampler, reporter),
            DomainSection::Action(action) => {
                let key = action.name.text.to_ascii_lowercase();
                if symbols.actions.insert(key, action.name.span).is_some() {
                    reporter.error(
                        CompileErrorKind::Duplicate {
                            kind: NameKind::Action,
                            name: action.name.text.clone(),
                        },
                        action.name.span,
                    );
                }
            }
            _ => {}
        }
    }
    for section in &domain.sections {
        if let DomainSection::Derived(derived) = section {
            match symbols.predicates.get(&derived.head.name.text.to_ascii_lowercase()) {
                Some(id) => ir_domain.predicates[id.0 as usize].kind = PredicateKind::Derived,
                None => {
                    // PDDL declares derived predicates in `:predicates`; atamp declares them
                    // from their rule when the file does not, as planners do.
                    declare_predicate(symbols, ir_domain, &derived.head, PredicateKind::Derived, reporter);
                }
            }
        }
    }
}

/// The single type of a typed group of names (`- (either …)` is not an object's type).
fn group_type(types: &TypeTable, type_: Option<&ast::TypeRef>, reporter: &mut Reporter<'_>) -> TypeId {
    match type_ {
        None => TypeId(0),
        Some(written) => types.resolve(written, reporter).0.first().copied().unwrap_or(TypeId(0)),
    }
}

/// Declares an object, or reports that the name is taken.
pub fn declare_object(
    symbols: &mut DomainSymbols,
    ir_domain: &mut ir::Domain,
    name: &ast::Name,
    type_: TypeId,
    reporter: &mut Reporter<'_>,
) {
    let key = name.text.to_ascii_lowercase();
    if symbols.constants.contains_key(&key) {
        reporter.error(
            CompileErrorKind::Duplicate { kind: NameKind::Object, name: name.text.clone() },
            name.span,
        );
        return;
    }
    symbols.constants.insert(key.clone(), ObjectId(ir_domain.constants.len() as u32));
    ir_domain.constants.push(ir::Object { name: key, type_ });
}

/// The parameter types of a signature; continuous parameter types are errors here.
fn parameter_types(
    types: &TypeTable,
    parameters: &ast::TypedVariables,
    reporter: &mut Reporter<'_>,
) -> Vec<TypeSet> {
    let mut out = Vec::new();
    for group in parameters {
        let set = match &group.type_ {
            None => TypeSet(vec![TypeId(0)]),
            Some(written) => types.resolve(written, reporter),
        };
        out.extend(std::iter::repeat_n(set, group.items.len()));
    }
    out
}

fn declare_predicate(
    symbols: &mut DomainSymbols,
    ir_domain: &mut ir::Domain,
    skeleton: &ast::AtomSkeleton,
    kind: PredicateKind,
    reporter: &mut Reporter<'_>,
) {
    let key = skeleton.name.text.to_ascii_lowercase();
    if symbols.predicates.contains_key(&key) {
        reporter.error(
            CompileErrorKind::Duplicate { kind: NameKind::Predicate, name: skeleton.name.text.clone() },
            skeleton.name.span,
        );
        return;
    }
    let parameters = parameter_types(&symbols.types, &skeleton.parameters, reporter);
    symbols.predicates.insert(key.clone(), ir::PredicateId(ir_domain.predicates.len() as u32));
    ir_domain.predicates.push(ir::Predicate { name: key, parameters, kind });
}

fn function_value(
    types: &TypeTable,
    written: Option<&ast::Name>,
    continuous: bool,
    reporter: &mut Reporter<'_>,
) -> ValueType {
    let Some(name) = written else { return ValueType::Number };
    if let Some(value) = value_type(&name.text) {
        return value;
    }
    match types.lookup(&name.text) {
        Some(id) if !continuous => ValueType::Object(id),
        _ => {
            let candidates: Vec<&str> =
                types.names().chain(super::types::VALUE_TYPES.iter().copied()).collect();
            reporter.error(
                CompileErrorKind::Unknown {
                    kind: NameKind::Type,
                    name: name.text.clone(),
                    suggestion: suggest(&name.text, candidates.into_iter()),
                    actually: None,
                },
                name.span,
            );
            ValueType::Number
        }
    }
}

fn declare_function(
    symbols: &mut DomainSymbols,
    ir_domain: &mut ir::Domain,
    skeleton: &ast::AtomSkeleton,
    value: ValueType,
    continuous: bool,
    reporter: &mut Reporter<'_>,
) {
    let key = skeleton.name.text.to_ascii_lowercase();
    if symbols.functions.contains_key(&key) {
        reporter.error(
            CompileErrorKind::Duplicate { kind: NameKind::Function, name: skeleton.name.text.clone() },
            skeleton.name.span,
        );
        return;
    }
    let parameters = parameter_types(&symbols.types, &skeleton.parameters, reporter);
    symbols.functions.insert(key.clone(), ir::FunctionId(ir_domain.functions.len() as u32));
    ir_domain.functions.push(ir::Function { name: key, parameters, value, continuous });
}

fn declare_region(symbols: &mut DomainSymbols, region: &ast::RegionDecl, reporter: &mut Reporter<'_>) {
    let key = region.name.text.to_ascii_lowercase();
    let mut parameters = Vec::new();
    for argument in &region.parameters {
        match argument {
            ast::RegionArgument::Variables(group) => {
                let set = match &group.type_ {
                    None => TypeSet(vec![TypeId(0)]),
                    Some(t) => symbols.types.resolve(t, reporter),
                };
                parameters.extend(std::iter::repeat_n(set, group.items.len()));
            }
            ast::RegionArgument::Constant(name) => {
                match symbols.constants.get(&name.text.to_ascii_lowercase()) {
                    Some(_) => parameters.push(TypeSet(vec![TypeId(0)])),
                    None => {
                        let candidates: Vec<&str> = symbols.constants.keys().map(String::as_str).collect();
                        reporter.error(
                            CompileErrorKind::Unknown {
                                kind: NameKind::Object,
                                name: name.text.clone(),
                                suggestion: suggest(&name.text, candidates.into_iter()),
                                actually: symbols.kind_of(&name.text),
                            },
                            name.span,
                        );
                    }
                }
            }
        }
    }
    match symbols.regions.get(&key) {
        // A family may be given case by case: `(inside cabinet)` and `(inside table)`.
        Some(existing) if existing.len() == parameters.len() && !region.parameters.is_empty() => {}
        Some(_) => reporter.error(
            CompileErrorKind::Duplicate { kind: NameKind::Region, name: region.name.text.clone() },
            region.name.span,
        ),
        None => {
            symbols.regions.insert(key, parameters);
        }
    }
}

fn declare_sampler(symbols: &mut DomainSymbols, sampler: &ast::Sampler, reporter: &mut Reporter<'_>) {
    let key = sampler.name.text.to_ascii_lowercase();
    if symbols.samplers.contains_key(&key) {
        reporter.error(
            CompileErrorKind::Duplicate { kind: NameKind::Sampler, name: sampler.name.text.clone() },
            sampler.name.span,
        );
        return;
    }
    let mut scope = Scope::default();
    let inputs = scope.declare(&sampler.inputs, &symbols.types, reporter);
    let outputs = scope.declare(&sampler.outputs, &symbols.types, reporter);
    let signature = SamplerSignature {
        inputs: inputs.iter().map(|slot| scope.variables[*slot as usize].clone()).collect(),
        outputs: outputs.iter().map(|slot| scope.variables[*slot as usize].clone()).collect(),
    };
    symbols.samplers.insert(key, signature);
}

/// Checks an action's parameters, precondition, effects, samples, motion and cost.
fn check_action(action: &ast::Action, sampler_order: &[String], context: &mut Context<'_, '_>) -> ir::Action {
    context.usage.typing |= action.parameters.iter().any(|g| g.type_.is_some());
    let parameters = context.scope.declare(&action.parameters, &context.symbols.types, context.reporter);
    context.in_precondition = true;
    let precondition = match &action.precondition {
        Some(condition) => context.condition(condition),
        None => ir::Condition::True,
    };
    context.in_precondition = false;
    let mut effects = Vec::new();
    let mut costs = Vec::new();
    if let Some(effect) = &action.effect {
        context.effect(effect, &[], &ir::Condition::True, &mut effects, &mut costs);
    }
    let mut sampled = Vec::new();
    let mut samples = Vec::new();
    for binding in &action.samples {
        let (outputs, arguments) = check_sample(binding, context);
        sampled.extend(outputs.iter().copied());
        let key = binding.sampler.text.to_ascii_lowercase();
        if let Some(index) = sampler_order.iter().position(|s| *s == key) {
            samples.push(ir::SampleUse { sampler: index as u32, arguments, outputs });
        }
    }
    for slot in &parameters {
        let variable = &context.scope.variables[*slot as usize];
        if matches!(variable.type_, VariableType::Value(_)) && !sampled.contains(slot) {
            let name = variable.name.clone();
            let span = action
                .parameters
                .iter()
                .flat_map(|g| &g.items)
                .find(|v| v.text.eq_ignore_ascii_case(&name))
                .map_or(action.name.span, |v| v.span);
            context.reporter.error(CompileErrorKind::UnboundContinuousParameter { name }, span);
        }
    }
    let motion = action.motion.as_ref().map(|m| context.expect(m, Kind::Motion, "`:motion`"));
    if let Some(cost) = &action.cost {
        context.usage.action_costs = true;
        let (expression, type_) = context.expression(cost);
        if !matches!(type_, ExpressionType::Number | ExpressionType::Unknown) {
            let expression = super::formula::describe_ast(cost);
            context.reporter.error(CompileErrorKind::NotNumeric { expression }, cost.span());
        }
        super::formula::check_cost_sign(cost, context);
        costs.push(expression);
    }
    let cost = match costs.len() {
        0 => None,
        1 => costs.pop(),
        _ => Some(ir::Expression::Add(costs)),
    };
    // A domain may have tens of thousands of actions: keep no spare capacity in each.
    effects.shrink_to_fit();
    let mut variables = std::mem::take(&mut context.scope.variables);
    variables.shrink_to_fit();
    ir::Action {
        name: action.name.text.to_ascii_lowercase(),
        variables,
        parameters: parameters.len() as u32,
        precondition,
        effects,
        cost,
        samples,
        motion,
    }
}

/// Checks a `:sample` binding against its sampler; returns the slots it binds and its inputs.
fn check_sample(
    binding: &ast::SampleBinding,
    context: &mut Context<'_, '_>,
) -> (Vec<u32>, Vec<ir::Argument>) {
    let key = binding.sampler.text.to_ascii_lowercase();
    let Some(signature) = context.symbols.samplers.get(&key) else {
        let candidates: Vec<&str> = context.symbols.samplers.keys().map(String::as_str).collect();
        context.reporter.error(
            CompileErrorKind::Unknown {
                kind: NameKind::Sampler,
                name: binding.sampler.text.clone(),
                suggestion: suggest(&binding.sampler.text, candidates.into_iter()),
                actually: context.symbols.kind_of(&binding.sampler.text),
            },
            binding.sampler.span,
        );
        return (Vec::new(), Vec::new());
    };
    let signature = signature.clone();
    let mut bound = Vec::new();
    if signature.outputs.len() != binding.outputs.len() {
        context.reporter.error(
            CompileErrorKind::SampleMismatch {
                sampler: binding.sampler.text.clone(),
                detail: format!(
                    "draws {} value{}, but {} {} bound",
                    signature.outputs.len(),
                    if signature.outputs.len() == 1 { "" } else { "s" },
                    binding.outputs.len(),
                    if binding.outputs.len() == 1 { "is" } else { "are" }
                ),
            },
            binding.span,
        );
    }
    for (output, declared) in binding.outputs.iter().zip(&signature.outputs) {
        let Some(slot) = context.scope.lookup(&output.text) else {
            context.reporter.error(
                CompileErrorKind::Unknown {
                    kind: NameKind::Variable,
                    name: format!("?{}", output.text),
                    suggestion: None,
                    actually: None,
                },
                output.span,
            );
            continue;
        };
        let bound_type = &context.scope.variables[slot as usize].type_;
        if *bound_type != declared.type_ {
            let words = |t: &VariableType| match t {
                VariableType::Value(v) => format!("a `{}`", format!("{v:?}").to_ascii_lowercase()),
                VariableType::Objects(set) => {
                    format!("an object of type {}", context.symbols.types.describe(set))
                }
            };
            context.reporter.error(
                CompileErrorKind::SampleMismatch {
                    sampler: binding.sampler.text.clone(),
                    detail: format!(
                        "draws {}, but `?{}` is {}",
                        words(&declared.type_),
                        output.text,
                        words(bound_type)
                    ),
                },
                output.span,
            );
        }
        bound.push(slot);
    }
    if signature.inputs.len() != binding.arguments.len() {
        context.reporter.error(
            CompileErrorKind::Arity {
                kind: NameKind::Sampler,
                name: binding.sampler.text.clone(),
                expected: signature.inputs.len(),
                found: binding.arguments.len(),
            },
            binding.span,
        );
        return (bound, Vec::new());
    }
    let mut arguments = Vec::new();
    for (argument, input) in binding.arguments.iter().zip(&signature.inputs) {
        let expected = match &input.type_ {
            VariableType::Objects(set) => set.clone(),
            VariableType::Value(_) => TypeSet(vec![TypeId(0)]),
        };
        arguments.push(context.argument(argument, &expected, &binding.sampler.text));
    }
    (bound, arguments)
}

/// The domain's samplers in declaration order, each name once: the indices of
/// [`ir::SampleUse::sampler`].
fn sampler_order(domain: &ast::Domain) -> Vec<String> {
    let mut order: Vec<String> = Vec::new();
    for section in &domain.sections {
        if let DomainSection::Sampler(sampler) = section {
            let name = sampler.name.text.to_ascii_lowercase();
            if !order.contains(&name) {
                order.push(name);
            }
        }
    }
    order
}

/// A `(:shape …)` declaration: its target (a type, else a constant) and its shape.
fn check_shape(
    shape: &ast::ShapeDecl,
    symbols: &DomainSymbols,
    reporter: &mut Reporter<'_>,
) -> Option<ir::ShapeDef> {
    let key = shape.target.text.to_ascii_lowercase();
    let target = if let Some(type_) = symbols.types.lookup(&key) {
        ir::ShapeTarget::Type(type_)
    } else if let Some(&object) = symbols.constants.get(&key) {
        ir::ShapeTarget::Object(object)
    } else {
        let candidates: Vec<&str> =
            symbols.types.names().chain(symbols.constants.keys().map(String::as_str)).collect();
        reporter.error(
            CompileErrorKind::Unknown {
                kind: NameKind::Type,
                name: shape.target.text.clone(),
                suggestion: suggest(&shape.target.text, candidates.into_iter()),
                actually: symbols.kind_of(&shape.target.text),
            },
            shape.target.span,
        );
        return None;
    };
    Some(ir::ShapeDef { target, shape: shape_spec(&shape.shape) })
}

/// The IR of a shape literal (the parser has checked its arity).
fn shape_spec(shape: &ast::Shape) -> ir::ShapeSpec {
    let numbers = |ns: &[ast::Number]| ns.iter().map(|n| n.value).collect::<Vec<f64>>();
    match shape {
        ast::Shape::Disk(r, _) => ir::ShapeSpec::Disk(r.value),
        ast::Shape::Box(sizes, _) => ir::ShapeSpec::Box(numbers(sizes)),
        ast::Shape::Cylinder(r, h, _) => ir::ShapeSpec::Cylinder(r.value, h.value),
        ast::Shape::Capsule(r, h, _) => ir::ShapeSpec::Capsule(r.value, h.value),
        ast::Shape::Hull(points, _) => ir::ShapeSpec::Hull(points.iter().map(|p| numbers(p)).collect()),
        ast::Shape::Compound(parts, _) => ir::ShapeSpec::Compound(
            parts.iter().map(|(pose, part)| (numbers(&pose.values), shape_spec(part))).collect(),
        ),
        ast::Shape::Link(robot, link, _) => {
            ir::ShapeSpec::Link(robot.text.to_ascii_lowercase(), link.text.clone())
        }
    }
}

/// The IR of a region body; a call is checked as an expression.
fn region_spec(body: &ast::RegionBody, context: &mut Context<'_, '_>) -> ir::RegionSpec {
    let values = |ns: &[ast::Number]| ns.iter().map(|n| n.value).collect::<Vec<f64>>();
    match body {
        ast::RegionBody::Rect(ns, _) => {
            let v = values(ns);
            ir::RegionSpec::Rect([v[0], v[1], v[2], v[3]])
        }
        ast::RegionBody::Box(ns, _) => {
            let v = values(ns);
            ir::RegionSpec::Box([v[0], v[1], v[2], v[3], v[4], v[5]])
        }
        ast::RegionBody::Call(call) => {
            ir::RegionSpec::Call(context.expression(&ast::Expression::Call(Box::new(call.clone()))).0)
        }
    }
}

/// Checks a derived predicate's rule.
fn check_axiom(derived: &ast::Derived, context: &mut Context<'_, '_>) -> Option<ir::Axiom> {
    let id = *context.symbols.predicates.get(&derived.head.name.text.to_ascii_lowercase())?;
    let declared = context.predicates[id.0 as usize].parameters.clone();
    let slots = context.scope.declare(&derived.head.parameters, &context.symbols.types, context.reporter);
    if slots.len() != declared.len() {
        context.reporter.error(
            CompileErrorKind::Arity {
                kind: NameKind::Predicate,
                name: derived.head.name.text.clone(),
                expected: declared.len(),
                found: slots.len(),
            },
            derived.head.span,
        );
    }
    context.in_precondition = true;
    let body = context.condition(&derived.condition);
    context.in_precondition = false;
    Some(ir::Axiom {
        predicate: id,
        variables: std::mem::take(&mut context.scope.variables),
        parameters: slots.len() as u32,
        body,
    })
}
