//! The exact anticipatory planning cost of a state, the label `atamp datagen` computes for the
//! estimator to learn: V_AP(s) = Σ_τ P(τ) · V_τ(s), where V_τ(s) is the cheapest of K candidate
//! plans of task τ solved from s (the paper's training-data definition), and a task that no
//! candidate plans counts at a penalty. Every random choice flows from seeds, so a state's label
//! depends on its seeds only, never on which thread or run computes it.

use std::ops::Range;

use atamp_keys::derive_seed;

use crate::dataset::{DatasetPart, Record, TaskCost, DATASET_VERSION};
use crate::decide::best_of;
use crate::error::TampError;
use crate::generate::generate;
use crate::refine::Planner;
use crate::state::Situation;
use crate::task::instances;

/// Candidate plans per task when none is asked for: the paper's V_τ is the best of ten.
pub const DEFAULT_CANDIDATES: usize = 10;
/// What a task without a plan costs when no penalty is asked for.
pub const DEFAULT_PENALTY: f64 = 1000.0;

/// A state's label: the anticipatory cost and the task costs it sums.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Σ over the distribution's instances of P(τ) × (V_τ, or the penalty where there is none).
    pub v_ap: f64,
    /// Each instance's probability and best cost, in [`instances`] order.
    pub tasks: Vec<TaskCost>,
}

/// The exact anticipatory cost of `situation`: every instance of the model's task distribution
/// is solved `candidates` times and its cheapest plan kept. Instance `i` decides with the seed
/// `derive_seed(seed, i)`, and its candidates with the seeds [`best_of`] derives from that.
/// Probabilities are the instances' weights divided by their sum; a task that no candidate plans
/// is recorded with `cost: None` and counts at `penalty`.
pub fn exact_vap(
    planner: &mut Planner<'_>,
    situation: &Situation,
    candidates: usize,
    seed: u64,
    penalty: f64,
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
        let decision = best_of(planner, situation, instance, derive_seed(seed, index as u64), candidates)?;
        let cost = decision.best.map(|plan| plan.cost);
        label.v_ap += probability * cost.unwrap_or(penalty);
        label.tasks.push(TaskCost { task: instance.describe(model), probability, cost });
    }
    Ok(label)
}

/// The seeds of one state of a dataset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateSeeds {
    /// The random scene's seed.
    pub scene: u64,
    /// The seed [`exact_vap`] labels it with.
    pub planner: u64,
}

/// State `state` of a dataset seeded `seed` draws its scene with `derive_seed(seed, 2·state)`
/// and is labelled with `derive_seed(seed, 2·state + 1)`: two independent streams per state,
/// whatever order states are computed in.
pub fn state_seeds(seed: u64, state: u64) -> StateSeeds {
    let even = state.wrapping_mul(2);
    StateSeeds { scene: derive_seed(seed, even), planner: derive_seed(seed, even.wrapping_add(1)) }
}

/// What a dataset is: how many states, how they are cut into parts, and how they are labelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DatasetSpec {
    /// States `0..states`.
    pub states: u64,
    /// States per part; the last part holds what remains.
    pub part_size: u64,
    /// The dataset's seed, from which every state's seeds derive.
    pub seed: u64,
    /// Candidate plans per task.
    pub candidates: usize,
    /// The cost of a task without a plan.
    pub penalty: f64,
}

impl DatasetSpec {
    /// How many parts the states fill.
    pub fn parts(&self) -> u64 {
        self.states.div_ceil(self.part_size.max(1))
    }

    /// The states of part `index`.
    pub fn part_states(&self, index: u64) -> Range<u64> {
        let size = self.part_size.max(1);
        let start = index.saturating_mul(size).min(self.states);
        start..start.saturating_add(size).min(self.states)
    }
}

/// Labels state `state` of `spec`: its random scene, its values and its exact anticipatory cost.
pub fn label_state(planner: &mut Planner<'_>, spec: &DatasetSpec, state: u64) -> Result<Record, TampError> {
    let model = planner.model();
    let seeds = state_seeds(spec.seed, state);
    let situation = generate(model, seeds.scene, &planner.options().settings)?;
    let label = exact_vap(planner, &situation, spec.candidates, seeds.planner, spec.penalty)?;
    Ok(Record {
        state,
        scene_seed: seeds.scene,
        values: situation.state.named(model),
        v_ap: label.v_ap,
        tasks: label.tasks,
    })
}

/// Labels every state of part `index`, in order, calling `on_state` after each one.
pub fn label_part(
    planner: &mut Planner<'_>,
    spec: &DatasetSpec,
    index: u64,
    mut on_state: impl FnMut(),
) -> Result<DatasetPart, TampError> {
    let model = planner.model();
    let mut records = Vec::new();
    for state in spec.part_states(index) {
        records.push(label_state(planner, spec, state)?);
        on_state();
    }
    Ok(DatasetPart {
        version: DATASET_VERSION,
        domain: model.domain.name.clone(),
        scene: model.scene.name.clone(),
        index,
        records,
    })
}
