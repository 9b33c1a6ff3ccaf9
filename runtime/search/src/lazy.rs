//! Lazy best-first search, as LAMA's first iteration searches: a successor enters the queues
//! with its parent's heuristic values and is evaluated only when it is taken out, so each
//! expansion costs one evaluation instead of one per successor. Preferred successors also enter
//! the preferred-only queues, which progress boosts, in the order the heuristics listed them.
//! The lazy engines' descriptors are here.

use crate::config::descriptor::{Component, OptionSpec};
use crate::config::options::{
    at_least_one, boost, reopen_closed, weighted, COST_TYPE, EVAL, EVALS, PREFERRED, WEIGHT,
};
use crate::config::SearchSpec;
use crate::engine::{key, mark_preferred, EngineConfig, NodeInfo, Priority};
use crate::limits::Limits;
use crate::plan::{Outcome, Statistics};
use crate::space::SearchSpace;
use crate::state::{SearchTask, State};
use crate::state_store::StateId;

/// The lazy engines' `boost`: LAMA's.
const BOOST: OptionSpec = boost("1000");

/// Lazy greedy search's `reopen_closed`: off, as LAMA's first iteration.
const GREEDY_REOPEN_CLOSED: OptionSpec = reopen_closed("false");

/// Lazy weighted A*'s `reopen_closed`.
const WEIGHTED_REOPEN_CLOSED: OptionSpec = reopen_closed("true");

/// `lazy_gbfs(evals, preferred, boost, reopen_closed, cost_type)`.
pub const LAZY_GBFS: Component = Component::engine(
    "lazy_gbfs",
    "lazy greedy best-first: successors queued with the parent's values and evaluated when \
     taken out (LAMA's engine)",
    &[EVALS, PREFERRED, BOOST, GREEDY_REOPEN_CLOSED, COST_TYPE],
    |arguments| {
        let evals = arguments.take(&EVALS)?;
        let open = at_least_one(arguments, evals)?;
        Ok(SearchSpec {
            lazy: true,
            priority: Priority::Greedy,
            open,
            preferred: arguments.take(&PREFERRED)?,
            boost: arguments.take(&BOOST)?,
            reopen_closed: arguments.take(&GREEDY_REOPEN_CLOSED)?,
            cost_type: arguments.take(&COST_TYPE)?,
            text: String::new(),
        })
    },
)
.also(&["lazy_greedy"]);

/// `lazy_wastar(eval, w, preferred, boost, reopen_closed, cost_type)`.
pub const LAZY_WASTAR: Component = Component::engine(
    "lazy_wastar",
    "lazy weighted A*: successors queued on g + w·h of the parent's h, evaluated when taken out",
    &[EVAL, WEIGHT, PREFERRED, BOOST, WEIGHTED_REOPEN_CLOSED, COST_TYPE],
    |arguments| weighted(arguments, true, &BOOST, &WEIGHTED_REOPEN_CLOSED),
);

/// A queue entry: the parent's state id and the operator to apply to it.
type Entry = (StateId, u32);

/// Runs lazy best-first search as `config` says, on `search` from `initial`.
pub fn lazy_search(
    search: &SearchTask<'_>,
    initial: State,
    config: &mut EngineConfig,
    limits: &Limits,
) -> (Outcome, Statistics) {
    let space = SearchSpace::new(search, config, limits, &initial);
    let (preferred_queues, standard_queues) =
        (0..space.open.queues()).partition(|&queue| space.open.is_preferred_only(queue));
    let mut lazy = Lazy { space, preferred_queues, standard_queues };
    let outcome = lazy.run(initial);
    (outcome, lazy.space.statistics)
}

/// Lazy search's state: the search space and which queues take only preferred successors.
struct Lazy<'a> {
    space: SearchSpace<'a, Entry>,
    preferred_queues: Vec<usize>,
    standard_queues: Vec<usize>,
}

