//! The delete relaxation of a ground task as unary actions with conjunctive positive
//! preconditions: each (operator, add effect) pair, and each axiom, once per clause of its
//! condition in disjunctive normal form (negative literals dropped). The goal becomes one more
//! fact, reached by one action per goal clause.

use atamp_compiler::ground::{GroundCondition, GroundTask};

/// Conditions whose normal form would exceed this many clauses keep only the facts every model
/// needs: still a relaxation, just a weaker one.
const MAX_CLAUSES: usize = 64;

/// One relaxed action.
#[derive(Clone, Debug)]
pub struct RelaxedAction {
    /// The operator it comes from, or `None` for an axiom or the goal.
    pub operator: Option<u32>,
    /// Facts that must hold.
    pub precondition: Vec<u32>,
    /// The fact it adds.
    pub add: u32,
    /// Its cost.
    pub cost: f64,
}

/// The relaxed task.
pub struct RelaxedTask {
    /// The actions.
    pub actions: Vec<RelaxedAction>,
    /// For each fact (and the goal fact), the actions whose precondition has it.
    pub precondition_of: Vec<Vec<u32>>,
    /// The extra fact standing for the goal.
    pub goal: u32,
}

/// The clauses of a condition's disjunctive normal form, over positive facts.
fn clauses(condition: &GroundCondition) -> Vec<Vec<u32>> {
    match condition {
        GroundCondition::True | GroundCondition::Literal(_, false) => vec![Vec::new()],
        GroundCondition::False => Vec::new(),
        GroundCondition::Literal(fact, true) => vec![vec![fact.0]],
        GroundCondition::Or(parts) => {
            let mut out: Vec<Vec<u32>> = parts.iter().flat_map(clauses).collect();
            if out.len() > MAX_CLAUSES {
                out = vec![required(condition)];
            }
            out
        }
        GroundCondition::And(parts) => {
            let mut out = vec![Vec::new()];
            for part in parts {
                let part_clauses = clauses(part);
                let mut next = Vec::with_capacity(out.len() * part_clauses.len());
                for left in &out {
                    for right in &part_clauses {
                        let mut merged = left.clone();
                        merged.extend(right);
                        next.push(merged);
                    }
                }
                if next.len() > MAX_CLAUSES {
                    return vec![required(condition)];
                }
                out = next;
            }
            out
        }
    }
}

/// The positive facts every model of a condition makes true.
fn required(condition: &GroundCondition) -> Vec<u32> {
    match condition {
        GroundCondition::Literal(fact, true) => vec![fact.0],
        GroundCondition::And(parts) => parts.iter().flat_map(required).collect(),
        _ => Vec::new(),
    }
}

impl RelaxedTask {
    /// The relaxation of `task`; each operator costs `cost(operator)`.
    pub fn new(task: &GroundTask, cost: impl Fn(f64) -> f64) -> RelaxedTask {
        let goal = task.facts.len() as u32;
        let mut actions = Vec::new();
        for (index, operator) in task.operators.iter().enumerate() {
            let pre = clauses(&operator.precondition);
            for effect in operator.effects.iter().filter(|e| e.value) {
                let conditions = clauses(&effect.condition);
                for p in &pre {
                    for c in &conditions {
                        let mut precondition = p.clone();
                        precondition.extend(c);
                        precondition.sort_unstable();
                        precondition.dedup();
                        actions.push(RelaxedAction {
                            operator: Some(index as u32),
                            precondition,
                            add: effect.fact.0,
                            cost: cost(operator.cost),
                        });
                    }
                }
            }
        }
        for axiom in &task.axioms {
            for precondition in clauses(&axiom.body) {
                actions.push(RelaxedAction { operator: None, precondition, add: axiom.head.0, cost: 0.0 });
            }
        }
        for precondition in clauses(&task.goal) {
            actions.push(RelaxedAction { operator: None, precondition, add: goal, cost: 0.0 });
        }
        let mut precondition_of = vec![Vec::new(); task.facts.len() + 1];
        for (index, action) in actions.iter().enumerate() {
            for fact in &action.precondition {
                precondition_of[*fact as usize].push(index as u32);
            }
        }
        RelaxedTask { actions, precondition_of, goal }
    }
}
