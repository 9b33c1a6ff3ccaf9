//! A domain's vocabulary: constants and robots first, then predicates, tests, functions, state
//! variables, regions, samplers and action names, then derived predicates, so that sections may
//! refer to each other in any order.

use atamp_lang::ast::{self, DomainSection};

use super::reporter::{suggest, Reporter};
use super::scope::Scope;
use super::symbols::{DomainSymbols, SamplerSignature};
use super::types::{value_type, TypeTable};
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{self, ObjectId, PredicateKind, TypeId, TypeSet, ValueType};

/// Declares every name of the domain, in an order that lets sections refer to each other.
pub(super) fn declare_vocabulary(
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
            DomainSection::Robot(robot) => declare_robot(symbols, ir_domain, robot, reporter),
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
                let key = action.name.key().to_string();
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
            match symbols.predicates.get(derived.head.name.key()) {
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

/// `(:robot NAME …)`: a constant of the domain's `robot` type (of `object` in a domain that
/// declares none), and the robot's definition. Its URDF path is located later, by
/// [`crate::robots::locate_urdfs`], which has the source provider.
fn declare_robot(
    symbols: &mut DomainSymbols,
    ir_domain: &mut ir::Domain,
    robot: &ast::Robot,
    reporter: &mut Reporter<'_>,
) {
    let type_ = symbols.types.lookup(crate::ir::ROBOT_TYPE).unwrap_or(TypeId(0));
    let before = ir_domain.constants.len();
    declare_object(symbols, ir_domain, &robot.name, type_, reporter);
    if ir_domain.constants.len() == before {
        return;
    }
    let base = robot.base.as_ref().and_then(|name| match value_type(name.key()) {
        Some(ValueType::Pose2) => Some(ValueType::Pose2),
        _ => {
            reporter.error(CompileErrorKind::RobotBase { written: name.text.clone() }, name.span);
            None
        }
    });
    ir_domain.robots.push(ir::RobotDef {
        object: ObjectId(before as u32),
        urdf: robot.urdf.as_ref().map(|literal| literal.value.clone()),
        base,
        arm: robot.arm.as_ref().map(|(from, to)| (from.text.clone(), to.text.clone())),
        carry: robot.carry.as_ref().map(|values| values.iter().map(|v| v.value).collect()),
    });
}

/// Declares an object, or reports that the name is taken.
pub fn declare_object(
    symbols: &mut DomainSymbols,
    ir_domain: &mut ir::Domain,
    name: &ast::Name,
    type_: TypeId,
    reporter: &mut Reporter<'_>,
) {
    let key = name.key().to_string();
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
    let key = skeleton.name.key().to_string();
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
    if let Some(value) = value_type(name.key()) {
        return value;
    }
    match types.lookup(name.key()) {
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
    let key = skeleton.name.key().to_string();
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
    let key = region.name.key().to_string();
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
            ast::RegionArgument::Constant(name) => match symbols.constants.get(name.key()) {
                Some(_) => parameters.push(TypeSet(vec![TypeId(0)])),
                None => {
                    let candidates: Vec<&str> = symbols.constants.keys().map(String::as_str).collect();
                    reporter.error(
                        CompileErrorKind::Unknown {
                            kind: NameKind::Object,
                            name: name.text.clone(),
                            suggestion: suggest(&name.text, candidates.into_iter()),
                            actually: symbols.kind_of(name.key()),
                        },
                        name.span,
                    );
                }
            },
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
    let key = sampler.name.key().to_string();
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
