//! The FF heuristic (Hoffmann & Nebel 2001): the cost of a relaxed plan extracted from the best
//! supporters of an h_add exploration, each operator counted once. Conditional effects and
//! axioms are relaxed actions of their own; an infinite value proves a dead end.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use atamp_compiler::ground::{FactId, GroundTask};

use super::relaxed::RelaxedTask;
use crate::state::State;

/// A queue entry: a fact and its cost, ordered cheapest first, then by fact for determinism.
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

/// h_FF over a task's delete relaxation.
pub struct FfHeuristic {
    relaxed: RelaxedTask,
    operator_costs: Vec<f64>,
    facts: usize,
}

impl FfHeuristic {
    /// h_FF for `task`, with operator costs adjusted to `cost + 1` so that zero-cost actions
    /// still count (as LAMA does).
    pub fn new(task: &GroundTask) -> FfHeuristic {
        let adjusted = |c: f64| c + 1.0;
        FfHeuristic {
            relaxed: RelaxedTask::new(task, adjusted),
            operator_costs: task.operators.iter().map(|o| adjusted(o.cost)).collect(),
            facts: task.facts.len(),
        }
    }

    /// The heuristic value of `state`, or `None` for a dead end; also the operators of the
    /// relaxed plan (the preferred ones among them are those applicable in `state`).
    pub fn evaluate(&self, state: &State) -> (Option<f64>, Vec<u32>) {
        let n = self.facts + 1;
        let mut cost = vec![f64::INFINITY; n];
        let mut supporter: Vec<Option<u32>> = vec![None; n];
        let mut remaining: Vec<usize> = self.relaxed.actions.iter().map(|a| a.precondition.len()).collect();
        let mut sum = vec![0.0f64; self.relaxed.actions.len()];
        let mut queue = BinaryHeap::new();
        for (fact, value) in cost.iter_mut().enumerate().take(self.facts) {
            if state.holds(FactId(fact as u32)) {
                *value = 0.0;
                queue.push(Entry(0.0, fact as u32));
            }
        }
        for (index, action) in self.relaxed.actions.iter().enumerate() {
            if action.precondition.is_empty() && action.cost < cost[action.add as usize] {
                cost[action.add as usize] = action.cost;
                supporter[action.add as usize] = Some(index as u32);
                queue.push(Entry(action.cost, action.add));
            }
        }
        while let Some(Entry(c, fact)) = queue.pop() {
            if c > cost[fact as usize] {
                continue;
            }
            if fact == self.relaxed.goal {
                break;
            }
            for &a in &self.relaxed.precondition_of[fact as usize] {
                let a = a as usize;
                remaining[a] -= 1;
                sum[a] += c;
                if remaining[a] == 0 {
                    let action = &self.relaxed.actions[a];
                    let reached = sum[a] + action.cost;
                    if reached < cost[action.add as usize] {
                        cost[action.add as usize] = reached;
                        supporter[action.add as usize] = Some(a as u32);
                        queue.push(Entry(reached, action.add));
                    }
                }
            }
        }
        if cost[self.relaxed.goal as usize].is_infinite() {
            return (None, Vec::new());
        }
        // Extract the relaxed plan: walk best supporters back from the goal.
        let mut marked = vec![false; n];
        let mut in_plan = vec![false; self.operator_costs.len()];
        let mut plan = Vec::new();
        let mut pending = vec![self.relaxed.goal];
        while let Some(fact) = pending.pop() {
            if std::mem::replace(&mut marked[fact as usize], true)
                || cost[fact as usize] == 0.0 && state_holds(state, fact, self.facts)
            {
                continue;
            }
            let Some(a) = supporter[fact as usize] else { continue };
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

fn state_holds(state: &State, fact: u32, facts: usize) -> bool {
    (fact as usize) < facts && state.holds(FactId(fact))
}

impl super::admissible::Heuristic for FfHeuristic {
    fn value(&self, state: &State) -> Option<f64> {
        self.evaluate(state).0
    }
}
