//! Checking a domain: its vocabulary first (`vocabulary.rs`), then each section against it, one
//! `check_*` per kind of section (actions, shapes, the workspace, regions, axioms, tests,
//! samplers).

use atamp_lang::ast::{self, DomainSection};
use atamp_lang::fold;

use super::formula::{Context, ExpressionType};
use super::reporter::{suggest, Reporter};
use super::requirements::{check_requirements, Usage};
use super::scope::Scope;
use super::symbols::DomainSymbols;
use super::types::TypeTable;
use super::vocabulary::declare_vocabulary;
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{self, TypeId, TypeSet, ValueType, VariableType};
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
    let types = type_table(domain, reporter);
    usage.typing |= types.types.len() > 1;
    let mut symbols = DomainSymbols { types, ..DomainSymbols::default() };
    let mut ir_domain = empty_ir_domain(domain.name.key().to_string());
    declare_vocabulary(domain, &mut symbols, &mut ir_domain, reporter);
    let n_actions = domain.sections.iter().filter(|s| matches!(s, DomainSection::Action(_))).count();
    ir_domain.actions.reserve_exact(n_actions);
    let sampler_order = sampler_order(domain);

    let imports = check_imports(domain, imported.is_some(), reporter);
    let no_builtins = BTreeMap::new();
    let local_builtins = imported.unwrap_or(&no_builtins);
    let object_types: Vec<TypeId> = ir_domain.constants.iter().map(|c| c.type_).collect();
    let constants = symbols.constants.clone();
    let mut out = SectionOutputs {
        actions: &mut ir_domain.actions,
        shapes: &mut ir_domain.shapes,
        workspace: &mut ir_domain.workspace,
        regions: &mut ir_domain.regions,
        axioms: &mut ir_domain.axioms,
        tests: &mut ir_domain.tests,
        observations: &mut ir_domain.observations,
        samplers: &mut ir_domain.samplers,
    };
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
        check_section(section, &sampler_order, &mut context, &mut out);
    }
    ir_domain.requirements = check_requirements(&domain.sections, &usage, reporter);
    ir_domain.types = symbols.types.types.clone();
    (ir_domain, symbols)
}

/// The type hierarchy of every `:types` section of a domain.
fn type_table(domain: &ast::Domain, reporter: &mut Reporter<'_>) -> TypeTable {
    let type_sections: Vec<&ast::TypedNames> = domain
        .sections
        .iter()
        .filter_map(|s| match s {
            DomainSection::Types(t, _) => Some(t),
            _ => None,
        })
        .collect();
    TypeTable::build(&type_sections, reporter)
}

/// A domain's IR before anything is declared in it.
fn empty_ir_domain(name: String) -> ir::Domain {
    ir::Domain {
        name,
        requirements: Vec::new(),
        types: Vec::new(),
        constants: Vec::new(),
        predicates: Vec::new(),
        functions: Vec::new(),
        actions: Vec::new(),
        axioms: Vec::new(),
        observations: Vec::new(),
        robots: Vec::new(),
        shapes: Vec::new(),
        workspace: None,
        regions: Vec::new(),
        tests: Vec::new(),
        samplers: Vec::new(),
    }
}

/// The parts of a domain's IR that checking its sections adds to, borrowed apart from the
/// vocabulary (predicates, functions) that the checking context reads meanwhile.
struct SectionOutputs<'d> {
    actions: &'d mut Vec<ir::Action>,
    shapes: &'d mut Vec<ir::ShapeDef>,
    workspace: &'d mut Option<ir::RegionSpec>,
    regions: &'d mut Vec<ir::RegionDef>,
    axioms: &'d mut Vec<ir::Axiom>,
    tests: &'d mut Vec<ir::TestDef>,
    observations: &'d mut Vec<ir::TestDef>,
    samplers: &'d mut Vec<ir::SamplerDef>,
}

/// Checks one section against the domain's vocabulary, adding what it defines to `out`.
fn check_section(
    section: &DomainSection,
    sampler_order: &[String],
    context: &mut Context<'_, '_>,
    out: &mut SectionOutputs<'_>,
) {
    match section {
        DomainSection::Action(action) => out.actions.push(check_action(action, sampler_order, context)),
        DomainSection::Shape(shape) => {
            out.shapes.extend(check_shape(shape, context.symbols, context.reporter))
        }
        DomainSection::Workspace(body, _) => {
            check_extent(body, "the workspace".to_string(), context.reporter);
            *out.workspace = Some(region_spec(body, context));
        }
        DomainSection::Region(region) => check_region(region, context, out.regions),
        DomainSection::Derived(derived) => {
            context.usage.derived = true;
            out.axioms.extend(check_axiom(derived, context));
        }
        DomainSection::Test(test) => check_test(test, context, out.tests),
        DomainSection::Observe(observation) => check_observation(observation, context, out.observations),
        DomainSection::Sampler(sampler) => check_sampler(sampler, context, out.samplers),
        _ => {}
    }
}

