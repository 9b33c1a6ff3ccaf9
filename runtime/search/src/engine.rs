//! What the best-first engines share: their configuration, the per-state evaluation through
//! every evaluator at once, progress tracking for boosts, and reading the plan back.

use atamp_compiler::ground::GroundTask;

use crate::evaluator::{CostType, Evaluator};
use crate::open_list::{AlternationOpenList, Key};
use crate::plan::Plan;
use crate::state::State;
use crate::state_store::StateId;

/// How an engine orders its queues.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Priority {
    /// By heuristic value alone (greedy best-first).
    Greedy,
    /// By g + w·h, ties on smaller h (A* when w = 1).
    Weighted(f64),
}

/// A best-first search: the engine's shape and its evaluators.
pub struct EngineConfig {
    /// Whether successors are evaluated when generated (eager) or when taken out (lazy).
    pub lazy: bool,
    /// How queues are ordered.
    pub priority: Priority,
    /// The evaluators, each once.
    pub evaluators: Vec<Box<dyn Evaluator>>,
    /// Indices into `evaluators` of those whose values order queues (one queue each).
    pub open: Vec<usize>,
    /// Indices into `evaluators` of those whose preferred operators are used.
    pub preferred: Vec<usize>,
    /// How many turns the preferred queues get ahead on progress.
    pub boost: u64,
    /// Whether a state reached again more cheaply after its expansion is expanded again.
    pub reopen_closed: bool,
    /// How the engine counts g (the plan's real cost is reported either way).
    pub cost_type: CostType,
}

/// A reached state's bookkeeping, indexed by its state id.
#[derive(Clone, Copy)]
pub(crate) struct NodeInfo {
    pub parent: Option<(StateId, u32)>,
    pub g: f64,
    pub closed: bool,
    pub dead: bool,
}

/// Evaluates states with every evaluator, remembering the best value each reached.
pub(crate) struct Evaluation {
    best: Vec<f64>,
    pub preferred: Vec<u32>,
    pub values: Vec<f64>,
    wants_preferred: Vec<bool>,
}

impl Evaluation {
    pub(crate) fn new(config: &EngineConfig) -> Evaluation {
        let mut wants_preferred = vec![false; config.evaluators.len()];
        for &index in &config.preferred {
            wants_preferred[index] = true;
        }
        Evaluation {
            best: vec![f64::INFINITY; config.open.len()],
            preferred: Vec::new(),
            values: vec![0.0; config.evaluators.len()],
            wants_preferred,
        }
    }

    /// Evaluates `state` (node `node`); `false` when an evaluator proves it a dead end. The
    /// values land in `values`, the preferred operators (unfiltered, maybe repeated) in
    /// `preferred`.
    pub(crate) fn evaluate(
        &mut self,
        evaluators: &mut [Box<dyn Evaluator>],
        state: &State,
        node: StateId,
    ) -> bool {
        self.preferred.clear();
        for (index, evaluator) in evaluators.iter_mut().enumerate() {
            let preferred = self.wants_preferred[index].then_some(&mut self.preferred);
            match evaluator.evaluate(state, node as usize, preferred) {
                Some(value) => self.values[index] = value,
                None => return false,
            }
        }
        true
    }

    /// Whether the last evaluation improved on the best value of some queue's evaluator.
    pub(crate) fn progressed(&mut self, open: &[usize]) -> bool {
        let mut progress = false;
        for (slot, &index) in open.iter().enumerate() {
            if self.values[index] < self.best[slot] {
                self.best[slot] = self.values[index];
                progress = true;
            }
        }
        progress
    }
}

/// The queues of an engine: for greedy search one per open evaluator, for weighted search one;
/// with preferred operators, as many again taking only preferred entries.
pub(crate) fn open_list<T: Ord + Copy>(config: &EngineConfig) -> AlternationOpenList<T> {
    let standard = match config.priority {
        Priority::Greedy => config.open.len(),
        Priority::Weighted(_) => 1,
    };
    let mut preferred_only = vec![false; standard];
    if !config.preferred.is_empty() {
        preferred_only.extend(std::iter::repeat_n(true, standard));
    }
    AlternationOpenList::new(&preferred_only, config.boost)
}

/// The key of queue `queue` for an entry with cost so far `g` and evaluator values `values`.
pub(crate) fn key(config: &EngineConfig, queues: usize, queue: usize, g: f64, values: &[f64]) -> Key {
    let standard = if config.preferred.is_empty() { queues } else { queues / 2 };
    let slot = queue % standard.max(1);
    match config.priority {
        Priority::Greedy => (priority(values[config.open[slot]]), 0),
        Priority::Weighted(weight) => {
            let h = values[config.open[0]];
            (priority(g + weight * h), priority(h))
        }
    }
}

/// A heuristic or cost value as an integer queue key (PDDL costs are whole numbers; fractions
/// are kept to a millionth).
pub(crate) fn priority(value: f64) -> u64 {
    (value * 1e6).round() as u64
}

/// The plan from the initial state to `goal`, following parents.
pub(crate) fn extract_plan(task: &GroundTask, nodes: &[NodeInfo], goal: StateId) -> Plan {
    let mut operators = Vec::new();
    let mut current = goal;
    while let Some((parent, operator)) = nodes[current as usize].parent {
        operators.push(operator);
        current = parent;
    }
    operators.reverse();
    Plan::new(task, operators)
}

/// Marks the operators in `preferred` in `marks` (indexed by operator).
pub(crate) fn mark_preferred(preferred: &[u32], marks: &mut [bool]) {
    for &operator in preferred {
        if let Some(mark) = marks.get_mut(operator as usize) {
            *mark = true;
        }
    }
}

/// Clears the marks `mark_preferred` set.
pub(crate) fn clear_marks(preferred: &[u32], marks: &mut [bool]) {
    for &operator in preferred {
        if let Some(mark) = marks.get_mut(operator as usize) {
            *mark = false;
        }
    }
}
