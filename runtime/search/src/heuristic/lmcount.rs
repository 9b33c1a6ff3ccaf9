//! The landmark-count heuristic (Richter & Westphal 2010, LAMA's), with landmark status as Fast
//! Downward's `landmark_sum` keeps it: each search node has its *past* landmarks (true in some
//! state on the path to it) and its *future* ones (that must be true again, or for the first
//! time, on the way to the goal); the estimate is the cost of the future ones. A landmark is
//! future when it is not past, stays future until a state makes it true, and becomes future
//! again when it is a goal that no longer holds, or when it is false now and ordered greedy-
//! necessarily before a landmark not yet past; a landmark ordered reasonably after one not yet
//! past is future too (at the start, a true landmark only when that one is false). With `pref=true`, the achievers of landmarks not
//! yet past are preferred operators.

use atamp_compiler::ground::{FactId, GroundTask};

use super::landmarks::LandmarkGraph;
use crate::config::descriptor::Component;
use crate::config::descriptor::{OptionSpec, OptionType};
use crate::config::options::COST_TYPE;
use crate::config::HeuristicOptions;
use crate::evaluator::{CostType, Evaluator};
use crate::state::State;

/// `pref`: whether the landmark count offers preferred operators. Off by default, as Fast
/// Downward's `landmark_sum` and its `lama-first`, whose only preferred operators are h_FF's.
const PREF: OptionSpec = OptionSpec {
    name: "pref",
    kind: OptionType::Bool,
    default: Some("false"),
    doc: "offer the achievers of landmarks not reached yet as preferred operators",
};

/// `lmcount(cost_type, pref)`.
pub const LMCOUNT: Component = Component::heuristic(
    "lmcount",
    "the landmark count: landmarks (RHW-style, by backchaining from the goal) not yet reached \
     or needed again; with pref=true, achievers of unreached landmarks are preferred",
    &[COST_TYPE, PREF],
    |arguments| {
        let cost_type = arguments.take(&COST_TYPE)?;
        let preferred = arguments.take(&PREF)?;
        Ok(arguments.heuristic(LandmarkCountOptions { cost_type, preferred }))
    },
)
.also(&["landmark_sum", "lm_count"]);

/// The options of `lmcount()`.
#[derive(Debug, PartialEq)]
pub struct LandmarkCountOptions {
    /// How a landmark's cheapest achiever's cost counts.
    pub cost_type: CostType,
    /// Whether it offers preferred operators.
    pub preferred: bool,
}

impl HeuristicOptions for LandmarkCountOptions {
    fn build(&self, task: &GroundTask, initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(LandmarkCount::new(task, initial, self.cost_type, self.preferred))
    }

    // A reached landmark can be needed again, and the costs are not partitioned.
    fn admissible(&self) -> bool {
        false
    }
}

/// h_LM.
pub struct LandmarkCount {
    graph: LandmarkGraph,
    costs: Vec<f64>,
    words: usize,
    /// Each node's past landmarks, then its future ones, `words` words each.
    status: Vec<u64>,
    /// Whether evaluation offers preferred operators.
    preferred: bool,
}

/// Whether bit `index` is set in `bits`.
fn bit(bits: &[u64], index: usize) -> bool {
    bits[index / 64] >> (index % 64) & 1 == 1
}

/// Sets bit `index` in `bits`.
fn set_bit(bits: &mut [u64], index: usize) {
    bits[index / 64] |= 1 << (index % 64);
}

impl LandmarkCount {
    /// h_LM for `task` searched from the facts `initial`, with RHW-style landmarks; a landmark
    /// costs its cheapest achiever's cost counted as `cost_type` says. With `preferred`, the
    /// achievers of landmarks not yet past are preferred operators.
    pub fn new(task: &GroundTask, initial: &[FactId], cost_type: CostType, preferred: bool) -> LandmarkCount {
        let graph = LandmarkGraph::generate(task, initial);
        let costs = graph
            .landmarks
            .iter()
            .map(|landmark| {
                let cheapest = landmark
                    .achievers
                    .iter()
                    .map(|&o| cost_type.adjust(task.operators[o as usize].cost))
                    .fold(f64::INFINITY, f64::min);
                // Facts reached by axioms only have no achieving operator: they cost nothing.
                if cheapest.is_finite() {
                    cheapest
                } else {
                    0.0
                }
            })
            .collect();
        let words = graph.landmarks.len().div_ceil(64).max(1);
        LandmarkCount { graph, costs, words, status: Vec::new(), preferred }
    }

