//! The FF heuristic (Hoffmann & Nebel 2001): the cost of a relaxed plan extracted from the best
//! supporters of an h_add exploration, each operator counted once. Conditional effects and
//! axioms are relaxed actions of their own; an infinite value proves a dead end.

use atamp_compiler::ground::GroundTask;

use super::relaxed::{Aggregation, RelaxedTask};
use crate::state::State;

/// h_FF over a task's delete relaxation.
pub struct FfHeuristic {
    relaxed: RelaxedTask,
    operator_costs: Vec<f64>,
}

impl FfHeuristic {
    /// h_FF for `task`, with operator costs adjusted to `cost + 1` so that zero-cost actions
    /// still count (as LAMA does).
    pub fn new(task: &GroundTask) -> FfHeuristic {
        let adjusted = |c: f64| c + 1.0;
        FfHeuristic {
            relaxed: RelaxedTask::new(task, adjusted),
            operator_costs: task.operators.iter().map(|o| adjusted(o.cost)).collect(),
        }
    }

    /// The heuristic value of `state`, or `None` for a dead end; also the operators of the
    /// relaxed plan (the preferred ones among them are those applicable in `state`).
    pub fn evaluate(&self, state: &State) -> (Option<f64>, Vec<u32>) {
        let exploration = self.relaxed.explore(state, Aggregation::Sum);
        if exploration.cost[self.relaxed.goal as usize].is_infinite() {
            return (None, Vec::new());
        }
        // Extract the relaxed plan: walk best supporters back from the goal. Facts true in
        // `state` have no supporter, so the walk stops at them.
        let mut marked = vec![false; exploration.cost.len()];
        let mut in_plan = vec![false; self.operator_costs.len()];
        let mut plan = Vec::new();
        let mut pending = vec![self.relaxed.goal];
        while let Some(fact) = pending.pop() {
            if std::mem::replace(&mut marked[fact as usize], true) {
                continue;
            }
            let Some(a) = exploration.supporter[fact as usize] else { continue };
            let action = &self.relaxed.actions[a as usize];
            if let Some(operator) = action.operator {
                if !std::mem::replace(&mut in_plan[operator as usize], true) {
                    plan.push(operator);
                }
            }
            pending.extend(&action.precondition);
        }
        let value = plan.iter().map(|o| self.operator_costs[*o as usize]).sum();
        (Some(value), plan)
    }
}

impl super::admissible::Heuristic for FfHeuristic {
    fn value(&self, state: &State) -> Option<f64> {
        self.evaluate(state).0
    }
}
