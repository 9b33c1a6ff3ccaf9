//! Labelling a dataset: each state's seeds, how states are cut into parts, and a part labelled
//! state by state with the exact anticipatory cost ([`atamp_tamp::anticipate::exact_vap`]).

use std::ops::Range;

use atamp_keys::derive_seed;
use atamp_tamp::anticipate::{exact_vap, Labelling};
use atamp_tamp::generate::generate;
use atamp_tamp::{Planner, TampError};

use crate::dataset::{DatasetPart, Record, DATASET_VERSION};
use crate::error::ExperimentError;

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
    /// Further rounds of candidates for a task none of whose candidates found a plan.
    pub retries: usize,
    /// The cost of a task without a plan.
    pub penalty: f64,
}

impl DatasetSpec {
    /// How each state's label solves its tasks.
    pub fn labelling(&self) -> Labelling {
        Labelling { candidates: self.candidates, retries: self.retries, penalty: self.penalty }
    }

    /// Checks the numbers as `atamp datagen` takes them (and `threads`, its `--threads`): every
    /// count at least 1, a finite penalty.
    pub fn check(&self, threads: Option<usize>) -> Result<(), ExperimentError> {
        let argument = |message: String, help: &str| {
            Err(ExperimentError::bad_input("atamp::datagen::argument", message, help))
        };
        let positive = [
            ("--states", self.states, "label at least one state: `--states 1000`"),
            ("--part-size", self.part_size, "give parts at least one state: `--part-size 100`"),
            ("--candidates", self.candidates as u64, "solve each task at least once: `--candidates 10`"),
            (
                "--threads",
                threads.map_or(1, |t| t as u64),
                "leave it out to use every core, or give `--threads 1`",
            ),
        ];
        for (flag, value, help) in positive {
            if value == 0 {
                return argument(format!("`{flag}` must be at least 1"), help);
            }
        }
        if !self.penalty.is_finite() {
            return argument(
                format!("`--penalty` must be a finite number, not `{}`", self.penalty),
                "give a cost well above any plan's: `--penalty 1000`",
            );
        }
        Ok(())
    }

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
    let label = exact_vap(planner, &situation, &spec.labelling(), seeds.planner)?;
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
