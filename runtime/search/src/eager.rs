//! Eager best-first search: every successor is evaluated when it is generated. Greedy (queues
//! by heuristic value), weighted A* and A* (by g + w·h) are this engine with other keys, and
//! their descriptors are here. A state reached again more cheaply gets the cheaper parent; with
//! `reopen_closed` it is expanded again (what makes A* optimal with an admissible heuristic).

use atamp_compiler::ground::GroundTask;

use crate::config::descriptor::{Component, OptionSpec};
use crate::config::options::{
    at_least_one, boost, reopen_closed, weighted, COST_TYPE, EVAL, EVALS, PREFERRED, WEIGHT,
};
use crate::config::SearchSpec;
use crate::engine::{
    clear_marks, extract_plan, key, mark_preferred, open_list, EngineConfig, Evaluation, NodeInfo, Priority,
};
use crate::limits::{LimitCheck, Limits};
use crate::plan::{Outcome, Statistics};
use crate::state::SearchTask;
use crate::state_store::{StateId, StateStore};
use crate::successor::SuccessorGenerator;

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

/// Runs eager best-first search as `config` says.
pub fn eager_search(task: &GroundTask, config: &mut EngineConfig, limits: &Limits) -> (Outcome, Statistics) {
    let mut check = LimitCheck::new(limits);
    let search = SearchTask::new(task);
    let successors = SuccessorGenerator::new(&search);
    let mut statistics = Statistics::default();
    let mut store = StateStore::new(task.facts.len());
    let mut nodes: Vec<NodeInfo> = Vec::new();
    // The evaluator values of every node, `evaluators.len()` a node: keys for reinsertion.
    let mut values: Vec<f64> = Vec::new();
    let mut open = open_list::<StateId>(config);
    let queues = open.queues();
    let mut evaluation = Evaluation::new(config);
    let mut marks = vec![false; task.operators.len()];
    let mut applicable = Vec::new();
    let width = config.evaluators.len();

    let initial = search.initial_state();
    let (root, _) = store.insert(&initial);
    for evaluator in config.evaluators.iter_mut() {
        evaluator.notify_initial(&initial);
    }
    statistics.evaluated += 1;
    if !evaluation.evaluate(&mut config.evaluators, &initial, root) {
        return (Outcome::Unsolvable, statistics);
    }
    evaluation.progressed(&config.open);
    nodes.push(NodeInfo { parent: None, g: 0.0, closed: false, dead: false });
    values.extend_from_slice(&evaluation.values);
    for queue in 0..queues {
        if !open.is_preferred_only(queue) {
            open.push(queue, key(config, queues, queue, 0.0, &evaluation.values), root);
        }
    }

    loop {
        if let Some(exceeded) = check.exceeded() {
            return (Outcome::Limit(exceeded), statistics);
        }
        let Some(id) = open.pop() else { return (Outcome::Unsolvable, statistics) };
        if nodes[id as usize].closed {
            continue;
        }
        nodes[id as usize].closed = true;
        let state = store.get(id);
        if search.is_goal(&state) {
            return (Outcome::Solved(extract_plan(task, &nodes, id)), statistics);
        }
        statistics.expanded += 1;
        // The preferred operators of this state were computed when it was evaluated; evaluate
        // again to get them back (cheaper in memory than keeping them for every open state).
        let preferred = if config.preferred.is_empty() {
            Vec::new()
        } else {
            evaluation.evaluate(&mut config.evaluators, &state, id);
            std::mem::take(&mut evaluation.preferred)
        };
        mark_preferred(&preferred, &mut marks);
        let g = nodes[id as usize].g;
        successors.applicable_into(&search, &state, &mut applicable);
        for &operator in &applicable {
            statistics.generated += 1;
            let op = &task.operators[operator as usize];
            let child = search.apply(op, &state);
            let child_g = g + config.cost_type.adjust(op.cost);
            let (child_id, new) = store.insert(&child);
            let child_values: &[f64] = if new {
                for evaluator in config.evaluators.iter_mut() {
                    evaluator.notify_transition(id as usize, operator, &child, child_id as usize);
                }
                statistics.evaluated += 1;
                let alive = evaluation.evaluate(&mut config.evaluators, &child, child_id);
                nodes.push(NodeInfo {
                    parent: Some((id, operator)),
                    g: child_g,
                    closed: false,
                    dead: !alive,
                });
                values.extend_from_slice(&evaluation.values);
                if !alive {
                    statistics.dead_ends += 1;
                    continue;
                }
                if evaluation.progressed(&config.open) && config.boost > 0 {
                    open.boost_preferred();
                }
                &evaluation.values
            } else {
                let node = &mut nodes[child_id as usize];
                if node.dead || node.g <= child_g {
                    continue;
                }
                node.g = child_g;
                node.parent = Some((id, operator));
                if !config.reopen_closed {
                    // A cheaper parent for the plan, but no second expansion.
                    if node.closed {
                        continue;
                    }
                } else if node.closed {
                    node.closed = false;
                    statistics.reopened += 1;
                }
                let start = child_id as usize * width;
                &values[start..start + width]
            };
            let is_preferred = marks[operator as usize];
            for queue in 0..queues {
                if !open.is_preferred_only(queue) || is_preferred {
                    open.push(queue, key(config, queues, queue, child_g, child_values), child_id);
                }
            }
        }
        clear_marks(&preferred, &mut marks);
    }
}
