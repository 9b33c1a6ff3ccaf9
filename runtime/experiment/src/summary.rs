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
    /// The share of solved tasks whose plan moved no body out of the way (none its goal does
    /// not name); `None` where that is every body moved (see [`PlannerRecord::aside`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub no_aside_fraction: Option<f64>,
    /// The experiment's blocking measure over every state it was taken in: bodies in another's
    /// way, and bodies counted; `None` where the experiment has none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blocking: Option<(usize, usize)>,
    /// The share of tasks that geometry alone demanded a block moved for, over the tasks the
    /// question applies to; `None` where none was recorded (trials from before it was).
    #[serde(default)]
    pub needs_move_fraction: Option<f64>,
    /// Tasks no candidate found a plan for, over every trial.
    pub unsolved: usize,
    /// Tasks run, over every trial.
    pub tasks: usize,
    /// How much lower its average cost is than Myopic's, as a fraction, with the 95% interval of
    /// a paired bootstrap over trials (`None` for Myopic itself).
    #[serde(default)]
    pub gain: Option<Interval>,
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

/// The planner every gain is measured against.
pub const BASELINE: &str = "Myopic";

/// Each trial's (baseline, `name`) average costs, where both solved a task.
fn paired_averages(trials: &[&TrialRecord], name: &str) -> Vec<(f64, f64)> {
    let average = |trial: &TrialRecord, planner: &str| {
        trial.planners.iter().find(|p| p.planner == planner).map(solved_average).filter(|a| !a.is_nan())
    };
    trials.iter().filter_map(|t| Some((average(t, BASELINE)?, average(t, name)?))).collect()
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
            let aside: Vec<usize> = runs
                .iter()
                .flat_map(|run| {
                    run.costs.iter().zip(run.aside()).filter(|(c, _)| c.is_some()).map(|(_, m)| *m)
                })
                .collect();
            let no_aside_fraction = (runs.iter().any(|run| run.aside.is_some()) && !aside.is_empty())
                .then(|| aside.iter().filter(|m| **m == 0).count() as f64 / aside.len() as f64);
            let measured: Vec<_> = runs.iter().flat_map(|run| run.blocked.iter().flatten()).collect();
            let blocking = runs.iter().any(|run| !run.blocked.is_empty()).then(|| {
                (measured.iter().map(|b| b.blocking).sum(), measured.iter().map(|b| b.counted).sum())
            });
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
                no_aside_fraction,
                blocking,
                needs_move_fraction,
                unsolved: tasks - solved.len(),
                tasks,
                gain: (*name != BASELINE).then(|| paired_gain(&paired_averages(trials, name))),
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

/// The gain `1 − Σ planner / Σ baseline` over paired (baseline, planner) averages of the same
/// trials, with its 95% interval: the percentiles of the gain over [`RESAMPLES`] resamples of
/// whole trials (a paired bootstrap: both planners ran the same scene and tasks, so resampling
/// the pairs keeps what they share out of the interval).
pub fn paired_gain(pairs: &[(f64, f64)]) -> Interval {
    let gain = |sample: &mut dyn Iterator<Item = (f64, f64)>| {
        let (baseline, planner) = sample.fold((0.0, 0.0), |(b, p), (x, y)| (b + x, p + y));
        if baseline > 0.0 {
            1.0 - planner / baseline
        } else {
            f64::NAN
        }
    };
    let n = pairs.len();
    let point = gain(&mut pairs.iter().copied());
    if n == 0 || point.is_nan() {
        return Interval { mean: point, low: point, high: point };
    }
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut gains: Vec<f64> = (0..RESAMPLES)
        .map(|_| gain(&mut (0..n).map(|_| pairs[rng.random_range(0..n)])))
        .filter(|g| !g.is_nan())
        .collect();
    if gains.is_empty() {
        return Interval { mean: point, low: point, high: point };
    }
    gains.sort_by(f64::total_cmp);
    let at = |q: f64| gains[((q * gains.len() as f64) as usize).min(gains.len() - 1)];
    Interval { mean: point, low: at(0.025).min(point), high: at(0.975).max(point) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paired_gains_resample_whole_trials() {
        // Every trial halves the baseline's cost: the gain is exactly 0.5, whatever is drawn.
        let halved: Vec<(f64, f64)> = (1..=40).map(|k| (k as f64 * 10.0, k as f64 * 5.0)).collect();
        assert_eq!(paired_gain(&halved), Interval { mean: 0.5, low: 0.5, high: 0.5 });
        // Noisy pairs: the interval holds the point and narrows as trials are added.
        let noisy = |n: usize| -> Vec<(f64, f64)> {
            (0..n).map(|k| (50.0 + (k % 7) as f64 * 10.0, 30.0 + (k % 5) as f64 * 12.0)).collect()
        };
        let (few, many) = (paired_gain(&noisy(20)), paired_gain(&noisy(400)));
        assert!(few.low < few.mean && few.mean < few.high, "{few:?}");
        assert!(many.high - many.low < few.high - few.low, "{few:?} {many:?}");
        assert!(paired_gain(&[]).mean.is_nan());
    }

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
