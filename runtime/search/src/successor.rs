//! The successor generator: operators indexed by one positive precondition fact each, so that
//! a state's applicable operators are found among those whose fact holds (plus those with no
//! positive precondition), not by testing every operator.

use atamp_compiler::ground::GroundCondition;

use crate::state::{SearchTask, State};

/// Operators by the fact that must hold for them to be applicable.
pub struct SuccessorGenerator {
    by_fact: Vec<Vec<u32>>,
    always: Vec<u32>,
}

/// A positive fact every model of the condition makes true, if the condition has one at top
/// level (a literal, or one of a conjunction's).
fn required_fact(condition: &GroundCondition) -> Option<u32> {
    match condition {
        GroundCondition::Literal(fact, true) => Some(fact.0),
        GroundCondition::And(parts) => parts.iter().find_map(required_fact),
        _ => None,
    }
}

impl SuccessorGenerator {
    /// Indexes the operators of `task`.
    pub fn new(task: &SearchTask<'_>) -> SuccessorGenerator {
        let mut by_fact = vec![Vec::new(); task.task.facts.len()];
        let mut always = Vec::new();
        for (index, operator) in task.task.operators.iter().enumerate() {
            match required_fact(&operator.precondition) {
                Some(fact) => by_fact[fact as usize].push(index as u32),
                None => always.push(index as u32),
            }
        }
        SuccessorGenerator { by_fact, always }
    }

    /// The operators applicable in `state`, in increasing index order, into `out` (cleared
    /// first). Only the facts that hold are visited, a word of the state at a time.
    pub fn applicable_into(&self, task: &SearchTask<'_>, state: &State, out: &mut Vec<u32>) {
        out.clear();
        out.extend(&self.always);
        for fact in state.facts() {
            if let Some(operators) = self.by_fact.get(fact.0 as usize) {
                out.extend(operators);
            }
        }
        out.retain(|&o| task.applicable(&task.task.operators[o as usize], state));
        out.sort_unstable();
    }

    /// The operators applicable in `state`, in increasing index order.
    pub fn applicable(&self, task: &SearchTask<'_>, state: &State) -> Vec<u32> {
        let mut out = Vec::new();
        self.applicable_into(task, state, &mut out);
        out
    }
}
