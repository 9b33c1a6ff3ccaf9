//! Statistics of an evaluation: each planner's average cost per task with a 95% confidence
//! interval over trials (a seeded percentile bootstrap), the average at each
//! position of the sequence (the paper's figure 4, right), and how often a plan moved nothing.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::evaluate::{PlannerRecord, TrialRecord, PLANNERS};

/// A mean with its 95% confidence interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Interval {
    /// The mean.
    pub mean: f64,
    /// The interval's lower end.
    pub low: f64,
    /// Its upper end.
    pub high: f64,
}

/// One planner over every trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlannerSummary {
    /// The planner's name.
    pub planner: String,
    /// The average cost per task: the mean over trials of each trial's average over its solved
    /// tasks, with the interval of that mean.
    pub cost: Interval,
    /// The average cost at each position of the sequence, over the trials.
    pub by_position: Vec<Interval>,
    /// The share of solved tasks whose plan moved no body.
    pub no_move_fraction: f64,
    /// The share of tasks that geometry alone demanded a block moved for, over the tasks the
    /// question applies to; `None` where none was recorded (trials from before it was).
    #[serde(default)]
    pub needs_move_fraction: Option<f64>,
    /// Tasks no candidate found a plan for, over every trial.
    pub unsolved: usize,
    /// Tasks run, over every trial.
    pub tasks: usize,
}

/// Every planner's summary, in [`PLANNERS`] order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Trials summarised.
    pub trials: usize,
    /// One per planner.
    pub planners: Vec<PlannerSummary>,
}

impl Summary {
    /// The summary of `planner`, if it ran.
    pub fn planner(&self, name: &str) -> Option<&PlannerSummary> {
        self.planners.iter().find(|p| p.planner == name)
    }

    /// How much lower `planner`'s average cost is than `baseline`'s, as a fraction of it.
    pub fn reduction(&self, planner: &str, baseline: &str) -> Option<f64> {
        let (p, b) = (self.planner(planner)?, self.planner(baseline)?);
        (b.cost.mean > 0.0).then(|| 1.0 - p.cost.mean / b.cost.mean)
    }
}

/// The average cost of a run's solved tasks (NaN when none was solved).
pub fn solved_average(run: &PlannerRecord) -> f64 {
    let solved: Vec<f64> = run.costs.iter().flatten().copied().collect();
    mean_of(&solved)
}

/// The mean of `values` (NaN for none).
fn mean_of(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// Summarises `trials` (any order).
pub fn summarise(trials: &[&TrialRecord]) -> Summary {
    let planners = PLANNERS
        .iter()
        .map(|name| {
            let runs: Vec<_> =
                trials.iter().filter_map(|t| t.planners.iter().find(|p| p.planner == *name)).collect();
            let averages: Vec<f64> =
                runs.iter().map(|run| solved_average(run)).filter(|a| !a.is_nan()).collect();
            let length = runs.iter().map(|run| run.costs.len()).max().unwrap_or(0);
            let by_position = (0..length)
                .map(|at| {
                    let costs: Vec<f64> =
                        runs.iter().filter_map(|run| run.costs.get(at).copied().flatten()).collect();
                    interval(&costs)
                })
                .collect();
            let solved: Vec<usize> = runs
                .iter()
                .flat_map(|run| {
                    run.costs.iter().zip(&run.moved).filter(|(c, _)| c.is_some()).map(|(_, m)| *m)
                })
                .collect();
            let tasks: usize = runs.iter().map(|run| run.costs.len()).sum();
            let needs: Vec<bool> =
                runs.iter().flat_map(|run| run.needs_move.iter().flatten().copied()).collect();
            let needs_move_fraction =
                (!needs.is_empty()).then(|| needs.iter().filter(|n| **n).count() as f64 / needs.len() as f64);
            PlannerSummary {
                planner: name.to_string(),
                cost: interval(&averages),
                by_position,
                no_move_fraction: match solved.len() {
                    0 => 0.0,
                    n => solved.iter().filter(|m| **m == 0).count() as f64 / n as f64,
                },
                needs_move_fraction,
                unsolved: tasks - solved.len(),
                tasks,
            }
        })
        .collect();
    Summary { trials: trials.len(), planners }
}

/// Resamples of a percentile bootstrap.
const RESAMPLES: usize = 2000;

/// The mean of `values` with its 95% interval: the 2.5th and 97.5th percentiles of the means of
/// [`RESAMPLES`] resamples with replacement (a percentile bootstrap, from a fixed seed, so the
/// same values always give the same interval). Costs are skewed — most tasks cheap, a few that
/// move a block dear — and a bootstrap keeps the interval inside what the costs can be, where a
/// normal or Student-t interval over a few trials reaches below zero.
pub fn interval(values: &[f64]) -> Interval {
    let n = values.len();
    if n == 0 {
        return Interval { mean: f64::NAN, low: f64::NAN, high: f64::NAN };
    }
    let mean = mean_of(values);
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut means: Vec<f64> = (0..RESAMPLES)
        .map(|_| (0..n).map(|_| values[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(f64::total_cmp);
    let at = |q: f64| means[((q * RESAMPLES as f64) as usize).min(RESAMPLES - 1)];
    Interval { mean, low: at(0.025).min(mean), high: at(0.975).max(mean) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_hold_the_mean_and_stay_within_the_values() {
        let skewed = [0.0, 0.0, 0.0, 0.0, 200.0, 5.0, 3.0, 0.0];
        let i = interval(&skewed);
        assert_eq!(i.mean, 26.0);
        assert!(i.low >= 0.0 && i.low < i.mean && i.high > i.mean && i.high <= 200.0, "{i:?}");
        assert_eq!(interval(&skewed), i, "the same values give the same interval");
        // Many values of a known spread: the half-width approaches 1.96 σ / √n (σ = 0.5 here).
        let many: Vec<f64> = (0..400).map(|k| (k % 2) as f64).collect();
        let i = interval(&many);
        assert!(((i.high - i.low) / 2.0 - 1.96 * 0.5 / 20.0).abs() < 0.01, "{i:?}");
        assert!(interval(&[]).mean.is_nan());
        assert_eq!(interval(&[5.0]), Interval { mean: 5.0, low: 5.0, high: 5.0 });
    }
}
