//! Lazy greedy best-first search on h_FF with preferred operators, as LAMA's first iteration
//! searches: a successor enters the queues with its parent's heuristic value and is evaluated
//! only when it is taken out, so each expansion costs one evaluation instead of one per
//! successor. Preferred successors also enter a second queue, taken every other time. Ties break
//! by insertion order, so the search is deterministic.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};
use std::time::{Duration, Instant};

use atamp_compiler::ground::GroundTask;

use crate::gbfs::{Outcome, Statistics};
use crate::heuristic::FfHeuristic;
use crate::node::{extract_plan, pop_alternating, priority, Node};
use crate::state::{SearchTask, State};
use crate::successor::SuccessorGenerator;

/// A queue entry: parent's heuristic value, insertion counter, parent node, operator.
type Entry = Reverse<(u64, u64, usize, u32)>;

/// Runs lazy GBFS with h_FF from the initial state, stopping after `time_limit`.
pub fn lazy_greedy_best_first(task: &GroundTask, time_limit: Duration) -> (Outcome, Statistics) {
    let start = Instant::now();
    let search = SearchTask::new(task);
    let successors = SuccessorGenerator::new(&search);
    let heuristic = FfHeuristic::new(task);
    let mut statistics = Statistics::default();
    let mut nodes: Vec<Node> = Vec::new();
    let mut closed: HashSet<State> = HashSet::new();
    let mut open: BinaryHeap<Entry> = BinaryHeap::new();
    let mut preferred: BinaryHeap<Entry> = BinaryHeap::new();
    let mut counter = 0u64;

    let initial = search.initial_state();
    let mut pending = Some((initial, None::<(usize, u32)>));
    let mut turn = 0u64;
    loop {
        if start.elapsed() > time_limit {
            return (Outcome::TimeLimit, statistics);
        }
        let (state, parent) = match pending.take() {
            Some(first) => first,
            None => {
                turn += 1;
                let next = pop_alternating(turn, &mut open, &mut preferred);
                let Some(Reverse((_, _, parent, operator))) = next else {
                    return (Outcome::Unsolvable, statistics);
                };
                statistics.generated += 1;
                let child = search.apply(&task.operators[operator as usize], &nodes[parent].state);
                (child, Some((parent, operator)))
            }
        };
        if closed.contains(&state) {
            continue;
        }
        closed.insert(state.clone());
        let index = nodes.len();
        nodes.push(Node { state: state.clone(), parent });
        if search.is_goal(&state) {
            return (Outcome::Solved(extract_plan(task, &nodes, index)), statistics);
        }
        statistics.evaluated += 1;
        let (h, helpful) = heuristic.evaluate(&state);
        let Some(h) = h else { continue };
        statistics.expanded += 1;
        let key = priority(h);
        let applicable = successors.applicable(&search, &state);
        // Preferred successors first, so that among equal values they are tried first.
        let (first, rest): (Vec<u32>, Vec<u32>) = applicable.into_iter().partition(|o| helpful.contains(o));
        for operator in first.iter().chain(&rest) {
            counter += 1;
            open.push(Reverse((key, counter, index, *operator)));
        }
        for operator in first {
            counter += 1;
            preferred.push(Reverse((key, counter, index, operator)));
        }
    }
}
