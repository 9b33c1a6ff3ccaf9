//! Lazy best-first search, as LAMA's first iteration searches: a successor enters the queues
//! with its parent's heuristic values and is evaluated only when it is taken out, so each
//! expansion costs one evaluation instead of one per successor. Preferred successors also enter
//! the preferred-only queues, which progress boosts, in the order the heuristics listed them.
//! The lazy engines' descriptors are here.

use atamp_compiler::ground::GroundTask;

use crate::config::descriptor::{Component, OptionSpec};
use crate::config::options::{
    at_least_one, boost, reopen_closed, weighted, COST_TYPE, EVAL, EVALS, PREFERRED, WEIGHT,
};
use crate::config::SearchSpec;
use crate::engine::{
    extract_plan, key, mark_preferred, open_list, EngineConfig, Evaluation, NodeInfo, Priority,
};
use crate::limits::{LimitCheck, Limits};
use crate::plan::{Outcome, Statistics};
use crate::state::SearchTask;
use crate::state_store::{StateId, StateStore};
use crate::successor::SuccessorGenerator;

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

/// Runs lazy best-first search as `config` says.
pub fn lazy_search(task: &GroundTask, config: &mut EngineConfig, limits: &Limits) -> (Outcome, Statistics) {
    let mut check = LimitCheck::new(limits);
    let search = SearchTask::new(task);
    let successors = SuccessorGenerator::new(&search);
    let mut statistics = Statistics::default();
    let mut store = StateStore::new(task.facts.len());
    let mut nodes: Vec<NodeInfo> = Vec::new();
    let mut open = open_list::<Entry>(config);
    let queues = open.queues();
    let (preferred_queues, standard_queues): (Vec<usize>, Vec<usize>) =
        (0..queues).partition(|&queue| open.is_preferred_only(queue));
    let mut evaluation = Evaluation::new(config);
    let mut marks = vec![false; task.operators.len()];
    let mut applicable = Vec::new();

    let initial = search.initial_state();
    for evaluator in config.evaluators.iter_mut() {
        evaluator.notify_initial(&initial);
    }
    let mut pending: Option<(crate::state::State, Option<Entry>)> = Some((initial, None));
    loop {
        if let Some(exceeded) = check.exceeded() {
            return (Outcome::Limit(exceeded), statistics);
        }
        let (state, parent) = match pending.take() {
            Some(first) => first,
            None => {
                let Some((parent, operator)) = open.pop() else { return (Outcome::Unsolvable, statistics) };
                statistics.generated += 1;
                let child = search.apply(&task.operators[operator as usize], &store.get(parent));
                (child, Some((parent, operator)))
            }
        };
        let g = match parent {
            Some((p, operator)) => {
                nodes[p as usize].g + config.cost_type.adjust(task.operators[operator as usize].cost)
            }
            None => 0.0,
        };
        let (id, new) = store.insert(&state);
        if new {
            nodes.push(NodeInfo { parent, g, closed: true, dead: false });
            if let Some((p, operator)) = parent {
                for evaluator in config.evaluators.iter_mut() {
                    evaluator.notify_transition(p as usize, operator, &state, id as usize);
                }
            }
        } else {
            let node = &mut nodes[id as usize];
            if node.dead || !config.reopen_closed || node.g <= g {
                continue;
            }
            node.g = g;
            node.parent = parent;
            statistics.reopened += 1;
        }
        if search.is_goal(&state) {
            return (Outcome::Solved(extract_plan(task, &nodes, id)), statistics);
        }
        statistics.evaluated += 1;
        if !evaluation.evaluate(&mut config.evaluators, &state, id) {
            nodes[id as usize].dead = true;
            statistics.dead_ends += 1;
            continue;
        }
        if evaluation.progressed(&config.open) && config.boost > 0 {
            open.boost_preferred();
        }
        statistics.expanded += 1;
        mark_preferred(&evaluation.preferred, &mut marks);
        successors.applicable_into(&search, &state, &mut applicable);
        // Keys come from the parent's values; weighted search adds the successor's g.
        let child_key = |queue: usize, operator: u32| {
            let child_g = match config.priority {
                Priority::Greedy => 0.0,
                Priority::Weighted(_) => g + config.cost_type.adjust(task.operators[operator as usize].cost),
            };
            key(config, queues, queue, child_g, &evaluation.values)
        };
        for &operator in &applicable {
            for &queue in &standard_queues {
                open.push(queue, child_key(queue, operator), (id, operator));
            }
        }
        // Preferred successors enter the preferred queues in the order the heuristics gave
        // them (for h_FF, the relaxed plan's order), each once. Among successors of equal key
        // the first queued is expanded first, and the relaxed plan's order is a far better
        // guess than operator order: on satellite it turns 5,828 expansions into 146.
        for &operator in &evaluation.preferred {
            if !std::mem::replace(&mut marks[operator as usize], false)
                || applicable.binary_search(&operator).is_err()
            {
                continue;
            }
            for &queue in &preferred_queues {
                open.push(queue, child_key(queue, operator), (id, operator));
            }
        }
    }
}
