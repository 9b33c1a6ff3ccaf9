//! Eager best-first search: every successor is evaluated when it is generated. Greedy (queues
//! by heuristic value), weighted A* and A* (by g + w·h) are this engine with other keys, and
//! their descriptors are here. A state reached again more cheaply gets the cheaper parent; with
//! `reopen_closed` it is expanded again (what makes A* optimal with an admissible heuristic).

use crate::config::descriptor::{Component, OptionSpec};
use crate::config::options::{
    at_least_one, boost, reopen_closed, weighted, COST_TYPE, EVAL, EVALS, PREFERRED, WEIGHT,
};
use crate::config::SearchSpec;
use crate::engine::{clear_marks, key, mark_preferred, EngineConfig, NodeInfo, Priority};
use crate::limits::Limits;
use crate::plan::{Outcome, Statistics};
use crate::space::SearchSpace;
use crate::state::{SearchTask, State};
use crate::state_store::StateId;

/// The eager engines' `boost`: none by default.
const BOOST: OptionSpec = boost("0");

/// Weighted A*'s `reopen_closed`.
const REOPEN_CLOSED: OptionSpec = reopen_closed("true");

/// `astar(eval, cost_type)`.
pub const ASTAR: Component = Component::engine(
    "astar",
    "A*: eager best-first on g + h, ties on smaller h, reopening states reached more cheaply; \
     optimal with an admissible heuristic",
    &[EVAL, COST_TYPE],
    |arguments| {
        let eval = arguments.take(&EVAL)?;
        let cost_type = arguments.take(&COST_TYPE)?;
        Ok(SearchSpec {
            lazy: false,
            priority: Priority::Weighted(1.0),
            open: vec![eval],
            preferred: Vec::new(),
            boost: 0,
            reopen_closed: true,
            cost_type,
            text: String::new(),
        })
    },
);

/// `wastar(eval, w, preferred, boost, reopen_closed, cost_type)`.
pub const WASTAR: Component = Component::engine(
    "wastar",
    "weighted A*: eager best-first on g + w·h, reopening states reached more cheaply",
    &[EVAL, WEIGHT, PREFERRED, BOOST, REOPEN_CLOSED, COST_TYPE],
    |arguments| weighted(arguments, false, &BOOST, &REOPEN_CLOSED),
)
.also(&["eager_wastar"]);

/// `eager_gbfs(evals, preferred, boost, cost_type)`.
pub const EAGER_GBFS: Component = Component::engine(
    "eager_gbfs",
    "eager greedy best-first: successors evaluated when generated; with several heuristics, \
     one queue each, taking turns",
    &[EVALS, PREFERRED, BOOST, COST_TYPE],
    |arguments| {
        let evals = arguments.take(&EVALS)?;
        let open = at_least_one(arguments, evals)?;
        Ok(SearchSpec {
            lazy: false,
            priority: Priority::Greedy,
            open,
            preferred: arguments.take(&PREFERRED)?,
            boost: arguments.take(&BOOST)?,
            reopen_closed: false,
            cost_type: arguments.take(&COST_TYPE)?,
            text: String::new(),
        })
    },
)
.also(&["eager_greedy"]);

/// Runs eager best-first search as `config` says, on `search` from `initial`.
pub fn eager_search(
    search: &SearchTask<'_>,
    initial: State,
    config: &mut EngineConfig,
    limits: &Limits,
) -> (Outcome, Statistics) {
    let mut eager = Eager { space: SearchSpace::new(search, config, limits, &initial), values: Vec::new() };
    let outcome = eager.run(&initial);
    (outcome, eager.space.statistics)
}

/// Eager search's state: the search space and every node's evaluator values.
struct Eager<'a> {
    space: SearchSpace<'a, StateId>,
    /// The evaluator values of every node, `evaluators.len()` a node: keys for reinsertion.
    values: Vec<f64>,
}

