//! What every search engine keeps per state: the state and how it was reached, and the plan
//! read back from a goal node to the initial state.

use std::collections::BinaryHeap;

use atamp_compiler::ground::GroundTask;

use crate::gbfs::Plan;
use crate::state::State;

/// A reached state: its parent node and the operator that led here (none for the initial state).
pub(crate) struct Node {
    pub state: State,
    pub parent: Option<(usize, u32)>,
}

/// The plan from the initial state to `nodes[goal]`, with its cost.
pub(crate) fn extract_plan(task: &GroundTask, nodes: &[Node], goal: usize) -> Plan {
    let mut operators = Vec::new();
    let mut current = goal;
    while let Some((parent, operator)) = nodes[current].parent {
        operators.push(operator);
        current = parent;
    }
    operators.reverse();
    let cost = operators.iter().map(|o| task.operators[*o as usize].cost).sum();
    Plan { operators, cost }
}

/// A heuristic or cost value as an integer queue key (PDDL costs are whole numbers; fractions
/// are kept to a millionth).
pub(crate) fn priority(value: f64) -> u64 {
    (value * 1e6).round() as u64
}

/// The next entry of two queues, the preferred one on even turns: each queue is tried first
/// every other time, and the other is the fallback when it is empty.
pub(crate) fn pop_alternating<T: Ord>(
    turn: u64,
    open: &mut BinaryHeap<T>,
    preferred: &mut BinaryHeap<T>,
) -> Option<T> {
    if turn % 2 == 0 {
        preferred.pop().or_else(|| open.pop())
    } else {
        open.pop().or_else(|| preferred.pop())
    }
}
