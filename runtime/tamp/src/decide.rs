//! Choosing among sampled plans and running tasks in sequence: `--candidates K` solves a task K
//! times with independent seeds and keeps the plan of least cost plus estimated future cost
//! (Algorithm 1; with no estimator, the cheapest: the paper's Myopic planner); a sequence draws
//! tasks from the distribution and carries each plan's final state into the next task.

use atamp_keys::derive_seed;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::deferred::complete;
use crate::error::TampError;
use crate::plan::{NoPlan, Solve, TampPlan};
use crate::refine::Planner;
use crate::state::Situation;
use crate::task::{draw, instances, TaskInstance};

/// The outcome of one decision.
#[derive(Clone, Debug)]
pub struct Decision {
    /// The chosen plan: least cost plus estimate (the earliest candidate among equals), if any
    /// candidate found one.
    pub best: Option<TampPlan>,
    /// Each candidate's cost, `None` where it found no plan, or where it was kept but its arm
    /// paths could not be planned.
    pub costs: Vec<Option<f64>>,
    /// Each candidate's estimated future cost from its final state (0 without an estimator).
    pub estimates: Vec<Option<f64>>,
    /// Which candidate is `best`.
    pub chosen: Option<usize>,
    /// The first candidate's report, when no candidate found a plan.
    pub failure: Option<NoPlan>,
}

/// What estimates the future cost of the final states of plans, all at once (one batch).
pub type Estimator<'e> = dyn FnMut(&[TampPlan]) -> Result<Vec<f64>, TampError> + 'e;

/// No estimate: every future costs 0, so the cheapest plan is chosen.
pub fn myopic(plans: &[TampPlan]) -> Result<Vec<f64>, TampError> {
    Ok(vec![0.0; plans.len()])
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
    decide(planner, start, instance, seed, candidates, &mut myopic)
}

/// The least cost among `candidates` candidate plans of `instance` from `start` (the seeds
/// [`best_of`] uses), on their checks alone: no arm path is planned ([`Planner::candidate`]),
/// since none of these plans is carried out. What a label needs; none where no candidate found
/// a plan.
pub fn cheapest_checked(
    planner: &mut Planner<'_>,
    start: &Situation,
    instance: &TaskInstance,
    seed: u64,
    candidates: usize,
) -> Result<Option<f64>, TampError> {
    let (plans, _) = solve_candidates(planner, start, instance, seed, candidates)?;
    Ok(plans.iter().map(|(_, plan)| plan.cost).min_by(f64::total_cmp))
}

/// The candidates of a decision, each with its index among them, and the decision's costs so
/// far (and the first report of a candidate without a plan).
fn solve_candidates(
    planner: &mut Planner<'_>,
    start: &Situation,
    instance: &TaskInstance,
    seed: u64,
    candidates: usize,
) -> Result<(Vec<(usize, TampPlan)>, Decision), TampError> {
    let mut plans = Vec::new();
    let mut decision =
        Decision { best: None, costs: Vec::new(), estimates: Vec::new(), chosen: None, failure: None };
    for index in 0..candidates.max(1) as u64 {
        match planner.candidate(start, instance, derive_seed(seed, index))? {
            Solve::Plan(plan) => {
                decision.costs.push(Some(plan.cost));
                plans.push((decision.costs.len() - 1, plan));
            }
            Solve::NoPlan(report) => {
                decision.costs.push(None);
                decision.failure.get_or_insert(report);
            }
        }
    }
    Ok((plans, decision))
}

/// Algorithm 1: solves `instance` from `start` with `candidates` seeds derived from `seed`, asks
/// `estimate` for the future cost of every distinct final state of the plans in one call, and
/// keeps the plan minimising cost plus estimate.
pub fn decide(
    planner: &mut Planner<'_>,
    start: &Situation,
    instance: &TaskInstance,
    seed: u64,
    candidates: usize,
    estimate: &mut Estimator<'_>,
) -> Result<Decision, TampError> {
    let (mut plans, mut decision) = solve_candidates(planner, start, instance, seed, candidates)?;
    decision.estimates = vec![None; decision.costs.len()];
    if plans.is_empty() {
        return Ok(decision);
    }
    // Candidates that end in the same state share one estimate: plans that move nothing often
    // end alike, and the estimator then sees each distinct final state once.
    let mut distinct: Vec<TampPlan> = Vec::new();
    let mut estimate_of: Vec<usize> = Vec::with_capacity(plans.len());
    for (_, plan) in &plans {
        match distinct.iter().position(|d| d.end == plan.end) {
            Some(at) => estimate_of.push(at),
            None => {
                estimate_of.push(distinct.len());
                distinct.push(plan.without_deferred());
            }
        }
    }
    let estimates = estimate(&distinct)?;
    if estimates.len() != distinct.len() {
        return Err(TampError::model(
            format!("the estimator gave {} estimates for {} plans", estimates.len(), distinct.len()),
            "this is a bug in atamp",
        ));
    }
    let mut ranked: Vec<(f64, usize)> = Vec::with_capacity(plans.len());
    for (k, ((index, plan), at)) in plans.iter().zip(&estimate_of).enumerate() {
        let future = &estimates[*at];
        decision.estimates[*index] = Some(*future);
        ranked.push((plan.cost + future, k));
    }
    // Least total first, the earliest candidate among equals; each kept in turn has its arm
    // paths planned, and one whose paths cannot be found gives way to the next.
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for (_, k) in ranked {
        let (index, plan) = &mut plans[k];
        if complete(planner, plan, derive_seed(seed, KEPT_ARM_PATH_STREAMS + *index as u64))? {
            decision.chosen = Some(*index);
            decision.best = Some(plan.clone());
            decision.failure = None;
            return Ok(decision);
        }
        decision.costs[*index] = None;
        decision.estimates[*index] = None;
    }
    decision.failure = Some(NoPlan::arm_paths(instance.describe(planner.model())));
    Ok(decision)
}

