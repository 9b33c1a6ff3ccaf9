//! Replaying a plan on the lifted domain: no ground task, no grounding code. Each step binds
//! its action schema's parameters to the named objects (type-checked), the precondition is
//! evaluated with quantifiers enumerated over the problem's objects, effects (universal and
//! conditional) are collected in the state before the step and applied deletes first, derived
//! predicates are recomputed as the least fixpoint of their rules, numeric fluents are updated,
//! and the cost is the action's cost expression evaluated before each step. A second opinion on
//! the grounder as much as on the search.

use std::collections::{HashMap, HashSet};

use atamp_compiler::ir::{
    Action, Argument, Assignment, Change, Comparison, Condition, Domain, Expression, FunctionId, GroundAtom,
    ObjectId, PredicateKind, Problem, TypeId, Value, VariableType,
};

use crate::plan_file::PlanStep;
use crate::replay::{Invalid, Valid};

/// The state of a lifted replay: true atoms (fluents, tests and derived) and numeric values.
struct World<'a> {
    domain: &'a Domain,
    atoms: HashSet<GroundAtom>,
    numbers: HashMap<(FunctionId, Vec<ObjectId>), f64>,
    /// For each type, the objects of it or of a subtype.
    objects_of: Vec<Vec<ObjectId>>,
}

/// Whether `type_` is `ancestor` or lies below it.
fn is_subtype(domain: &Domain, type_: TypeId, ancestor: TypeId, depth: usize) -> bool {
    if type_ == ancestor {
        return true;
    }
    depth < domain.types.len()
        && domain.types[type_.0 as usize].parents.iter().any(|p| is_subtype(domain, *p, ancestor, depth + 1))
}

