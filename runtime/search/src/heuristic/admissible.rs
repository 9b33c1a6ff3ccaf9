//! Simple heuristics: blind (0 off the goal), goal count, and h_max (Bonet & Geffner 2001), the
//! admissible one among them: the costliest precondition chain to the goal in the delete
//! relaxation, with operators at their real costs.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use super::relaxed::RelaxedTask;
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

#[derive(PartialEq)]
struct Entry(f64, u32);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Entry) -> Ordering {
        other.0.total_cmp(&self.0).then_with(|| other.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Entry) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// h_max over the delete relaxation, at real operator costs: admissible.
pub struct HMax {
    relaxed: RelaxedTask,
    facts: usize,
}

impl HMax {
    /// h_max for `task`.
    pub fn new(task: &GroundTask) -> HMax {
        HMax { relaxed: RelaxedTask::new(task, |c| c), facts: task.facts.len() }
    }
}

impl Heuristic for HMax {
    fn value(&self, state: &State) -> Option<f64> {
        let n = self.facts + 1;
        let mut cost = vec![f64::INFINITY; n];
        let mut remaining: Vec<usize> = self.relaxed.actions.iter().map(|a| a.precondition.len()).collect();
        let mut worst = vec![0.0f64; self.relaxed.actions.len()];
        let mut queue = BinaryHeap::new();
        for (fact, value) in cost.iter_mut().enumerate().take(self.facts) {
            if state.holds(FactId(fact as u32)) {
                *value = 0.0;
                queue.push(Entry(0.0, fact as u32));
            }
        }
        for action in &self.relaxed.actions {
            if action.precondition.is_empty() && action.cost < cost[action.add as usize] {
                cost[action.add as usize] = action.cost;
                queue.push(Entry(action.cost, action.add));
            }
        }
        while let Some(Entry(c, fact)) = queue.pop() {
            if c > cost[fact as usize] {
                continue;
            }
            if fact == self.relaxed.goal {
                return Some(c);
            }
            for &a in &self.relaxed.precondition_of[fact as usize] {
                let a = a as usize;
                remaining[a] -= 1;
                worst[a] = worst[a].max(c);
                if remaining[a] == 0 {
                    let action = &self.relaxed.actions[a];
                    let reached = worst[a] + action.cost;
                    if reached < cost[action.add as usize] {
                        cost[action.add as usize] = reached;
                        queue.push(Entry(reached, action.add));
                    }
                }
            }
        }
        cost[self.relaxed.goal as usize].is_finite().then_some(cost[self.relaxed.goal as usize])
    }
}
