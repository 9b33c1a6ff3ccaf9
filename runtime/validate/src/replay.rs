//! Replaying a plan on a ground task, with a state of its own (a set of fact ids).

use std::collections::{BTreeSet, HashMap};

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use crate::plan_file::PlanStep;

/// A plan that reaches the goal.
#[derive(Clone, Debug, PartialEq)]
pub struct Valid {
    /// The recomputed cost.
    pub cost: f64,
    /// The number of steps.
    pub steps: usize,
}

/// Why a plan is not valid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Invalid {
    /// A step names no operator of the task.
    UnknownStep {
        /// The step.
        step: PlanStep,
    },
    /// A step's precondition does not hold when it is applied.
    PreconditionFails {
        /// The step.
        step: PlanStep,
        /// Its position, from 1.
        index: usize,
        /// The literals of the precondition that fail (a fact and whether it must hold); empty
        /// where the replay does not say (the lifted one).
        unmet: Vec<(FactId, bool)>,
    },
    /// A step needs continuous values, which a symbolic plan cannot give.
    Continuous {
        /// The step.
        step: PlanStep,
    },
    /// The goal does not hold at the end.
    GoalNotReached,
}

fn holds(condition: &GroundCondition, state: &BTreeSet<u32>) -> bool {
    match condition {
        GroundCondition::True => true,
        GroundCondition::False => false,
        GroundCondition::Literal(fact, value) => state.contains(&fact.0) == *value,
        GroundCondition::And(parts) => parts.iter().all(|p| holds(p, state)),
        GroundCondition::Or(parts) => parts.iter().any(|p| holds(p, state)),
    }
}

/// The literals of `condition` that fail in `state`: every failing literal of a conjunction,
/// and of a disjunction none of whose parts holds, those of all its parts.
fn unmet(condition: &GroundCondition, state: &BTreeSet<u32>, out: &mut Vec<(FactId, bool)>) {
    match condition {
        GroundCondition::True | GroundCondition::False => {}
        GroundCondition::Literal(fact, value) => {
            if state.contains(&fact.0) != *value {
                out.push((*fact, *value));
            }
        }
        GroundCondition::And(parts) => parts.iter().for_each(|p| unmet(p, state, out)),
        GroundCondition::Or(parts) => {
            if !parts.iter().any(|p| holds(p, state)) {
                parts.iter().for_each(|p| unmet(p, state, out));
            }
        }
    }
}

/// Recomputes the derived facts: the least fixpoint of the axioms over the basic facts.
fn derive(task: &GroundTask, basic: &BTreeSet<u32>) -> BTreeSet<u32> {
    let heads: BTreeSet<u32> = task.axioms.iter().map(|a| a.head.0).collect();
    let mut state: BTreeSet<u32> = basic.iter().copied().filter(|f| !heads.contains(f)).collect();
    loop {
        let new: Vec<u32> = task
            .axioms
            .iter()
            .filter(|a| !state.contains(&a.head.0) && holds(&a.body, &state))
            .map(|a| a.head.0)
            .collect();
        if new.is_empty() {
            return state;
        }
        state.extend(new);
    }
}

/// Replays `steps` from the initial state of `task`.
pub fn validate(task: &GroundTask, steps: &[PlanStep]) -> Result<Valid, Invalid> {
    let by_name: HashMap<&str, usize> =
        task.operators.iter().enumerate().map(|(i, o)| (o.name.as_str(), i)).collect();
    let mut state = derive(task, &task.initial.iter().map(|f| f.0).collect());
    let mut cost = 0.0;
    for (index, step) in steps.iter().enumerate() {
        let name = step.operator_name();
        let Some(&operator) = by_name.get(name.as_str()) else {
            return Err(Invalid::UnknownStep { step: step.clone() });
        };
        let operator = &task.operators[operator];
        if !operator.continuous.is_empty() {
            return Err(Invalid::Continuous { step: step.clone() });
        }
        if !holds(&operator.precondition, &state) {
            let mut failing = Vec::new();
            unmet(&operator.precondition, &state, &mut failing);
            return Err(Invalid::PreconditionFails { step: step.clone(), index: index + 1, unmet: failing });
        }
        let firing: Vec<(u32, bool)> = operator
            .effects
            .iter()
            .filter(|e| holds(&e.condition, &state))
            .map(|e| (e.fact.0, e.value))
            .collect();
        for (fact, _) in firing.iter().filter(|(_, value)| !value) {
            state.remove(fact);
        }
        for (fact, _) in firing.iter().filter(|(_, value)| *value) {
            state.insert(*fact);
        }
        state = derive(task, &state);
        cost += operator.cost;
    }
    if !holds(&task.goal, &state) {
        return Err(Invalid::GoalNotReached);
    }
    Ok(Valid { cost, steps: steps.len() })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_plan;

    fn task() -> GroundTask {
        let mut sources = atamp_compiler::MemorySources::new();
        let roots = [
            sources.add(
                "d.pddl",
                "(define (domain d) (:predicates (at ?x) (road ?x ?y)) (:functions (total-cost) - number)
                   (:action go :parameters (?x ?y) :precondition (and (at ?x) (road ?x ?y))
                     :effect (and (not (at ?x)) (at ?y) (increase (total-cost) 2))))",
            ),
            sources.add("p.pddl", "(define (problem p) (:domain d) (:objects a b c) (:init (at a) (road a b) (road b c)) (:goal (at c)))"),
        ];
        let compiled = atamp_compiler::compile(&roots, &mut sources);
        assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
        atamp_compiler::ground::ground(&compiled.program.domains[0], &compiled.program.problems[0])
    }

    #[test]
    fn a_valid_plan_has_its_cost_recomputed() {
        let steps = parse_plan("(go a b)\n(go b c)\n").unwrap();
        assert_eq!(validate(&task(), &steps), Ok(Valid { cost: 4.0, steps: 2 }));
    }

    #[test]
    fn a_failing_precondition_names_its_step() {
        let steps = parse_plan("(go b c)\n").unwrap();
        assert!(matches!(validate(&task(), &steps), Err(Invalid::PreconditionFails { index: 1, .. })));
    }

    #[test]
    fn an_unknown_step_and_an_unreached_goal_are_reported() {
        assert!(matches!(
            validate(&task(), &parse_plan("(fly a c)\n").unwrap()),
            Err(Invalid::UnknownStep { .. })
        ));
        assert_eq!(validate(&task(), &parse_plan("(go a b)\n").unwrap()), Err(Invalid::GoalNotReached));
    }
}
