//! A*: eager best-first search on g + h with reopening of states reached more cheaply. With an
//! admissible heuristic (blind, h_max) its plans are optimal. Ties break on smaller h, then by
//! insertion order, so the search is deterministic.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};
use std::time::{Duration, Instant};

use atamp_compiler::ground::GroundTask;

use crate::gbfs::{Outcome, Statistics};
use crate::heuristic::admissible::Heuristic;
use crate::node::{extract_plan, priority, Node};
use crate::state::{SearchTask, State};
use crate::successor::SuccessorGenerator;

/// Runs A* with `heuristic`, stopping after `time_limit`.
pub fn astar(task: &GroundTask, heuristic: &dyn Heuristic, time_limit: Duration) -> (Outcome, Statistics) {
    let start = Instant::now();
    let search = SearchTask::new(task);
    let successors = SuccessorGenerator::new(&search);
    let mut statistics = Statistics::default();
    let mut nodes: Vec<Node> = Vec::new();
    let mut best: HashMap<State, usize> = HashMap::new();
    let mut heuristic_of: Vec<f64> = Vec::new();
    let mut g_of: Vec<f64> = Vec::new();
    let mut open: BinaryHeap<Reverse<(u64, u64, u64, usize)>> = BinaryHeap::new();
    let mut counter = 0u64;

    let initial = search.initial_state();
    statistics.evaluated += 1;
    let Some(h) = heuristic.value(&initial) else { return (Outcome::Unsolvable, statistics) };
    best.insert(initial.clone(), 0);
    nodes.push(Node { state: initial, parent: None });
    g_of.push(0.0);
    heuristic_of.push(h);
    open.push(Reverse((priority(h), priority(h), counter, 0)));
    while let Some(Reverse((f, _, _, index))) = open.pop() {
        if start.elapsed() > time_limit {
            return (Outcome::TimeLimit, statistics);
        }
        // Skip entries made stale by a cheaper path to the same node.
        if f != priority(g_of[index] + heuristic_of[index]) {
            continue;
        }
        let state = nodes[index].state.clone();
        if search.is_goal(&state) {
            return (Outcome::Solved(extract_plan(task, &nodes, index)), statistics);
        }
        statistics.expanded += 1;
        for operator in successors.applicable(&search, &state) {
            statistics.generated += 1;
            let op = &task.operators[operator as usize];
            let child = search.apply(op, &state);
            let g = g_of[index] + op.cost;
            let child_index = match best.get(&child) {
                Some(&existing) if g_of[existing] <= g => continue,
                Some(&existing) => {
                    // Reopen: a cheaper path to a state seen before.
                    g_of[existing] = g;
                    nodes[existing].parent = Some((index, operator));
                    existing
                }
                None => {
                    statistics.evaluated += 1;
                    let Some(h) = heuristic.value(&child) else { continue };
                    let id = nodes.len();
                    best.insert(child.clone(), id);
                    nodes.push(Node { state: child, parent: Some((index, operator)) });
                    g_of.push(g);
                    heuristic_of.push(h);
                    id
                }
            };
            counter += 1;
            let h = heuristic_of[child_index];
            open.push(Reverse((priority(g + h), priority(h), counter, child_index)));
        }
    }
    (Outcome::Unsolvable, statistics)
}
