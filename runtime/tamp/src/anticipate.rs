//! The exact anticipatory planning cost of a state, the label `atamp datagen` computes for the
//! estimator to learn: V_AP(s) = Σ_τ P(τ) · V_τ(s), where V_τ(s) is the cheapest of K candidate
//! plans of task τ solved from s (the paper's training-data definition), and a task that no
//! candidate plans counts at a penalty. Every random choice flows from seeds, so a state's label
//! depends on its seeds only, never on which thread or run computes it.

use serde::{Deserialize, Serialize};

use atamp_keys::derive_seed;

use crate::decide::cheapest_checked;
use crate::error::TampError;
use crate::refine::Planner;
use crate::state::Situation;
use crate::task::instances;

/// Candidate plans per task when none is asked for: the paper's V_τ is the best of ten.
pub const DEFAULT_CANDIDATES: usize = 10;
/// What a task without a plan costs when no penalty is asked for.
pub const DEFAULT_PENALTY: f64 = 1000.0;

/// How a label solves each task of the distribution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Labelling {
    /// Candidate plans per task; the cheapest is the task's cost.
    pub candidates: usize,
    /// Further rounds of as many fresh candidates for a task none of whose candidates found a
    /// plan, before it counts at the penalty. A candidate that exhausts its skeletons on a hard
    /// state is a draw of the sampler, not a verdict on the state: counting it at the penalty
    /// would make the label mostly the luck of a few candidates.
    pub retries: usize,
    /// The cost of a task without a plan after every round.
    pub penalty: f64,
}

/// One task's part of a label.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskCost {
    /// The task, `(reach b3)`.
    pub task: String,
    /// Its probability under the distribution.
    pub probability: f64,
    /// The cheapest plan's cost among the candidates, if any found one.
    pub cost: Option<f64>,
}

/// A state's label: the anticipatory cost and the task costs it sums.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Σ over the distribution's instances of P(τ) × (V_τ, or the penalty where there is none).
    pub v_ap: f64,
    /// Each instance's probability and best cost, in [`instances`] order.
    pub tasks: Vec<TaskCost>,
}

/// The exact anticipatory cost of `situation`: every instance of the model's task distribution
/// is solved `labelling.candidates` times and its cheapest plan kept. Instance `i` decides with
/// the seed `derive_seed(seed, i)`, and its candidates with the seeds [`crate::decide::best_of`]
/// derives from that; retry round `r` (from 1) with `derive_seed(derive_seed(seed, i), r)`.
/// Plans are costed on their checks ([`cheapest_checked`]): arm paths, which change no cost, are
/// not planned for a label. Probabilities are the instances' weights divided by their sum; a
/// task that no round plans is recorded with `cost: None` and counts at the penalty.
pub fn exact_vap(
    planner: &mut Planner<'_>,
    situation: &Situation,
    labelling: &Labelling,
    seed: u64,
) -> Result<Label, TampError> {
    let model = planner.model();
    let weighted = instances(model)?;
    let total: f64 = weighted.iter().map(|(_, weight)| *weight).sum();
    let proper = weighted.iter().all(|(_, weight)| weight.is_finite() && *weight >= 0.0);
    if weighted.is_empty() || !proper || !(total.is_finite() && total > 0.0) {
        return Err(TampError::model(
            format!("the task distribution of domain `{}` has no instances to weigh", model.domain.name),
            "give its tasks positive weights and objects of the scene to range over",
        ));
    }
    let mut label = Label { v_ap: 0.0, tasks: Vec::with_capacity(weighted.len()) };
    for (index, (instance, weight)) in weighted.iter().enumerate() {
        let probability = weight / total;
        let instance_seed = derive_seed(seed, index as u64);
        let mut cost = cheapest_checked(planner, situation, instance, instance_seed, labelling.candidates)?;
        for round in 1..=labelling.retries as u64 {
            if cost.is_some() {
                break;
            }
            let round_seed = derive_seed(instance_seed, round);
            cost = cheapest_checked(planner, situation, instance, round_seed, labelling.candidates)?;
        }
        label.v_ap += probability * cost.unwrap_or(labelling.penalty);
        label.tasks.push(TaskCost { task: instance.describe(model), probability, cost });
    }
    Ok(label)
}