/// `(:region …)`: its parameters in scope, its body; each case of a name is kept once (a plain
/// region, or a family's case for its constants), and a case given twice is an error.
fn check_region(region: &ast::RegionDecl, context: &mut Context<'_, '_>, regions: &mut Vec<ir::RegionDef>) {
    let mut arguments = Vec::new();
    for argument in &region.parameters {
        match argument {
            ast::RegionArgument::Variables(group) => {
                context.scope.declare(&vec![group.clone()], &context.symbols.types, context.reporter);
                arguments.extend(std::iter::repeat_n(None, group.items.len()));
            }
            ast::RegionArgument::Constant(constant) => arguments.push(Some(constant.key().to_string())),
        }
    }
    check_extent(&region.body, format!("region `{}`", region.name.text), context.reporter);
    let body = region_spec(&region.body, context);
    let name = region.name.key().to_string();
    let same_case = |r: &&ir::RegionDef| r.name == name && r.arguments == arguments;
    match regions.iter().find(same_case) {
        // A plain region given twice is the vocabulary's duplicate; a family's case is not.
        Some(_) if !arguments.is_empty() => context.reporter.error(
            CompileErrorKind::Duplicate { kind: NameKind::Region, name: ir::region_case(&name, &arguments) },
            region.span,
        ),
        Some(_) => {}
        None => regions.push(ir::RegionDef { name, parameters: arguments.len() as u32, arguments, body }),
    }
}

/// `(:test …)`: its body must be a boolean expression; the first test of a predicate is kept.
fn check_test(test: &ast::TestDecl, context: &mut Context<'_, '_>, tests: &mut Vec<ir::TestDef>) {
    context.scope.declare(&test.head.parameters, &context.symbols.types, context.reporter);
    let body = context.expect(&test.body, Kind::Bool, "a test");
    if let Some(&predicate) = context.symbols.predicates.get(test.head.name.key()) {
        if !tests.iter().any(|t| t.predicate == predicate) {
            let variables = std::mem::take(&mut context.scope.variables);
            tests.push(ir::TestDef { predicate, variables, body });
        }
    }
}

/// `(:observe (PREDICATE ?x - TYPE …) EXPRESSION)`: the predicate is a declared fluent of that
/// arity, observed once; the body is boolean over the head's variables.
fn check_observation(
    observation: &ast::TestDecl,
    context: &mut Context<'_, '_>,
    observations: &mut Vec<ir::TestDef>,
) {
    context.scope.declare(&observation.head.parameters, &context.symbols.types, context.reporter);
    let body = context.expect(&observation.body, Kind::Bool, "an observation");
    let variables = std::mem::take(&mut context.scope.variables);
    let name = &observation.head.name;
    let Some(&predicate) = context.symbols.predicates.get(name.key()) else {
        let candidates = context.predicates.iter().map(|p| p.name.as_str());
        let suggestion = suggest(&name.text, candidates);
        context.reporter.error(
            CompileErrorKind::Unknown {
                kind: NameKind::Predicate,
                name: name.text.clone(),
                suggestion,
                actually: None,
            },
            name.span,
        );
        return;
    };
    let declared = &context.predicates[predicate.0 as usize];
    if declared.kind != ir::PredicateKind::Fluent {
        context.reporter.error(CompileErrorKind::ObservedNotFluent { name: name.text.clone() }, name.span);
        return;
    }
    if declared.parameters.len() != variables.len() {
        let (expected, found) = (declared.parameters.len(), variables.len());
        let kind =
            CompileErrorKind::Arity { kind: NameKind::Predicate, name: name.text.clone(), expected, found };
        context.reporter.error(kind, name.span);
        return;
    }
    if observations.iter().any(|o| o.predicate == predicate) {
        context.reporter.error(CompileErrorKind::ObservedTwice { name: name.text.clone() }, name.span);
        return;
    }
    observations.push(ir::TestDef { predicate, variables, body });
}

/// `(:sampler …)`: inputs and outputs in scope, the draw and the certificate; the first sampler
/// of a name is kept.
fn check_sampler(sampler: &ast::Sampler, context: &mut Context<'_, '_>, samplers: &mut Vec<ir::SamplerDef>) {
    let inputs = context.scope.declare(&sampler.inputs, &context.symbols.types, context.reporter);
    let outputs = context.scope.declare(&sampler.outputs, &context.symbols.types, context.reporter);
    let draw = sampler.draw.as_ref().map(|draw| check_draw(draw, &outputs, context));
    let certifies = sampler.certifies.as_ref().map(|c| context.expect(c, Kind::Bool, "`:certifies`"));
    let name = sampler.name.key().to_string();
    if !samplers.iter().any(|s| s.name == name) {
        samplers.push(ir::SamplerDef {
            name,
            variables: std::mem::take(&mut context.scope.variables),
            inputs: inputs.len() as u32,
            draw,
            certifies,
        });
    }
}

