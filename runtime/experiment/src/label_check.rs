//! Labels as decisions: a dataset's label takes each task's cost as the best of its `candidates`
//! plans (10 by default), while a decision picks the best of the evaluation's 100. This check
//! labels the dataset's first states again with the decisions' candidates, from the same seeds
//! (so the same scenes and planner streams), and measures how far the two labellings lie
//! apart against the labels' spread. A gap of a tenth of the standard deviation or more means
//! the dataset should be labelled as decisions are.

use std::path::Path;

use atamp_tamp::Model;
use serde::{Deserialize, Serialize};

use crate::datagen::{self, Shard};
use crate::dataset::DatasetPart;
use crate::error::ExperimentError;
use crate::label::DatasetSpec;
use crate::training_set::read_parts;

/// The share of the labels' standard deviation below which 10-candidate labels may stand in for
/// decisions' (the rule).
pub const TOLERATED_SHARE: f64 = 0.1;

/// What the check found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LabelCheck {
    /// States labelled both ways.
    pub states: u64,
    /// Candidates per task of the dataset's labels.
    pub dataset_candidates: usize,
    /// Candidates per task of the check's labels (the decisions').
    pub check_candidates: usize,
    /// Mean absolute difference of the two labels of a state.
    pub mae: f64,
    /// Mean of the dataset's labels over the checked states.
    pub dataset_mean: f64,
    /// Mean of the check's labels over them.
    pub check_mean: f64,
    /// Standard deviation of every label of the dataset.
    pub label_std: f64,
}

impl LabelCheck {
    /// The gap as a share of the labels' standard deviation.
    pub fn share(&self) -> f64 {
        if self.label_std > 0.0 {
            self.mae / self.label_std
        } else {
            0.0
        }
    }

    /// Whether the dataset's labels may stand in for decisions'.
    pub fn within_tolerance(&self) -> bool {
        self.share() < TOLERATED_SHARE
    }
}

/// Which states to label again, how, and where.
pub struct CheckSpec<'a> {
    /// The spec the dataset was made with.
    pub dataset: &'a DatasetSpec,
    /// The dataset's folder.
    pub data: &'a Path,
    /// States `0..states` are labelled again.
    pub states: u64,
    /// With this many candidates per task.
    pub candidates: usize,
    /// Into this folder (resumably: parts there are kept).
    pub folder: &'a Path,
}

/// Labels the check's states again on `threads` threads and compares them with the dataset's own
/// labels.
pub fn run(
    model: &Model,
    check: &CheckSpec<'_>,
    threads: usize,
    on_state: &(dyn Fn() + Sync),
) -> Result<LabelCheck, ExperimentError> {
    let dataset = check.dataset;
    let spec =
        DatasetSpec { states: check.states.min(dataset.states), candidates: check.candidates, ..*dataset };
    datagen::generate(model, &spec, Shard::ALL, check.folder, threads, on_state)?;
    compare(&read_parts(check.data)?, &read_parts(check.folder)?, dataset.candidates, check.candidates)
}

/// Compares the labels of the states `check` holds with those `dataset` holds for them.
pub fn compare(
    dataset: &[DatasetPart],
    check: &[DatasetPart],
    dataset_candidates: usize,
    check_candidates: usize,
) -> Result<LabelCheck, ExperimentError> {
    let labels: std::collections::BTreeMap<u64, f64> =
        dataset.iter().flat_map(|p| &p.records).map(|r| (r.state, r.v_ap)).collect();
    let mut pairs = Vec::new();
    for record in check.iter().flat_map(|p| &p.records) {
        let Some(&label) = labels.get(&record.state) else {
            return Err(ExperimentError::bad_input(
                "atamp::eval::label_check",
                format!("the dataset holds no state {} that the label check labelled", record.state),
                "remove the label check's folder to label it again",
            ));
        };
        pairs.push((label, record.v_ap));
    }
    if pairs.is_empty() {
        return Err(ExperimentError::bad_input(
            "atamp::eval::label_check",
            "the label check labelled no state",
            "give the check at least one state",
        ));
    }
    let n = pairs.len() as f64;
    let all: Vec<f64> = labels.values().copied().collect();
    let mean_all = all.iter().sum::<f64>() / all.len().max(1) as f64;
    let variance = all.iter().map(|x| (x - mean_all).powi(2)).sum::<f64>() / all.len().max(1) as f64;
    Ok(LabelCheck {
        states: pairs.len() as u64,
        dataset_candidates,
        check_candidates,
        mae: pairs.iter().map(|(a, b)| (a - b).abs()).sum::<f64>() / n,
        dataset_mean: pairs.iter().map(|(a, _)| a).sum::<f64>() / n,
        check_mean: pairs.iter().map(|(_, b)| b).sum::<f64>() / n,
        label_std: variance.sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::Record;

    fn part(labels: &[(u64, f64)]) -> DatasetPart {
        DatasetPart {
            version: crate::dataset::DATASET_VERSION,
            domain: "d".into(),
            scene: "s".into(),
            index: 0,
            records: labels
                .iter()
                .map(|&(state, v_ap)| Record {
                    state,
                    scene_seed: 0,
                    values: Vec::new(),
                    v_ap,
                    tasks: Vec::new(),
                })
                .collect(),
        }
    }

    #[test]
    fn the_gap_is_measured_on_the_checked_states_against_every_label_s_spread() -> Result<(), ExperimentError>
    {
        let dataset = part(&[(0, 100.0), (1, 300.0), (2, 100.0), (3, 300.0)]);
        let check = part(&[(0, 90.0), (1, 280.0)]);
        let found = compare(&[dataset.clone()], &[check], 10, 100)?;
        assert_eq!((found.states, found.mae, found.label_std), (2, 15.0, 100.0));
        assert_eq!((found.dataset_mean, found.check_mean), (200.0, 185.0));
        assert!((found.share() - 0.15).abs() < 1e-12 && !found.within_tolerance());
        let unknown = part(&[(9, 1.0)]);
        assert!(compare(&[dataset], &[unknown], 10, 100).is_err());
        Ok(())
    }
}