impl Lazy<'_> {
    /// The search from `initial`, to its outcome: the initial state is visited first, then
    /// each entry taken out of the queues.
    fn run(&mut self, initial: State) -> Outcome {
        let mut pending: Option<(State, Option<Entry>)> = Some((initial, None));
        loop {
            if let Some(exceeded) = self.space.exceeded() {
                return Outcome::Limit(exceeded);
            }
            let (state, parent) = match pending.take() {
                Some(first) => first,
                None => {
                    let Some((parent, operator)) = self.space.open.pop() else { return Outcome::Unsolvable };
                    self.space.statistics.generated += 1;
                    let operator_ref = &self.space.task().operators[operator as usize];
                    let child = self.space.search.apply(operator_ref, &self.space.store.get(parent));
                    (child, Some((parent, operator)))
                }
            };
            let Some((id, g)) = self.reach(&state, parent) else { continue };
            if self.space.search.is_goal(&state) {
                return self.space.solved(id);
            }
            self.expand(id, &state, g);
        }
    }

    /// Records `state`, reached from `parent`; its id and g when it is to be expanded (it is
    /// new, or reopened because it was reached more cheaply).
    fn reach(&mut self, state: &State, parent: Option<Entry>) -> Option<(StateId, f64)> {
        let space = &mut self.space;
        let g = match parent {
            Some((p, operator)) => space.nodes[p as usize].g + space.step_cost(operator),
            None => 0.0,
        };
        let (id, new) = space.store.insert(state);
        if new {
            space.nodes.push(NodeInfo { parent, g, closed: true, dead: false });
            if let Some((p, operator)) = parent {
                for evaluator in space.config.evaluators.iter_mut() {
                    evaluator.notify_transition(p as usize, operator, state, id as usize);
                }
            }
            return Some((id, g));
        }
        let node = &mut space.nodes[id as usize];
        if node.dead || !space.config.reopen_closed || node.g <= g {
            return None;
        }
        node.g = g;
        node.parent = parent;
        space.statistics.reopened += 1;
        Some((id, g))
    }

    /// Evaluates `state` (node `id`, at cost `g`) and queues its successors with its values,
    /// unless it is a dead end.
    fn expand(&mut self, id: StateId, state: &State, g: f64) {
        let space = &mut self.space;
        space.statistics.evaluated += 1;
        if !space.evaluate(state, id) {
            space.nodes[id as usize].dead = true;
            space.statistics.dead_ends += 1;
            return;
        }
        space.note_progress();
        space.statistics.expanded += 1;
        mark_preferred(&space.evaluation.preferred, &mut space.marks);
        space.find_applicable(state);
        for index in 0..self.space.applicable.len() {
            let operator = self.space.applicable[index];
            for &queue in &self.standard_queues {
                push(&mut self.space, queue, id, operator, g);
            }
        }
        self.push_preferred(id, g);
    }

    /// Queues the preferred successors of node `id` in the preferred queues, in the order the
    /// heuristics gave them (for h_FF, the relaxed plan's order), each once. Among successors
    /// of equal key the first queued is expanded first, and the relaxed plan's order is a far
    /// better guess than operator order: on satellite it turns 5,828 expansions into 146.
    fn push_preferred(&mut self, id: StateId, g: f64) {
        let preferred = std::mem::take(&mut self.space.evaluation.preferred);
        for &operator in &preferred {
            if !std::mem::replace(&mut self.space.marks[operator as usize], false)
                || self.space.applicable.binary_search(&operator).is_err()
            {
                continue;
            }
            for &queue in &self.preferred_queues {
                push(&mut self.space, queue, id, operator, g);
            }
        }
        self.space.evaluation.preferred = preferred;
    }
}

/// Queues the successor of node `id` (at cost `g`) by `operator` in `queue`, keyed by the
/// parent's values; weighted search adds the successor's g.
fn push(space: &mut SearchSpace<'_, Entry>, queue: usize, id: StateId, operator: u32, g: f64) {
    let child_g = match space.config.priority {
        Priority::Greedy => 0.0,
        Priority::Weighted(_) => g + space.step_cost(operator),
    };
    let key = key(space.config, space.open.queues(), queue, child_g, &space.evaluation.values);
    space.open.push(queue, key, (id, operator));
}
