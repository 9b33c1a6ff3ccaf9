//! The heuristics of the relaxation's cost of reaching the goal, and the trivial ones: blind (0
//! on goals, the cheapest operator's cost elsewhere), goal count, h_max (Bonet & Geffner 2001,
//! admissible: the costliest precondition chain to the goal) and h_add (the sum of the
//! precondition costs, informative but not admissible).

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use super::relaxed::{Aggregation, Exploration, RelaxedTask};
use crate::evaluator::{CostType, Evaluator};
use crate::state::{holds, State};

/// 0 on goal states, the cheapest operator's cost elsewhere: A* with it is uniform-cost search.
pub struct Blind {
    goal: GroundCondition,
    cheapest: f64,
}

impl Blind {
    /// Blind search's heuristic for `task`.
    pub fn new(task: &GroundTask, cost_type: CostType) -> Blind {
        let cheapest = task.operators.iter().map(|o| cost_type.adjust(o.cost)).fold(f64::INFINITY, f64::min);
        Blind { goal: task.goal.clone(), cheapest: if cheapest.is_finite() { cheapest } else { 0.0 } }
    }
}

impl Evaluator for Blind {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        Some(if holds(&self.goal, state) { 0.0 } else { self.cheapest })
    }

    fn is_admissible(&self) -> bool {
        true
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

impl Evaluator for GoalCount {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        Some(self.literals.iter().filter(|(fact, value)| state.holds(*fact) != *value).count() as f64)
    }
}

/// The cost of the goal in the delete relaxation, combining precondition costs by `max`
/// (h_max) or by sum (h_add).
pub struct RelaxedCost {
    relaxed: RelaxedTask,
    exploration: Exploration,
    aggregation: Aggregation,
}

impl RelaxedCost {
    /// h_max for `task`, at the task's real costs: admissible.
    pub fn hmax(task: &GroundTask) -> RelaxedCost {
        RelaxedCost::new(task, Aggregation::Max, CostType::Normal)
    }

    /// h_add for `task`, counting costs as `cost_type` says.
    pub fn hadd(task: &GroundTask, cost_type: CostType) -> RelaxedCost {
        RelaxedCost::new(task, Aggregation::Sum, cost_type)
    }

    fn new(task: &GroundTask, aggregation: Aggregation, cost_type: CostType) -> RelaxedCost {
        RelaxedCost {
            relaxed: RelaxedTask::new(task, |c| cost_type.adjust(c)),
            exploration: Exploration::default(),
            aggregation,
        }
    }
}

impl Evaluator for RelaxedCost {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        self.exploration.run(&self.relaxed, state, self.aggregation);
        let cost = self.exploration.goal_cost();
        cost.is_finite().then_some(cost)
    }

    fn is_admissible(&self) -> bool {
        self.aggregation == Aggregation::Max
    }
}
