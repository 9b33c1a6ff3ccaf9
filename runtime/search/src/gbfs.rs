//! Eager greedy best-first search on h_FF with preferred operators in a second queue that is
//! preferred (alternation with boosts, as LAMA does is the landmark slice's; here the preferred
//! queue is tried first every other expansion). Ties break by insertion order, so the search is
//! deterministic.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};
use std::time::{Duration, Instant};

use atamp_compiler::ground::GroundTask;

use crate::heuristic::FfHeuristic;
use crate::node::{extract_plan, pop_alternating, priority, Node};
use crate::state::{SearchTask, State};
use crate::successor::SuccessorGenerator;

/// A plan: operator indices into the ground task, and its cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// The operators in order.
    pub operators: Vec<u32>,
    /// The sum of their costs.
    pub cost: f64,
}

impl Plan {
    /// The plan in IPC format: one `(operator args)` a line, then `; cost = N (general cost)`.
    pub fn ipc_text(&self, task: &GroundTask) -> String {
        let mut text = String::new();
        for operator in &self.operators {
            text.push('(');
            text.push_str(&task.operators[*operator as usize].name);
            text.push_str(")\n");
        }
        text.push_str(&format!("; cost = {} (general cost)\n", self.cost));
        text
    }
}

/// Counters of a search run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Statistics {
    /// States expanded.
    pub expanded: u64,
    /// States generated (successors created, duplicates included).
    pub generated: u64,
    /// Heuristic evaluations.
    pub evaluated: u64,
}

/// How a search ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// A plan was found.
    Solved(Plan),
    /// Every reachable state was expanded (or the goal is unreachable even relaxed): no plan.
    Unsolvable,
    /// The time limit ran out.
    TimeLimit,
}

/// Runs eager GBFS with h_FF from the initial state, stopping after `time_limit`.
pub fn greedy_best_first(task: &GroundTask, time_limit: Duration) -> (Outcome, Statistics) {
    let start = Instant::now();
    let search = SearchTask::new(task);
    let successors = SuccessorGenerator::new(&search);
    let heuristic = FfHeuristic::new(task);
    let mut statistics = Statistics::default();
    let mut nodes: Vec<Node> = Vec::new();
    let mut seen: HashMap<State, usize> = HashMap::new();
    // Two queues: all states, and states reached by a preferred operator.
    let mut open: BinaryHeap<Reverse<(u64, usize)>> = BinaryHeap::new();
    let mut preferred: BinaryHeap<Reverse<(u64, usize)>> = BinaryHeap::new();
    let mut plans: Vec<Vec<u32>> = Vec::new();

    let initial = search.initial_state();
    statistics.evaluated += 1;
    let (h, helpful) = heuristic.evaluate(&initial);
    let Some(h) = h else { return (Outcome::Unsolvable, statistics) };
    seen.insert(initial.clone(), 0);
    nodes.push(Node { state: initial, parent: None });
    plans.push(helpful);
    open.push(Reverse((priority(h), 0)));

    let mut turn = 0u64;
    loop {
        // Checked every expansion: one expansion can evaluate thousands of successors.
        if start.elapsed() > time_limit {
            return (Outcome::TimeLimit, statistics);
        }
        turn += 1;
        let next = pop_alternating(turn, &mut open, &mut preferred);
        let Some(Reverse((_, index))) = next else { return (Outcome::Unsolvable, statistics) };
        let state = nodes[index].state.clone();
        if search.is_goal(&state) {
            return (Outcome::Solved(extract_plan(task, &nodes, index)), statistics);
        }
        statistics.expanded += 1;
        let helpful = std::mem::take(&mut plans[index]);
        for operator in successors.applicable(&search, &state) {
            statistics.generated += 1;
            let op = &task.operators[operator as usize];
            let child = search.apply(op, &state);
            if seen.contains_key(&child) {
                continue;
            }
            statistics.evaluated += 1;
            let (h, child_helpful) = heuristic.evaluate(&child);
            let id = nodes.len();
            seen.insert(child.clone(), id);
            nodes.push(Node { state: child, parent: Some((index, operator)) });
            plans.push(child_helpful);
            let Some(h) = h else { continue };
            open.push(Reverse((priority(h), id)));
            if helpful.contains(&operator) {
                preferred.push(Reverse((priority(h), id)));
            }
        }
    }
}
