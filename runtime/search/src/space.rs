//! The search space of a best-first engine: every state reached with its node, the queues, the
//! evaluation machinery and the counters, set up once for the eager and the lazy engine alike.
//! The engines keep their whole state here, so that each of their steps is a method.

use atamp_compiler::ground::GroundTask;

use crate::engine::{extract_plan, open_list, EngineConfig, Evaluation, NodeInfo};
use crate::limits::{Exceeded, LimitCheck, Limits};
use crate::open_list::AlternationOpenList;
use crate::plan::{Outcome, Statistics};
use crate::state::{SearchTask, State};
use crate::state_store::{StateId, StateStore};
use crate::successor::SuccessorGenerator;

/// What a best-first search has reached, and what it searches with. `T` is a queue entry: a
/// state id for eager search, a parent and an operator for lazy search.
pub(crate) struct SearchSpace<'a, T> {
    /// The task, prepared.
    pub search: &'a SearchTask<'a>,
    /// The engine's configuration and evaluators.
    pub config: &'a mut EngineConfig,
    /// The applicable operators of a state.
    pub successors: SuccessorGenerator,
    /// Every state reached, by id.
    pub store: StateStore,
    /// Every reached state's bookkeeping, by id.
    pub nodes: Vec<NodeInfo>,
    /// The queues.
    pub open: AlternationOpenList<T>,
    /// The last evaluation's values and preferred operators.
    pub evaluation: Evaluation,
    /// Which operators the state being expanded prefers, by operator.
    pub marks: Vec<bool>,
    /// The applicable operators of the state being expanded.
    pub applicable: Vec<u32>,
    /// The counters.
    pub statistics: Statistics,
    check: LimitCheck,
}

impl<'a, T: Ord + Copy> SearchSpace<'a, T> {
    /// An empty search space for `config` on `search` under `limits`, its evaluators told that
    /// the search starts at `initial`.
    pub(crate) fn new(
        search: &'a SearchTask<'a>,
        config: &'a mut EngineConfig,
        limits: &Limits,
        initial: &State,
    ) -> SearchSpace<'a, T> {
        let task = search.task;
        for evaluator in config.evaluators.iter_mut() {
            evaluator.notify_initial(initial);
        }
        SearchSpace {
            search,
            successors: SuccessorGenerator::new(search),
            store: StateStore::new(task.facts.len()),
            nodes: Vec::new(),
            open: open_list(config),
            evaluation: Evaluation::new(config),
            marks: vec![false; task.operators.len()],
            applicable: Vec::new(),
            statistics: Statistics::default(),
            check: LimitCheck::new(limits),
            config,
        }
    }

    /// The ground task.
    pub(crate) fn task(&self) -> &'a GroundTask {
        self.search.task
    }

    /// Which limit, if any, is exceeded now.
    pub(crate) fn exceeded(&mut self) -> Option<Exceeded> {
        self.check.exceeded()
    }

    /// Evaluates `state` (node `id`) with every evaluator; `false` when one proves it a dead
    /// end.
    pub(crate) fn evaluate(&mut self, state: &State, id: StateId) -> bool {
        self.evaluation.evaluate(&mut self.config.evaluators, state, id)
    }

    /// Whether the last evaluation improved some queue's best value; boosts the preferred
    /// queues when it did and the engine boosts.
    pub(crate) fn note_progress(&mut self) {
        if self.evaluation.progressed(&self.config.open) && self.config.boost > 0 {
            self.open.boost_preferred();
        }
    }

    /// The cost `operator` adds to g, as the engine counts costs.
    pub(crate) fn step_cost(&self, operator: u32) -> f64 {
        self.config.cost_type.adjust(self.task().operators[operator as usize].cost)
    }

    /// The applicable operators of `state`, into `self.applicable`.
    pub(crate) fn find_applicable(&mut self, state: &State) {
        self.successors.applicable_into(self.search, state, &mut self.applicable);
    }

    /// The outcome of reaching the goal at `goal`: the plan along the parents.
    pub(crate) fn solved(&self, goal: StateId) -> Outcome {
        Outcome::Solved(extract_plan(self.task(), &self.nodes, goal))
    }
}
