//! What a search engine asks of a heuristic: a value for a state (or a proof that the state is a
//! dead end), optionally its preferred operators, and, for path-dependent heuristics such as
//! the landmark count, to be told how each state was reached.

use crate::state::State;

/// How a heuristic or an engine counts operator costs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CostType {
    /// The task's costs.
    Normal,
    /// Every operator costs 1.
    One,
    /// Every operator costs its cost plus 1, so zero-cost operators still count.
    PlusOne,
}

impl CostType {
    /// The cost an operator of cost `cost` counts as.
    pub fn adjust(self, cost: f64) -> f64 {
        match self {
            CostType::Normal => cost,
            CostType::One => 1.0,
            CostType::PlusOne => cost + 1.0,
        }
    }

    /// The option value naming it.
    pub fn name(self) -> &'static str {
        match self {
            CostType::Normal => "normal",
            CostType::One => "one",
            CostType::PlusOne => "plusone",
        }
    }
}

/// A heuristic as engines use it. Nodes are numbered by the engine, from 0 for the initial
/// state, each state reached once.
pub trait Evaluator {
    /// The estimate of the cost to the goal from `state` (reached as `node`), or `None` when the
    /// state is proven a dead end. When `preferred` is given, operators the heuristic prefers
    /// are pushed into it (the engine keeps those applicable in `state`).
    fn evaluate(&mut self, state: &State, node: usize, preferred: Option<&mut Vec<u32>>) -> Option<f64>;

    /// The search starts at `state`, node 0.
    fn notify_initial(&mut self, _state: &State) {}

    /// `node` was reached from `parent` by `operator`, as `state`.
    fn notify_transition(&mut self, _parent: usize, _operator: u32, _state: &State, _node: usize) {}
}