impl<'a> World<'a> {
    fn new(domain: &'a Domain, problem: &'a Problem) -> World<'a> {
        let objects_of = (0..domain.types.len())
            .map(|t| {
                (0..problem.objects.len() as u32)
                    .map(ObjectId)
                    .filter(|o| is_subtype(domain, problem.objects[o.0 as usize].type_, TypeId(t as u32), 0))
                    .collect()
            })
            .collect();
        let numbers = problem
            .values
            .iter()
            .filter_map(|v| match v.value {
                Value::Number(n) => Some(((v.function, v.arguments.clone()), n)),
                _ => None,
            })
            .collect();
        let mut world = World { domain, atoms: problem.init.iter().cloned().collect(), numbers, objects_of };
        world.derive();
        world
    }

    /// The objects a variable of `variables[slot]` ranges over.
    fn range(&self, variables: &[atamp_compiler::ir::Variable], slot: u32) -> Vec<ObjectId> {
        let Some(VariableType::Objects(types)) = variables.get(slot as usize).map(|v| &v.type_) else {
            return Vec::new();
        };
        let mut objects: Vec<ObjectId> =
            types.0.iter().flat_map(|t| self.objects_of[t.0 as usize].iter().copied()).collect();
        objects.sort_unstable();
        objects.dedup();
        objects
    }

    fn resolve(argument: &Argument, env: &[Option<ObjectId>]) -> Option<ObjectId> {
        match argument {
            Argument::Object(object) => Some(*object),
            Argument::Variable(slot) => env.get(*slot as usize).copied().flatten(),
        }
    }

    fn atom(
        predicate: atamp_compiler::ir::PredicateId,
        arguments: &[Argument],
        env: &[Option<ObjectId>],
    ) -> Option<GroundAtom> {
        let arguments = arguments.iter().map(|a| World::resolve(a, env)).collect::<Option<Vec<_>>>()?;
        Some(GroundAtom { predicate, arguments })
    }

    fn number(&self, expression: &Expression, env: &[Option<ObjectId>]) -> Option<f64> {
        Some(match expression {
            Expression::Number(n) => *n,
            Expression::Function(function, arguments) => {
                let arguments =
                    arguments.iter().map(|a| World::resolve(a, env)).collect::<Option<Vec<_>>>()?;
                *self.numbers.get(&(*function, arguments))?
            }
            Expression::Add(parts) => parts.iter().map(|p| self.number(p, env)).sum::<Option<f64>>()?,
            Expression::Multiply(parts) => {
                parts.iter().map(|p| self.number(p, env)).product::<Option<f64>>()?
            }
            Expression::Subtract(parts) => match parts.as_slice() {
                [only] => -self.number(only, env)?,
                [first, rest @ ..] => {
                    self.number(first, env)?
                        - rest.iter().map(|p| self.number(p, env)).sum::<Option<f64>>()?
                }
                [] => 0.0,
            },
            Expression::Divide(parts) => match parts.as_slice() {
                [a, b] => self.number(a, env)? / self.number(b, env)?,
                _ => return None,
            },
            Expression::Argument(_) | Expression::Call(..) => return None,
        })
    }

    /// Whether `condition` holds with variables bound by `env`; quantified slots of
    /// `variables` are enumerated.
    fn holds(
        &self,
        condition: &Condition,
        variables: &[atamp_compiler::ir::Variable],
        env: &mut Vec<Option<ObjectId>>,
    ) -> bool {
        match condition {
            Condition::True => true,
            Condition::And(parts) => parts.iter().all(|p| self.holds(p, variables, env)),
            Condition::Or(parts) => parts.iter().any(|p| self.holds(p, variables, env)),
            Condition::Not(inner) => !self.holds(inner, variables, env),
            Condition::Imply(premise, conclusion) => {
                !self.holds(premise, variables, env) || self.holds(conclusion, variables, env)
            }
            Condition::Exists(slots, body) => {
                self.some_binding(slots, variables, env, &mut |w, env| w.holds(body, variables, env))
            }
            Condition::Forall(slots, body) => {
                !self.some_binding(slots, variables, env, &mut |w, env| !w.holds(body, variables, env))
            }
            Condition::Atom(atom) => {
                World::atom(atom.predicate, &atom.arguments, env).is_some_and(|a| self.atoms.contains(&a))
            }
            Condition::Equal(a, b) => {
                World::resolve(a, env).is_some() && World::resolve(a, env) == World::resolve(b, env)
            }
            Condition::Compare(comparison, left, right) => {
                let (Some(l), Some(r)) = (self.number(left, env), self.number(right, env)) else {
                    return false;
                };
                match comparison {
                    Comparison::Equal => l == r,
                    Comparison::Less => l < r,
                    Comparison::LessEqual => l <= r,
                    Comparison::Greater => l > r,
                    Comparison::GreaterEqual => l >= r,
                }
            }
            // Task-distribution goals only; a problem's goal never has one.
            Condition::MemberOf(..) => true,
        }
    }

    /// Whether some binding of `slots` (over their types' objects) makes `test` true.
    fn some_binding(
        &self,
        slots: &[u32],
        variables: &[atamp_compiler::ir::Variable],
        env: &mut Vec<Option<ObjectId>>,
        test: &mut dyn FnMut(&World<'a>, &mut Vec<Option<ObjectId>>) -> bool,
    ) -> bool {
        let Some((&slot, rest)) = slots.split_first() else { return test(self, env) };
        if env.len() <= slot as usize {
            env.resize(slot as usize + 1, None);
        }
        for object in self.range(variables, slot) {
            env[slot as usize] = Some(object);
            if self.some_binding(rest, variables, env, test) {
                env[slot as usize] = None;
                return true;
            }
        }
        env[slot as usize] = None;
        false
    }

    /// Recomputes derived atoms: all dropped, then rules applied until nothing changes.
    fn derive(&mut self) {
        let domain = self.domain;
        if domain.axioms.is_empty() {
            return;
        }
        self.atoms.retain(|a| domain.predicates[a.predicate.0 as usize].kind != PredicateKind::Derived);
        loop {
            let mut new = Vec::new();
            for axiom in &domain.axioms {
                let head: Vec<u32> = (0..axiom.parameters).collect();
                let mut env = vec![None; axiom.variables.len()];
                let mut found = Vec::new();
                self.each_binding(&head, &axiom.variables, &mut env, &mut |w, env| {
                    let atom = GroundAtom {
                        predicate: axiom.predicate,
                        arguments: env[..axiom.parameters as usize].iter().flatten().copied().collect(),
                    };
                    if !w.atoms.contains(&atom) && w.holds(&axiom.body, &axiom.variables, env) {
                        found.push(atom);
                    }
                });
                new.extend(found);
            }
            if new.is_empty() {
                return;
            }
            self.atoms.extend(new);
        }
    }

    /// Calls `visit` with every binding of `slots`.
    fn each_binding(
        &self,
        slots: &[u32],
        variables: &[atamp_compiler::ir::Variable],
        env: &mut Vec<Option<ObjectId>>,
        visit: &mut dyn FnMut(&World<'a>, &mut Vec<Option<ObjectId>>),
    ) {
        self.some_binding(slots, variables, env, &mut |w, env| {
            visit(w, env);
            false
        });
    }

    /// Applies `action` bound by `env`; effects are read in the state before it.
    fn apply(&mut self, action: &Action, env: &mut Vec<Option<ObjectId>>) {
        let mut adds = Vec::new();
        let mut deletes = Vec::new();
        let mut assignments = Vec::new();
        for effect in &action.effects {
            self.each_binding(&effect.forall, &action.variables, env, &mut |w, env| {
                if !w.holds(&effect.condition, &action.variables, env) {
                    return;
                }
                match &effect.change {
                    Change::Add(atom) => adds.extend(World::atom(atom.predicate, &atom.arguments, env)),
                    Change::Delete(atom) => deletes.extend(World::atom(atom.predicate, &atom.arguments, env)),
                    Change::Assign { operator, function, arguments, value } => {
                        let arguments =
                            arguments.iter().map(|a| World::resolve(a, env)).collect::<Option<Vec<_>>>();
                        if let (Some(arguments), Some(amount)) = (arguments, w.number(value, env)) {
                            let old = w.numbers.get(&(*function, arguments.clone())).copied().unwrap_or(0.0);
                            let new = match operator {
                                Assignment::Assign => amount,
                                Assignment::Increase => old + amount,
                                Assignment::Decrease => old - amount,
                                Assignment::ScaleUp => old * amount,
                                Assignment::ScaleDown => old / amount,
                            };
                            assignments.push(((*function, arguments), new));
                        }
                    }
                }
            });
        }
        for atom in deletes {
            self.atoms.remove(&atom);
        }
        self.atoms.extend(adds);
        self.numbers.extend(assignments);
        self.derive();
    }
}

/// Whether a cost recomputed by the lifted replay equals `expected`: the lifted replay evaluates
/// cost expressions itself, so sums may differ in the last bits from the ground task's.
pub fn costs_agree(lifted: f64, expected: f64) -> bool {
    (lifted - expected).abs() <= 1e-9 * expected.abs().max(1.0)
}

/// Replays `steps` on `domain` and `problem` without grounding.
pub fn validate_lifted(domain: &Domain, problem: &Problem, steps: &[PlanStep]) -> Result<Valid, Invalid> {
    let mut world = World::new(domain, problem);
    let object_index: HashMap<&str, ObjectId> =
        problem.objects.iter().enumerate().map(|(i, o)| (o.name.as_str(), ObjectId(i as u32))).collect();
    let uses_costs = domain.actions.iter().any(|a| a.cost.is_some());
    let mut cost = 0.0;
    for (index, step) in steps.iter().enumerate() {
        let unknown = || Invalid::UnknownStep { step: step.clone() };
        let action = domain.actions.iter().find(|a| a.name == step.action).ok_or_else(unknown)?;
        let discrete: Vec<u32> = (0..action.parameters)
            .filter(|&slot| matches!(action.variables[slot as usize].type_, VariableType::Objects(_)))
            .collect();
        if discrete.len() != action.parameters as usize {
            return Err(Invalid::Continuous { step: step.clone() });
        }
        if step.arguments.len() != discrete.len() {
            return Err(unknown());
        }
        let mut env = vec![None; action.variables.len()];
        for (slot, name) in discrete.iter().zip(&step.arguments) {
            let object = *object_index.get(name.as_str()).ok_or_else(unknown)?;
            if !world.range(&action.variables, *slot).contains(&object) {
                return Err(unknown());
            }
            env[*slot as usize] = Some(object);
        }
        if !world.holds(&action.precondition, &action.variables, &mut env) {
            return Err(Invalid::PreconditionFails {
                step: step.clone(),
                index: index + 1,
                unmet: Vec::new(),
            });
        }
        cost += match &action.cost {
            Some(expression) => {
                world.number(expression, &env).ok_or_else(|| Invalid::Continuous { step: step.clone() })?
            }
            None if uses_costs => 0.0,
            None => 1.0,
        };
        world.apply(action, &mut env);
    }
    let mut env = vec![None; problem.goal_variables.len()];
    if !world.holds(&problem.goal, &problem.goal_variables, &mut env) {
        return Err(Invalid::GoalNotReached);
    }
    Ok(Valid { cost, steps: steps.len() })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_plan;

    /// A domain with types, a universal conditional effect, a derived predicate, `exists`,
    /// `imply`, equality and costs from a static function.
    const DOMAIN: &str = "(define (domain lights)
      (:requirements :typing :conditional-effects :derived-predicates :action-costs)
      (:types room switch - object)
      (:predicates (at ?r - room) (door ?a ?b - room) (on ?s - switch) (in ?s - switch ?r - room)
                   (bright ?r - room) (visited ?r - room))
      (:functions (distance ?a ?b - room) (total-cost))
      (:derived (bright ?r - room) (exists (?s - switch) (and (in ?s ?r) (on ?s))))
      (:action walk :parameters (?a ?b - room)
        :precondition (and (at ?a) (door ?a ?b) (not (= ?a ?b)) (imply (visited ?b) (bright ?b)))
        :effect (and (not (at ?a)) (at ?b) (visited ?b) (increase (total-cost) (distance ?a ?b))))
      (:action flip :parameters (?r - room)
        :precondition (at ?r)
        :effect (and (forall (?s - switch) (when (in ?s ?r) (on ?s))) (increase (total-cost) 1))))";

    const PROBLEM: &str = "(define (problem p) (:domain lights)
      (:objects hall kitchen - room s1 s2 - switch)
      (:init (at hall) (door hall kitchen) (door kitchen hall) (in s1 kitchen) (in s2 hall)
             (= (distance hall kitchen) 3) (= (distance kitchen hall) 3) (= (total-cost) 0))
      (:goal (and (bright kitchen) (at hall) (forall (?r - room) (imply (visited ?r) (bright ?r)))))
      (:metric minimize (total-cost)))";

    fn program() -> atamp_compiler::ir::Program {
        let mut sources = atamp_compiler::MemorySources::new();
        let roots = [sources.add("d.pddl", DOMAIN), sources.add("p.pddl", PROBLEM)];
        let compiled = atamp_compiler::compile(&roots, &mut sources);
        assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
        compiled.program
    }

    fn both(plan: &str) -> (Result<Valid, Invalid>, Result<Valid, Invalid>) {
        let program = program();
        let (domain, problem) = (&program.domains[0], &program.problems[0]);
        let steps = parse_plan(plan).unwrap();
        let task = atamp_compiler::ground::ground(domain, problem);
        (crate::validate(&task, &steps), validate_lifted(domain, problem, &steps))
    }

    #[test]
    fn a_valid_plan_validates_lifted_with_the_ground_cost() {
        let (ground, lifted) =
            both("(walk hall kitchen)\n(flip kitchen)\n(walk kitchen hall)\n(flip hall)\n");
        assert_eq!(lifted, Ok(Valid { cost: 8.0, steps: 4 }));
        assert_eq!(ground, lifted);
    }

    #[test]
    fn failures_agree_with_the_ground_replay() {
        for (plan, expected) in [
            // Back into the hall, visited but dark: the `imply` precondition fails at step 5.
            ("(walk hall kitchen)\n(flip kitchen)\n(walk kitchen hall)\n(walk hall kitchen)\n(walk kitchen hall)\n", None),
            ("(walk hall kitchen)\n(walk kitchen hall)\n", Some(Invalid::GoalNotReached)),
            // The hall was visited and stays dark.
            ("(walk hall kitchen)\n(flip kitchen)\n(walk kitchen hall)\n", Some(Invalid::GoalNotReached)),
            ("(flip hall)\n", Some(Invalid::GoalNotReached)),
        ] {
            let (ground, lifted) = both(plan);
            assert_eq!(ground.is_ok(), lifted.is_ok(), "{plan}");
            if let Some(expected) = expected {
                assert_eq!(lifted, Err(expected), "{plan}");
            }
        }
        let (ground, lifted) = both("(walk kitchen hall)\n");
        assert!(matches!(lifted, Err(Invalid::PreconditionFails { index: 1, .. })), "{lifted:?}");
        // The same failure; only the ground replay names the literals that fail.
        let Err(Invalid::PreconditionFails { step, index, unmet }) = ground else { panic!("{ground:?}") };
        assert_eq!(unmet.len(), 1);
        assert_eq!(Err(Invalid::PreconditionFails { step, index, unmet: Vec::new() }), lifted);
    }

    #[test]
    fn wrong_names_arities_and_types_are_unknown_steps() {
        for plan in ["(fly hall kitchen)\n", "(walk hall)\n", "(walk hall s1)\n", "(walk hall attic)\n"] {
            let (_, lifted) = both(plan);
            assert!(matches!(lifted, Err(Invalid::UnknownStep { .. })), "{plan}: {lifted:?}");
        }
    }
}
