//! The landmark-count heuristic (Richter & Westphal 2010, LAMA's): the cost of the landmarks a
//! state has not reached yet, plus those it reached but needs again (goals that no longer hold,
//! and landmarks false now that must hold right before one not reached). Which landmarks a
//! state has reached depends on the path to it: a landmark is reached when it is true in a
//! state whose parent had reached all landmarks ordered before it. Preferred operators are the
//! achievers of landmarks not reached yet.

use atamp_compiler::ground::{FactId, GroundTask};

use super::landmarks::LandmarkGraph;
use crate::config::descriptor::Component;
use crate::config::options::COST_TYPE;
use crate::config::HeuristicOptions;
use crate::evaluator::{CostType, Evaluator};
use crate::state::State;

/// `lmcount(cost_type)`.
pub const LMCOUNT: Component = Component::heuristic(
    "lmcount",
    "the landmark count: landmarks (RHW-style, by backchaining from the goal) not yet reached \
     or needed again; achievers of unreached landmarks are preferred",
    &[COST_TYPE],
    |arguments| {
        let cost_type = arguments.take(&COST_TYPE)?;
        Ok(arguments.heuristic(LandmarkCountOptions { cost_type }))
    },
)
.also(&["landmark_sum", "lm_count"]);

/// The options of `lmcount()`.
#[derive(Debug, PartialEq)]
pub struct LandmarkCountOptions {
    /// How a landmark's cheapest achiever's cost counts.
    pub cost_type: CostType,
}

impl HeuristicOptions for LandmarkCountOptions {
    fn build(&self, task: &GroundTask, initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(LandmarkCount::new(task, initial, self.cost_type))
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
    /// The landmarks each node has reached, `words` words a node.
    reached: Vec<u64>,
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
    /// costs its cheapest achiever's cost counted as `cost_type` says.
    pub fn new(task: &GroundTask, initial: &[FactId], cost_type: CostType) -> LandmarkCount {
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
        LandmarkCount { graph, costs, words, reached: Vec::new() }
    }

    /// The landmark graph.
    pub fn graph(&self) -> &LandmarkGraph {
        &self.graph
    }

    /// The reached set of `node`, allocated when first asked for.
    fn reached_of(&mut self, node: usize) -> &mut [u64] {
        let end = (node + 1) * self.words;
        if self.reached.len() < end {
            self.reached.resize(end, 0);
        }
        &mut self.reached[node * self.words..end]
    }

    /// Records `state`'s true landmarks as the reached set of `node`.
    fn notify_initial_at(&mut self, state: &State, node: usize) {
        let true_now: Vec<usize> =
            (0..self.graph.landmarks.len()).filter(|&l| self.graph.landmarks[l].holds_in(state)).collect();
        let reached = self.reached_of(node);
        for landmark in true_now {
            set_bit(reached, landmark);
        }
    }
}

impl Evaluator for LandmarkCount {
    fn notify_initial(&mut self, state: &State) {
        self.notify_initial_at(state, 0);
    }

    fn notify_transition(&mut self, parent: usize, _operator: u32, state: &State, node: usize) {
        let words = self.words;
        let mut reached = self.reached[parent * words..(parent + 1) * words].to_vec();
        for (index, landmark) in self.graph.landmarks.iter().enumerate() {
            if bit(&reached, index) {
                continue;
            }
            let parents_reached =
                landmark.parents.iter().all(|&p| bit(&self.reached[parent * words..], p as usize));
            if parents_reached && landmark.holds_in(state) {
                set_bit(&mut reached, index);
            }
        }
        self.reached_of(node).copy_from_slice(&reached);
    }

    fn evaluate(&mut self, state: &State, node: usize, preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        let words = self.words;
        if self.reached.len() < (node + 1) * words {
            // Not told how the state was reached (a search that does not notify): count from it.
            self.notify_initial_at(state, node);
        }
        let reached = &self.reached[node * words..(node + 1) * words];
        let mut value = 0.0;
        let mut preferred = preferred;
        for (index, landmark) in self.graph.landmarks.iter().enumerate() {
            let needed = if !bit(reached, index) {
                if let Some(preferred) = preferred.as_deref_mut() {
                    preferred.extend(&landmark.achievers);
                }
                true
            } else if landmark.holds_in(state) {
                false
            } else {
                landmark.is_goal || landmark.children.iter().any(|&c| !bit(reached, c as usize))
            };
            if needed {
                value += self.costs[index];
            }
        }
        Some(value)
    }
}
