//! Choosing among sampled plans and running tasks in sequence: `--candidates K` solves a task K
//! times with independent seeds and keeps the cheapest (the paper's Myopic planner: Algorithm 1
//! with a zero estimator); a sequence draws tasks from the distribution and carries each plan's
//! final state into the next task.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::plan::{NoPlan, Solve, TampPlan};
use crate::refine::Planner;
use crate::state::Situation;
use crate::task::{draw, instances, TaskInstance};

/// The seed of candidate `index` of a decision seeded `seed`: independent streams whatever the
/// order candidates are solved in (SplitMix64 of the pair).
pub fn candidate_seed(seed: u64, index: u64) -> u64 {
    let mut z = seed ^ index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The outcome of one decision.
#[derive(Clone, Debug)]
pub struct Decision {
    /// The cheapest plan (the earliest candidate among equals), if any candidate found one.
    pub best: Option<TampPlan>,
    /// Each candidate's cost, `None` where it found no plan.
    pub costs: Vec<Option<f64>>,
    /// The first candidate's report, when no candidate found a plan.
    pub failure: Option<NoPlan>,
}

/// Solves `instance` from `start` with `candidates` seeds derived from `seed`; keeps the
/// cheapest plan.
pub fn best_of(
    planner: &mut Planner<'_>,
    start: &Situation,
    instance: &TaskInstance,
    seed: u64,
    candidates: usize,
) -> Result<Decision, TampError> {
    let mut decision = Decision { best: None, costs: Vec::new(), failure: None };
    for index in 0..candidates.max(1) as u64 {
        match planner.solve(start, instance, candidate_seed(seed, index))? {
            Solve::Plan(plan) => {
                decision.costs.push(Some(plan.cost));
                if decision.best.as_ref().is_none_or(|b| plan.cost < b.cost) {
                    decision.best = Some(plan);
                }
            }
            Solve::NoPlan(report) => {
                decision.costs.push(None);
                decision.failure.get_or_insert(report);
            }
        }
    }
    if decision.best.is_some() {
        decision.failure = None;
    }
    Ok(decision)
}

/// One task of a sequence.
#[derive(Clone, Debug)]
pub struct SequenceTask {
    /// The task drawn.
    pub task: TaskInstance,
    /// What deciding it gave.
    pub decision: Decision,
}

/// Runs `length` tasks drawn from the distribution (stream `seed`), each decided among
/// `candidates` plans from the state the previous task left; a task without a plan leaves the
/// state as it was.
pub fn run_sequence(
    planner: &mut Planner<'_>,
    start: &Situation,
    length: usize,
    seed: u64,
    candidates: usize,
    mut on_task: impl FnMut(usize, &SequenceTask),
) -> Result<(Vec<SequenceTask>, Situation), TampError> {
    let model = planner.model();
    let tasks = instances(model)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut situation = start.clone();
    let mut out = Vec::new();
    for index in 0..length {
        let task = draw(&tasks, &mut rng).ok_or_else(|| {
            TampError::model("the task distribution has no instances", "give its tasks objects to range over")
        })?;
        let decision = best_of(planner, &situation, &task, rng.random(), candidates)?;
        if let Some(plan) = &decision.best {
            situation = Situation::new(model, plan.end.clone(), &planner.options().settings)?;
        }
        let done = SequenceTask { task, decision };
        on_task(index, &done);
        out.push(done);
    }
    Ok((out, situation))
}
