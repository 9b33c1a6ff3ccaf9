//! The report's comparison with the paper: each planner's gain over Myopic beside the paper's,
//! whether the paper's lies in the paired interval, and, computed from the trials, the two
//! figures that bound the gains: what prepared tasks cost when they move nothing (the most
//! preparation can save), and how often Myopic still moves a block at the start and at the end
//! of its sequences (how much there is left for anticipation to save).

use std::fmt::Write;

use crate::evaluate::{is_prepared, TrialRecord};
use crate::schema::{Experiment, Moves};
use crate::summary::Summary;

/// The planner every gain is measured against.
const BASELINE: &str = "Myopic";

/// `## Against the paper`, when the experiment gives the paper's Myopic cost: a row per planner
/// with a gain, then the bounds the trials measure.
pub fn against_paper(text: &mut String, experiment: &Experiment, summary: &Summary, trials: &[&TrialRecord]) {
    let paper = |name: &str| experiment.paper.iter().find(|(p, _)| p == name).map(|(_, v)| *v);
    let Some(paper_baseline) = paper(BASELINE).filter(|v| *v > 0.0) else { return };
    let Some(baseline) = summary.planner(BASELINE) else { return };
    text.push_str("## Against the paper\n\n");
    text.push_str(
        "| planner | below Myopic (paired 95% interval) | the paper's, from its costs | where the paper's lies |\n|---|---|---|---|\n",
    );
    for planner in &summary.planners {
        let (Some(gain), Some(published)) = (planner.gain, paper(&planner.planner)) else { continue };
        let theirs = 1.0 - published / paper_baseline;
        let verdict = if theirs > gain.high {
            "above the interval: missed"
        } else if theirs < gain.low {
            "below the interval: beaten"
        } else {
            "inside the interval"
        };
        let _ = writeln!(
            text,
            "| {} | {:.1}% ({:.1} – {:.1}%) | {:.1}% | {verdict} |",
            planner.planner,
            100.0 * gain.mean,
            100.0 * gain.low,
            100.0 * gain.high,
            100.0 * theirs
        );
    }
    text.push('\n');
    // The bounds read a task that moves nothing as its drives alone: the experiment says
    // whether that holds of its domain.
    let Some(move_cost) = experiment.moves.paper_move_cost else { return };
    let noun = &experiment.moves;
    travel_bound(text, &paper, paper_baseline, baseline.cost.mean, trials, noun);
    myopic_moves(text, &paper, paper_baseline, trials, noun, move_cost);
}

/// The most preparation can save: a prepared task that moves no block costs its drives alone.
fn travel_bound(
    text: &mut String,
    paper: &dyn Fn(&str) -> Option<f64>,
    paper_baseline: f64,
    baseline: f64,
    trials: &[&TrialRecord],
    moves: &Moves,
) {
    let still: Vec<f64> = trials
        .iter()
        .flat_map(|t| t.planners.iter().filter(|p| is_prepared(&p.planner)))
        .flat_map(|p| p.costs.iter().zip(&p.moved).filter(|(_, m)| **m == 0).filter_map(|(c, _)| *c))
        .collect();
    if still.is_empty() || baseline <= 0.0 {
        return;
    }
    let drive = still.iter().sum::<f64>() / still.len() as f64;
    let _ = write!(
        text,
        "Prepared tasks that move no {} cost {drive:.2} on average, their drives alone ({} tasks of both Prep planners). \
         Were every task like them, preparation would save at most 1 − {drive:.2} / {baseline:.2} = {:.1}% of Myopic's cost.",
        moves.noun,
        still.len(),
        100.0 * (1.0 - drive / baseline)
    );
    if let Some(prepared) = paper_prepared(paper) {
        let _ = write!(
            text,
            " The paper's own costs put that bound at 1 − {prepared} / {paper_baseline} = {:.1}%.",
            100.0 * (1.0 - prepared / paper_baseline)
        );
    }
    text.push_str("\n\n");
}

/// The paper's cost of its prepared Myopic planner, if it gives one.
fn paper_prepared(paper: &dyn Fn(&str) -> Option<f64>) -> Option<f64> {
    paper(&format!("Prep+{BASELINE}"))
}

/// How often Myopic moves a block at the first and at the last task of its sequences, beside
/// the share of tasks with a move that the paper's costs imply.
fn myopic_moves(
    text: &mut String,
    paper: &dyn Fn(&str) -> Option<f64>,
    paper_baseline: f64,
    trials: &[&TrialRecord],
    moves: &Moves,
    move_cost: f64,
) {
    let runs: Vec<&Vec<usize>> = trials
        .iter()
        .flat_map(|t| t.planners.iter().filter(|p| p.planner == BASELINE))
        .map(|p| &p.moved)
        .collect();
    let Some(length) = runs.iter().map(|m| m.len()).min().filter(|n| *n > 0) else { return };
    let share =
        |position: usize| 100.0 * runs.iter().filter(|m| m[position] > 0).count() as f64 / runs.len() as f64;
    let _ = write!(
        text,
        "Myopic moves {} in {:.1}% of its sequences' first tasks and in {:.1}% of their last (task {length}).",
        moves.one(),
        share(0),
        share(length - 1)
    );
    if let Some(prepared) = paper_prepared(paper) {
        let _ = write!(
            text,
            " The paper's Myopic, at {paper_baseline} per task with drives near its prepared planner's {prepared}, \
             implies a move in about ({paper_baseline} − {prepared}) / {move_cost} = {:.0}% of its tasks, counting {move_cost} a move.",
            100.0 * (paper_baseline - prepared) / move_cost
        );
    }
    text.push_str("\n\n");
}
