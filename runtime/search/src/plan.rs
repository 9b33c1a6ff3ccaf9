//! What a search returns: a plan, how the search ended, and its counters.

use atamp_compiler::ground::GroundTask;

use crate::limits::Exceeded;

/// A plan: operator indices into the ground task, and its cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// The operators in order.
    pub operators: Vec<u32>,
    /// The sum of their costs.
    pub cost: f64,
}

impl Plan {
    /// The plan read back from `operators`, with its cost on `task`.
    pub fn new(task: &GroundTask, operators: Vec<u32>) -> Plan {
        let cost = operators.iter().map(|o| task.operators[*o as usize].cost).sum();
        Plan { operators, cost }
    }

    /// The plan in IPC format: one `(operator args)` a line, then `; cost = N (general cost)`.
    pub fn ipc_text(&self, task: &GroundTask) -> String {
        let mut text = String::new();
        for operator in &self.operators {
            text.push('(');
            text.push_str(&task.operators[*operator as usize].name);
            text.push_str(")\n");
        }
        text.push_str(&format!("; cost = {} (general cost)\n", self.cost));
        text
    }
}

/// Counters of a search run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Statistics {
    /// States expanded.
    pub expanded: u64,
    /// States generated (successors created, duplicates included).
    pub generated: u64,
    /// Heuristic evaluations (of states, whatever the number of evaluators).
    pub evaluated: u64,
    /// States proven dead ends by a heuristic.
    pub dead_ends: u64,
    /// Reopened states (reached again more cheaply).
    pub reopened: u64,
}

/// How a search ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// A plan was found.
    Solved(Plan),
    /// Every reachable state was expanded (or a heuristic proved the initial state a dead
    /// end): no plan exists.
    Unsolvable,
    /// A limit ran out.
    Limit(Exceeded),
}