/// The streams of a decision's seed its kept candidates' arm paths are planned from, one per
/// candidate from here on (apart from the candidates' own seeds, `0..candidates`; a plain solve
/// plans its own from `refine.rs`'s one stream of its seed).
const KEPT_ARM_PATH_STREAMS: u64 = 1 << 40;

/// One task of a sequence.
#[derive(Clone, Debug)]
pub struct SequenceTask {
    /// The task drawn.
    pub task: TaskInstance,
    /// What deciding it gave.
    pub decision: Decision,
}

/// Runs `length` tasks drawn from the distribution (stream `seed`), each decided among
/// `candidates` plans (by `estimate`, as [`decide`]) from the state the previous task left; a
/// task without a plan leaves the state as it was.
pub fn run_sequence(
    planner: &mut Planner<'_>,
    start: &Situation,
    length: usize,
    seed: u64,
    candidates: usize,
    estimate: &mut Estimator<'_>,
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
        let decision = decide(planner, &situation, &task, rng.random(), candidates, estimate)?;
        if let Some(plan) = &decision.best {
            situation = Situation::new(model, plan.end.clone(), &planner.options().settings)?;
        }
        let done = SequenceTask { task, decision };
        on_task(index, &done);
        out.push(done);
    }
    Ok((out, situation))
}

impl Decision {
    /// The chosen plan as `atamp run` shows it: a summary line (cost, steps, replans, how many
    /// candidates found a plan, the estimate it was chosen by), then one line per step with its
    /// values, its cost, and what refinement found true or no longer true.
    pub fn describe(&self, plan: &TampPlan) -> String {
        let solved = self.costs.iter().filter(|c| c.is_some()).count();
        let plural = |n: usize| if n == 1 { "" } else { "s" };
        let (steps, replans) = (plan.steps.len(), plan.replans());
        let mut out = format!(
            "{}: cost {:.2}, {steps} step{}, {replans} replan{}; {} of {} candidates found a plan\n",
            plan.task,
            plan.cost,
            plural(steps),
            plural(replans),
            solved,
            self.costs.len()
        );
        if let Some(Some(future)) = self.chosen.and_then(|k| self.estimates.get(k)) {
            if *future != 0.0 {
                let total = plan.cost + future;
                out += &format!(
                    "      estimated future cost {future:.2}: chosen for cost + estimate {total:.2}\n"
                );
            }
        }
        for (index, step) in plan.steps.iter().enumerate() {
            for fact in &step.retracted {
                out += &format!("      refinement found no longer {fact}\n");
            }
            for fact in &step.asserted {
                out += &format!("      refinement found {fact}\n");
            }
            let values: Vec<String> = step
                .values
                .iter()
                .map(|(name, v)| {
                    let coordinates: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
                    format!("?{name} = ({})", coordinates.join(", "))
                })
                .collect();
            let driven = step.motion.as_ref().map_or(String::new(), |m| match m.kind {
                crate::plan::MovedPart::Base => format!("drives {:.2} m", m.length),
                crate::plan::MovedPart::Arm => match &m.carried {
                    // Counted from 1, as validation counts them.
                    Some(c) => format!(
                        "arm {} configurations, holding {} at {}–{}",
                        m.path.len(),
                        c.item,
                        c.from + 1,
                        c.to + 1
                    ),
                    None => format!("arm {} configurations", m.path.len()),
                },
            });
            let said: Vec<String> = std::iter::once(driven).chain(values).filter(|s| !s.is_empty()).collect();
            let line =
                format!("{:>4}. {:<20} {:>9.2}  {}", index + 1, step.action, step.cost, said.join(" "));
            out += line.trim_end();
            out.push('\n');
        }
        out
    }
}