    /// The landmark graph.
    pub fn graph(&self) -> &LandmarkGraph {
        &self.graph
    }

    /// The past and future landmarks of `node`, allocated when first asked for.
    fn status_of(&mut self, node: usize) -> &mut [u64] {
        let width = 2 * self.words;
        let end = (node + 1) * width;
        if self.status.len() < end {
            self.status.resize(end, 0);
        }
        &mut self.status[node * width..end]
    }

    /// Which landmarks hold in `state`.
    fn holding(&self, state: &State) -> Vec<bool> {
        self.graph.landmarks.iter().map(|l| l.holds_in(state)).collect()
    }

    /// The status of a start: its true landmarks past, the others future, and so are true ones
    /// with a landmark ordered reasonably before them that is false at the start. One that is
    /// true is past already, which satisfies the ordering, as Fast Downward's count has it (4,
    /// not 5, on an elevator whose "not boarded" and "not served" both hold at the start).
    fn notify_initial_at(&mut self, state: &State, node: usize) {
        let holding = self.holding(state);
        let words = self.words;
        let waiting: Vec<bool> = self
            .graph
            .landmarks
            .iter()
            .map(|l| l.reasonable_parents.iter().any(|&p| !holding[p as usize]))
            .collect();
        let status = self.status_of(node);
        status.fill(0);
        for (index, holds) in holding.into_iter().enumerate() {
            if holds {
                set_bit(&mut status[..words], index);
            }
            if !holds || waiting[index] {
                set_bit(&mut status[words..], index);
            }
        }
    }
}

impl Evaluator for LandmarkCount {
    fn notify_initial(&mut self, state: &State) {
        self.notify_initial_at(state, 0);
    }

    fn notify_transition(&mut self, parent: usize, _operator: u32, state: &State, node: usize) {
        let words = self.words;
        let holding = self.holding(state);
        let from = &self.status[parent * 2 * words..(parent + 1) * 2 * words];
        let (parent_past, parent_future) = from.split_at(words);
        let mut past = parent_past.to_vec();
        let mut future = vec![0u64; words];
        for (index, landmark) in self.graph.landmarks.iter().enumerate() {
            if holding[index] {
                set_bit(&mut past, index);
            } else if bit(parent_future, index) || landmark.is_goal {
                set_bit(&mut future, index);
            }
        }
        for (head, landmark) in self.graph.landmarks.iter().enumerate() {
            if bit(&past, head) {
                continue;
            }
            for &tail in &landmark.parents {
                if !holding[tail as usize] {
                    set_bit(&mut future, tail as usize);
                }
            }
        }
        // A landmark reasonably after one not yet past must be made true (again) after it.
        for (head, landmark) in self.graph.landmarks.iter().enumerate() {
            if landmark.reasonable_parents.iter().any(|&tail| !bit(&past, tail as usize)) {
                set_bit(&mut future, head);
            }
        }
        let status = self.status_of(node);
        status[..words].copy_from_slice(&past);
        status[words..].copy_from_slice(&future);
    }

    fn evaluate(&mut self, state: &State, node: usize, preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        let words = self.words;
        if self.status.len() < (node + 1) * 2 * words {
            // Not told how the state was reached (a search that does not notify): count from it.
            self.notify_initial_at(state, node);
        }
        let status = &self.status[node * 2 * words..(node + 1) * 2 * words];
        let (past, future) = status.split_at(words);
        let mut value = 0.0;
        let mut preferred = preferred.filter(|_| self.preferred);
        for (index, landmark) in self.graph.landmarks.iter().enumerate() {
            if !bit(past, index) {
                if let Some(preferred) = preferred.as_deref_mut() {
                    preferred.extend(&landmark.achievers);
                }
            }
            if bit(future, index) {
                value += self.costs[index];
            }
        }
        Some(value)
    }
}