impl Eager<'_> {
    /// The search from `initial`, to its outcome.
    fn run(&mut self, initial: &State) -> Outcome {
        if !self.start(initial) {
            return Outcome::Unsolvable;
        }
        loop {
            if let Some(exceeded) = self.space.exceeded() {
                return Outcome::Limit(exceeded);
            }
            let Some(id) = self.space.open.pop() else { return Outcome::Unsolvable };
            if self.space.nodes[id as usize].closed {
                continue;
            }
            self.space.nodes[id as usize].closed = true;
            let state = self.space.store.get(id);
            if self.space.search.is_goal(&state) {
                return self.space.solved(id);
            }
            self.expand(id, &state);
        }
    }

    /// Stores and evaluates the initial state and queues it; `false` when it is a dead end.
    fn start(&mut self, initial: &State) -> bool {
        let space = &mut self.space;
        let (root, _) = space.store.insert(initial);
        space.statistics.evaluated += 1;
        if !space.evaluate(initial, root) {
            return false;
        }
        // The first values set the bests to beat; there is nothing yet to boost.
        space.evaluation.progressed(&space.config.open);
        space.nodes.push(NodeInfo { parent: None, g: 0.0, closed: false, dead: false });
        self.values.extend_from_slice(&space.evaluation.values);
        let queues = space.open.queues();
        for queue in 0..queues {
            if !space.open.is_preferred_only(queue) {
                let key = key(space.config, queues, queue, 0.0, &space.evaluation.values);
                space.open.push(queue, key, root);
            }
        }
        true
    }

    /// Expands `state` (node `id`): every successor generated, evaluated if new, and queued.
    fn expand(&mut self, id: StateId, state: &State) {
        self.space.statistics.expanded += 1;
        // The preferred operators of this state were computed when it was evaluated; evaluate
        // again to get them back (cheaper in memory than keeping them for every open state).
        let preferred = if self.space.config.preferred.is_empty() {
            Vec::new()
        } else {
            self.space.evaluate(state, id);
            std::mem::take(&mut self.space.evaluation.preferred)
        };
        mark_preferred(&preferred, &mut self.space.marks);
        self.space.find_applicable(state);
        let applicable = std::mem::take(&mut self.space.applicable);
        for &operator in &applicable {
            self.generate(id, state, operator);
        }
        self.space.applicable = applicable;
        clear_marks(&preferred, &mut self.space.marks);
    }

    /// Generates the successor of `state` (node `parent`) by `operator` and queues it, unless
    /// it is a dead end or was reached at least as cheaply before.
    fn generate(&mut self, parent: StateId, state: &State, operator: u32) {
        let space = &mut self.space;
        space.statistics.generated += 1;
        let child = space.search.apply(&space.task().operators[operator as usize], state);
        let child_g = space.nodes[parent as usize].g + space.step_cost(operator);
        let (child_id, new) = space.store.insert(&child);
        let queued = if new {
            self.reach_new(parent, operator, &child, child_id, child_g)
        } else {
            self.reach_again(parent, operator, child_id, child_g)
        };
        if !queued {
            return;
        }
        let space = &mut self.space;
        let width = space.config.evaluators.len();
        let child_values: &[f64] = if new {
            &space.evaluation.values
        } else {
            let start = child_id as usize * width;
            &self.values[start..start + width]
        };
        let is_preferred = space.marks[operator as usize];
        let queues = space.open.queues();
        for queue in 0..queues {
            if !space.open.is_preferred_only(queue) || is_preferred {
                let key = key(space.config, queues, queue, child_g, child_values);
                space.open.push(queue, key, child_id);
            }
        }
    }

    /// Records and evaluates a state reached for the first time; whether it is to be queued
    /// (it is not a dead end).
    fn reach_new(
        &mut self,
        parent: StateId,
        operator: u32,
        child: &State,
        child_id: StateId,
        g: f64,
    ) -> bool {
        let space = &mut self.space;
        for evaluator in space.config.evaluators.iter_mut() {
            evaluator.notify_transition(parent as usize, operator, child, child_id as usize);
        }
        space.statistics.evaluated += 1;
        let alive = space.evaluate(child, child_id);
        space.nodes.push(NodeInfo { parent: Some((parent, operator)), g, closed: false, dead: !alive });
        self.values.extend_from_slice(&space.evaluation.values);
        if !alive {
            space.statistics.dead_ends += 1;
            return false;
        }
        space.note_progress();
        true
    }

    /// Gives a state reached again more cheaply its cheaper parent; whether it is to be queued
    /// again (it is open, or closed and reopened).
    fn reach_again(&mut self, parent: StateId, operator: u32, child_id: StateId, g: f64) -> bool {
        let reopen_closed = self.space.config.reopen_closed;
        let node = &mut self.space.nodes[child_id as usize];
        if node.dead || node.g <= g {
            return false;
        }
        node.g = g;
        node.parent = Some((parent, operator));
        if !node.closed {
            return true;
        }
        if !reopen_closed {
            // A cheaper parent for the plan, but no second expansion.
            return false;
        }
        node.closed = false;
        self.space.statistics.reopened += 1;
        true
    }
}
