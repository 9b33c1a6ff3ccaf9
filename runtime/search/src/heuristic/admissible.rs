//! Simple heuristics: blind (0 off the goal), goal count, and h_max (Bonet & Geffner 2001), the
//! admissible one among them: the costliest precondition chain to the goal in the delete
//! relaxation, with operators at their real costs.

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use super::relaxed::{Aggregation, RelaxedTask};
use crate::state::State;

/// Any heuristic: a value for a state, or `None` for a proven dead end.
pub trait Heuristic {
    /// The estimate of the cost to the goal from `state`.
    fn value(&self, state: &State) -> Option<f64>;
}

/// 0 everywhere: A* with it is uniform-cost search.
pub struct Blind;

impl Heuristic for Blind {
    fn value(&self, _state: &State) -> Option<f64> {
        Some(0.0)
    }
}

/// The number of goal literals that do not hold (not admissible with costs, nor with
/// disjunctive goals; for guidance only).
pub struct GoalCount {
    literals: Vec<(FactId, bool)>,
}

impl GoalCount {
    /// The goal count of `task`; a goal with `or` counts its top-level literals only.
    pub fn new(task: &GroundTask) -> GoalCount {
        fn collect(condition: &GroundCondition, out: &mut Vec<(FactId, bool)>) {
            match condition {
                GroundCondition::Literal(fact, value) => out.push((*fact, *value)),
                GroundCondition::And(parts) => parts.iter().for_each(|p| collect(p, out)),
                _ => {}
            }
        }
        let mut literals = Vec::new();
        collect(&task.goal, &mut literals);
        GoalCount { literals }
    }
}

impl Heuristic for GoalCount {
    fn value(&self, state: &State) -> Option<f64> {
        Some(self.literals.iter().filter(|(fact, value)| state.holds(*fact) != *value).count() as f64)
    }
}

/// h_max over the delete relaxation, at real operator costs: admissible.
pub struct HMax {
    relaxed: RelaxedTask,
}

impl HMax {
    /// h_max for `task`.
    pub fn new(task: &GroundTask) -> HMax {
        HMax { relaxed: RelaxedTask::new(task, |c| c) }
    }
}

impl Heuristic for HMax {
    fn value(&self, state: &State) -> Option<f64> {
        let cost = self.relaxed.explore(state, Aggregation::Max).cost[self.relaxed.goal as usize];
        cost.is_finite().then_some(cost)
    }
}