/// A sampler's `:draw`: a sampler of one continuous output draws a value of that type.
fn check_draw(draw: &ast::Expression, outputs: &[u32], context: &mut Context<'_, '_>) -> ir::Expression {
    let kind = match outputs {
        [slot] => match &context.scope.variables[*slot as usize].type_ {
            VariableType::Value(ValueType::Pose2) => Some(Kind::Pose2),
            VariableType::Value(ValueType::Pose3) => Some(Kind::Pose3),
            VariableType::Value(ValueType::Conf) => Some(Kind::Conf),
            VariableType::Value(ValueType::Number) => Some(Kind::Real),
            _ => None,
        },
        _ => None,
    };
    match kind {
        Some(kind) => context.expect(draw, kind, "`:draw`"),
        None => context.expression(draw).0,
    }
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
                imports.push(name.key().to_string());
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
        let key = binding.sampler.key();
        if let Some(index) = sampler_order.iter().position(|s| s == key) {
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
                .find(|v| v.key() == name)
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
        name: action.name.key().to_string(),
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
    let Some(signature) = context.symbols.samplers.get(binding.sampler.key()) else {
        let candidates: Vec<&str> = context.symbols.samplers.keys().map(String::as_str).collect();
        context.reporter.error(
            CompileErrorKind::Unknown {
                kind: NameKind::Sampler,
                name: binding.sampler.text.clone(),
                suggestion: suggest(&binding.sampler.text, candidates.into_iter()),
                actually: context.symbols.kind_of(binding.sampler.key()),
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
        let Some(slot) = context.scope.lookup(output.key()) else {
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
                VariableType::Value(v) => format!("a `{}`", fold(&format!("{v:?}"))),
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
            let name = sampler.name.key().to_string();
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
    let key = shape.target.key();
    let target = if let Some(type_) = symbols.types.lookup(key) {
        ir::ShapeTarget::Type(type_)
    } else if let Some(&object) = symbols.constants.get(key) {
        ir::ShapeTarget::Object(object)
    } else {
        let candidates: Vec<&str> =
            symbols.types.names().chain(symbols.constants.keys().map(String::as_str)).collect();
        reporter.error(
            CompileErrorKind::Unknown {
                kind: NameKind::Type,
                name: shape.target.text.clone(),
                suggestion: suggest(&shape.target.text, candidates.into_iter()),
                actually: symbols.kind_of(shape.target.key()),
            },
            shape.target.span,
        );
        return None;
    };
    check_sizes(&shape.shape, reporter);
    Some(ir::ShapeDef { target, shape: shape_spec(&shape.shape) })
}

/// Reports every size of a shape literal that is zero or negative (a compound's parts too): a
/// body of no extent cannot be checked for collisions.
fn check_sizes(shape: &ast::Shape, reporter: &mut Reporter<'_>) {
    let mut positive = |what: &'static str, n: &ast::Number| {
        if n.value <= 0.0 || n.value.is_nan() {
            reporter.error(CompileErrorKind::NonPositiveSize { what, size: n.text.clone() }, n.span);
        }
    };
    match shape {
        ast::Shape::Disk(r, _) => positive("a disk's radius", r),
        ast::Shape::Box(sizes, _) => sizes.iter().for_each(|s| positive("a box's side", s)),
        ast::Shape::Cylinder(r, h, _) => {
            positive("a cylinder's radius", r);
            positive("a cylinder's height", h);
        }
        ast::Shape::Capsule(r, h, _) => {
            positive("a capsule's radius", r);
            positive("a capsule's height", h);
        }
        ast::Shape::Compound(parts, _) => parts.iter().for_each(|(_, part)| check_sizes(part, reporter)),
        ast::Shape::Hull(..) | ast::Shape::Link(..) => {}
    }
}

/// Reports a literal rectangle or box whose corners are swapped or equal on an axis.
fn check_extent(body: &ast::RegionBody, region: String, reporter: &mut Reporter<'_>) {
    let (numbers, span, axes): (&[ast::Number], _, usize) = match body {
        ast::RegionBody::Rect(ns, span) => (ns, *span, 2),
        ast::RegionBody::Box(ns, span) => (ns, *span, 3),
        ast::RegionBody::Union(parts, _) => {
            for part in parts {
                check_extent(part, region.clone(), reporter);
            }
            return;
        }
        ast::RegionBody::Call(_) => return,
    };
    // Not `min < max` on some axis, NaN included.
    let empty = (0..axes).any(|axis| {
        numbers[axis].value.partial_cmp(&numbers[axis + axes].value) != Some(std::cmp::Ordering::Less)
    });
    if empty {
        reporter.error(CompileErrorKind::EmptyRegion { region }, span);
    }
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
        ast::Shape::Link(robot, link, _) => ir::ShapeSpec::Link(robot.key().to_string(), link.text.clone()),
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
        ast::RegionBody::Union(parts, _) => {
            ir::RegionSpec::Union(parts.iter().map(|part| region_spec(part, context)).collect())
        }
        ast::RegionBody::Call(call) => {
            ir::RegionSpec::Call(context.expression(&ast::Expression::Call(Box::new(call.clone()))).0)
        }
    }
}

/// Checks a derived predicate's rule.
fn check_axiom(derived: &ast::Derived, context: &mut Context<'_, '_>) -> Option<ir::Axiom> {
    let id = *context.symbols.predicates.get(derived.head.name.key())?;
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
