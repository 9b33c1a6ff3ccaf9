//! The FF heuristic (Hoffmann & Nebel 2001): the cost of a relaxed plan extracted from the best
//! supporters of an h_add exploration, each operator counted once; its operators are the
//! preferred ones. Conditional effects and axioms are relaxed actions of their own; an infinite
//! value proves a dead end.

use atamp_compiler::ground::{FactId, GroundTask};

use super::relaxed::{Aggregation, Exploration, RelaxedTask, Ties};
use crate::config::descriptor::Component;
use crate::config::options::{COST_TYPE, FD_TIES, NEGATIONS};
use crate::config::HeuristicOptions;
use crate::evaluator::{CostType, Evaluator};
use crate::state::State;

/// `ff(cost_type, negations, fd_ties)`.
pub const FF: Component = Component::heuristic(
    "ff",
    "h_FF: the cost of a relaxed plan from h_add's best supporters; its operators are preferred",
    &[COST_TYPE, NEGATIONS, FD_TIES],
    |arguments| {
        let cost_type = arguments.take(&COST_TYPE)?;
        let negations = arguments.take(&NEGATIONS)?;
        let ties = Ties::of(arguments.take(&FD_TIES)?);
        Ok(arguments.heuristic(FfOptions { cost_type, negations, ties }))
    },
);

/// The options of `ff()`.
#[derive(Debug, PartialEq)]
pub struct FfOptions {
    /// How the relaxed plan's operators count.
    pub cost_type: CostType,
    /// Whether needed negative literals are reached by deletes (or dropped).
    pub negations: bool,
    /// How the exploration breaks ties.
    pub ties: Ties,
}

impl HeuristicOptions for FfOptions {
    fn build(&self, task: &GroundTask, _initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(FfHeuristic::with(task, self.cost_type, self.negations).breaking_ties(self.ties))
    }

    // A relaxed plan is any plan of the relaxation, not a cheapest one.
    fn admissible(&self) -> bool {
        false
    }

    // Built from the task alone; every evaluation refills its buffers.
    fn same_from_every_start(&self) -> bool {
        true
    }
}

/// h_FF over a task's delete relaxation.
pub struct FfHeuristic {
    relaxed: RelaxedTask,
    operator_costs: Vec<f64>,
    exploration: Exploration,
    marked: Vec<bool>,
    in_plan: Vec<bool>,
    plan: Vec<u32>,
    pending: Vec<u32>,
}

impl FfHeuristic {
    /// h_FF for `task`, counting operator costs as `cost_type` says, with needed negative
    /// literals reached by deletes.
    pub fn new(task: &GroundTask, cost_type: CostType) -> FfHeuristic {
        FfHeuristic::with(task, cost_type, true)
    }

    /// h_FF for `task`, counting operator costs as `cost_type` says; `negations` says whether
    /// needed negative literals are reached by deletes or dropped.
    pub fn with(task: &GroundTask, cost_type: CostType, negations: bool) -> FfHeuristic {
        let adjusted = |c: f64| cost_type.adjust(c);
        let relaxed = RelaxedTask::of(task, negations, adjusted);
        FfHeuristic {
            marked: vec![false; relaxed.goal as usize + 1],
            in_plan: vec![false; task.operators.len()],
            relaxed,
            operator_costs: task.operators.iter().map(|o| adjusted(o.cost)).collect(),
            exploration: Exploration::default(),
            plan: Vec::new(),
            pending: Vec::new(),
        }
    }

    /// The same heuristic, its exploration breaking ties as `ties` says.
    pub fn breaking_ties(mut self, ties: Ties) -> FfHeuristic {
        self.exploration = Exploration::new(ties);
        self
    }

    /// The heuristic value of `state`, or `None` for a dead end; the operators of the relaxed
    /// plan are left in `self.plan`.
    fn relaxed_plan(&mut self, state: &State) -> Option<f64> {
        self.exploration.run(&self.relaxed, state, Aggregation::Sum);
        if self.exploration.goal_cost().is_infinite() {
            return None;
        }
        for operator in self.plan.drain(..) {
            self.in_plan[operator as usize] = false;
        }
        self.marked.fill(false);
        // Walk best supporters back from the goal. Facts true in `state` have no supporter, so
        // the walk stops at them.
        self.pending.push(self.relaxed.goal);
        while let Some(fact) = self.pending.pop() {
            if std::mem::replace(&mut self.marked[fact as usize], true) {
                continue;
            }
            let Some(a) = self.exploration.supporter[fact as usize] else { continue };
            let action = &self.relaxed.actions[a as usize];
            if let Some(operator) = action.operator {
                if !std::mem::replace(&mut self.in_plan[operator as usize], true) {
                    self.plan.push(operator);
                }
            }
            self.pending.extend(&action.precondition);
        }
        Some(self.plan.iter().map(|o| self.operator_costs[*o as usize]).sum())
    }
}

impl Evaluator for FfHeuristic {
    fn evaluate(&mut self, state: &State, _node: usize, preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        let value = self.relaxed_plan(state)?;
        if let Some(preferred) = preferred {
            preferred.extend(&self.plan);
        }
        Some(value)
    }
}
