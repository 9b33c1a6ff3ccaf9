//! The report's checks of its own inputs: how far the dataset's labels lie from labels made as
//! decisions are (the label check), and how the estimates of the trials' start states compare
//! with their exact values (the trials that label them).

use std::fmt::Write;

use crate::evaluate::TrialRecord;
use crate::label_check::{LabelCheck, TOLERATED_SHARE};

/// `## Estimates and exact values`: over the trials that labelled their start states, the mean
/// estimate beside the mean exact value, for the random scenes and the prepared states.
pub fn exact_labels(text: &mut String, trials: &[&TrialRecord]) {
    // Per labelled trial: the start's estimate and exact value, then the prepared state's.
    let labelled: Vec<[f64; 4]> = trials
        .iter()
        .filter_map(|t| {
            let (start, prepared) = t.prepared.exact?;
            Some([t.prepared.start_estimate, start, t.prepared.estimate, prepared])
        })
        .collect();
    if labelled.is_empty() {
        return;
    }
    let mean = |column: usize| labelled.iter().map(|row| row[column]).sum::<f64>() / labelled.len() as f64;
    let (start_estimate, start_exact, prepared_estimate, prepared_exact) =
        (mean(0), mean(1), mean(2), mean(3));
    let below_zero = labelled.iter().filter(|row| row[2] < 0.0).count();
    let _ = write!(
        text,
        "## Estimates and exact values\n\n\
         In {} trials both start states were also labelled exactly, as datagen labels a state \
         (each task's cost the best of the dataset's candidates, weighted by the task distribution):\n\n\
         | state | mean estimate | mean exact value |\n|---|---|---|\n\
         | random scene | {start_estimate:.1} | {start_exact:.1} |\n\
         | prepared state | {prepared_estimate:.1} | {prepared_exact:.1} |\n\n\
         {below_zero} of the {} prepared states are estimated below zero.\n\n",
        labelled.len(),
        labelled.len()
    );
}

/// `## Labels as decisions`: the label check's gap against the labels' spread, and what it means
/// for the dataset's candidates.
pub fn label_check(text: &mut String, check: &LabelCheck) {
    let verdict = if check.within_tolerance() {
        format!(
            "below {:.0}% of the labels' standard deviation, so the dataset keeps {} candidates per task",
            100.0 * TOLERATED_SHARE,
            check.dataset_candidates
        )
    } else {
        format!(
            "at least {:.0}% of the labels' standard deviation: the dataset should be labelled with the decisions' {} candidates",
            100.0 * TOLERATED_SHARE,
            check.check_candidates
        )
    };
    let _ = write!(
        text,
        "## Labels as decisions\n\n\
         The dataset's first {} states were labelled again with {} candidates per task, as decisions choose, \
         from the same seeds. The two labellings differ by a mean absolute {:.2} (mean label {:.1} with {} \
         candidates, {:.1} with {}), {:.1}% of the labels' standard deviation ({:.1}): {verdict}.\n\n",
        check.states,
        check.check_candidates,
        check.mae,
        check.dataset_mean,
        check.dataset_candidates,
        check.check_mean,
        check.check_candidates,
        100.0 * check.share(),
        check.label_std,
    );
}
