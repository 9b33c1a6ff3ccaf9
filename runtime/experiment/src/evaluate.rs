//! One trial of the paper's evaluation: the four planners (Myopic, AntTAMP, Prep+Myopic,
//! Prep+AntTAMP) on the same random scene and the same task sequence. Both Prep planners start
//! from one prepared state, annealed once per trial; every chosen plan is validated. A trial's
//! record depends on its seeds only, so trials can run on any thread, in any order, and be
//! resumed one at a time.

use serde::{Deserialize, Serialize};

use atamp_keys::derive_seed;
use atamp_tamp::anticipate::{exact_vap, Labelling};
use atamp_tamp::decide::{myopic, run_sequence, Estimator};
use atamp_tamp::geometric_need::needs_block_moved;
use atamp_tamp::prepare::{prepare, AnnealOptions};
use atamp_tamp::refine::Planner;
use atamp_tamp::state::{NamedValue, Situation};
use atamp_tamp::task::goal_objects;
use atamp_tamp::validate::validate_solved;
use atamp_tamp::TampError;

use crate::blocking::{Blocked, BlockingMeasure};

/// The planners of a trial, in the order records list them.
pub const PLANNERS: [&str; 4] = ["Myopic", "AntTAMP", "Prep+Myopic", "Prep+AntTAMP"];

/// Whether planner `name` starts from the prepared state.
pub fn is_prepared(name: &str) -> bool {
    name.starts_with("Prep+")
}

/// What one trial runs.
#[derive(Clone, Debug)]
pub struct TrialSpec {
    /// The trial's index.
    pub trial: u64,
    /// The seed of its random scene.
    pub scene_seed: u64,
    /// The seed of its task sequence and of every decision in it (the same for every planner).
    pub sequence_seed: u64,
    /// The seed of its preparation.
    pub prepare_seed: u64,
    /// Tasks per sequence.
    pub tasks: usize,
    /// Candidate plans per task.
    pub candidates: usize,
    /// How preparation anneals.
    pub anneal: AnnealOptions,
    /// Label the random scene and the prepared state exactly, as datagen labels states, to
    /// set the estimates beside the truth; `None` for the trials that do not.
    pub exact: Option<ExactLabels>,
    /// The experiment's measure of bodies left in another's way, if it has one.
    pub blocking: Option<BlockingMeasure>,
    /// The planners whose states this trial records, to be drawn as a strip.
    pub strip: Vec<String>,
}

/// How a trial labels its two start states exactly: datagen's labeller and settings.
#[derive(Clone, Copy, Debug)]
pub struct ExactLabels {
    /// How each task is solved and costed.
    pub labelling: Labelling,
    /// The labeller's seed.
    pub seed: u64,
}

/// What a trial found: the tasks drawn and each planner's costs on them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// The trial's index.
    pub trial: u64,
    /// The seed of its random scene.
    pub scene_seed: u64,
    /// The seed of its task sequence.
    pub sequence_seed: u64,
    /// The seed of its preparation.
    pub prepare_seed: u64,
    /// The tasks, in sequence order (`(reach b3)`).
    pub tasks: Vec<String>,
    /// The estimate of the random scene and of the prepared state.
    pub prepared: PreparedRecord,
    /// One record per planner, in [`PLANNERS`] order.
    pub planners: Vec<PlannerRecord>,
}

/// What preparation did in a trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreparedRecord {
    /// The random scene's estimated anticipatory cost.
    pub start_estimate: f64,
    /// The prepared state's.
    pub estimate: f64,
    /// Annealing proposals accepted.
    pub accepted: usize,
    /// The exact anticipatory costs (datagen's labels) of the random scene and of the prepared
    /// state, in the trials that measure them.
    #[serde(default)]
    pub exact: Option<(f64, f64)>,
}

/// One planner's run of a trial's sequence.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlannerRecord {
    /// The planner's name, one of [`PLANNERS`].
    pub planner: String,
    /// Each task's plan cost; `None` where no candidate found a plan.
    pub costs: Vec<Option<f64>>,
    /// Each task's number of bodies the chosen plan moved.
    pub moved: Vec<usize>,
    /// Whether geometry alone demanded a block moved for each task, from where the sequence
    /// stood before it (`atamp_tamp::geometric_need::needs_block_moved`); `None` where the
    /// question does not apply (a task without a planar target). Empty in trials recorded
    /// before it was.
    #[serde(default)]
    pub needs_move: Vec<Option<bool>>,
    /// Each task's number of bodies moved that its goal does not name: moved out of the way.
    /// `None` where that is every body moved in every task (as in NAMO, whose goals name no
    /// block a plan moves), so that such records read as `moved` and keep their bytes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aside: Option<Vec<usize>>,
    /// What the experiment's blocking measure found after each task it follows (`None` after
    /// the others); empty where the experiment has no such measure.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub blocked: Vec<Option<Blocked>>,
    /// The start and the state after each task, in the trial and for the planners the
    /// experiment draws as a strip (`strip`); empty elsewhere.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub states: Vec<Vec<NamedValue>>,
}

impl PlannerRecord {
    /// Each task's number of bodies moved out of the way.
    pub fn aside(&self) -> &[usize] {
        self.aside.as_deref().unwrap_or(&self.moved)
    }
}

/// Runs the four planners of one trial from `start` (the trial's random scene): AntTAMP decides
/// with `estimate_plans` (the future cost of candidate plans' final states, one batch a
/// decision), preparation minimises `estimate_situation`.
pub fn run_trial(
    planner: &mut Planner<'_>,
    start: &Situation,
    spec: &TrialSpec,
    estimate_plans: &mut Estimator<'_>,
    estimate_situation: &mut dyn FnMut(&Situation) -> Result<f64, TampError>,
) -> Result<TrialRecord, TampError> {
    let model = planner.model();
    let prepared = prepare(model, start, &spec.anneal, spec.prepare_seed, estimate_situation)?;
    let prepared_start = Situation::new(model, prepared.state.clone(), &planner.options().settings)?;
    let mut record = TrialRecord {
        trial: spec.trial,
        scene_seed: spec.scene_seed,
        sequence_seed: spec.sequence_seed,
        prepare_seed: spec.prepare_seed,
        tasks: Vec::new(),
        prepared: PreparedRecord {
            start_estimate: prepared.start_value,
            estimate: prepared.value,
            accepted: prepared.accepted,
            exact: match spec.exact {
                Some(exact) => Some((
                    exact_vap(planner, start, &exact.labelling, exact.seed)?.v_ap,
                    exact_vap(planner, &prepared_start, &exact.labelling, exact.seed)?.v_ap,
                )),
                None => None,
            },
        },
        planners: Vec::with_capacity(PLANNERS.len()),
    };
    for name in PLANNERS {
        let from = if is_prepared(name) { &prepared_start } else { start };
        let anticipatory = name.ends_with("AntTAMP");
        let mut cheapest = myopic;
        let estimate: &mut Estimator<'_> = if anticipatory { &mut *estimate_plans } else { &mut cheapest };
        let (tasks, _) = run_sequence(
            planner,
            from,
            spec.tasks,
            spec.sequence_seed,
            spec.candidates,
            estimate,
            |_, _| {},
        )?;
        let mut run = PlannerRecord {
            planner: name.to_string(),
            costs: Vec::new(),
            moved: Vec::new(),
            needs_move: Vec::new(),
            aside: None,
            blocked: Vec::new(),
            states: Vec::new(),
        };
        let drawn = spec.strip.iter().any(|planner| planner == name);
        if drawn {
            run.states.push(from.state.named(model));
        }
        let mut aside = Vec::with_capacity(tasks.len());
        // Where the sequence stood before each task: the last plan's end, as `run_sequence` went.
        let mut before = from.clone();
        for (position, task) in tasks.iter().enumerate() {
            let target = task.task.first_object();
            run.needs_move.push(match target {
                Some(target) if before.body(target).is_some() => {
                    Some(needs_block_moved(model, &before, target)?)
                }
                _ => None,
            });
            if let Some(plan) = &task.decision.best {
                before = Situation::new(model, plan.end.clone(), &planner.options().settings)?;
            }
            if let Some(plan) = &task.decision.best {
                validate_solved(planner, plan).map_err(|problem| {
                    TampError::model(
                        format!(
                            "trial {}: {name}'s plan for {} failed validation: {problem}",
                            spec.trial, plan.task
                        ),
                        "this is a bug in atamp: please report it with the experiment file",
                    )
                })?;
            }
            run.costs.push(task.decision.best.as_ref().map(|plan| plan.cost));
            run.moved.push(task.decision.best.as_ref().map_or(0, |plan| plan.moved(model)));
            let named = goal_objects(model, &task.task)?;
            aside.push(task.decision.best.as_ref().map_or(0, |plan| plan.moved_except(model, &named)));
            if let Some(measure) = &spec.blocking {
                // `before` is where this task's plan left the scene.
                let seed = derive_seed(spec.sequence_seed, position as u64);
                run.blocked.push(match measure.follows(&task.task) {
                    true => Some(measure.measure(model, &before, seed)?),
                    false => None,
                });
            }
        }
        if drawn {
            let mut at = from.state.clone();
            for task in &tasks {
                if let Some(plan) = &task.decision.best {
                    at = plan.end.clone();
                }
                run.states.push(at.named(model));
            }
        }
        if aside != run.moved {
            run.aside = Some(aside);
        }
        if record.tasks.is_empty() {
            record.tasks = tasks.iter().map(|task| task.task.describe(model)).collect();
        }
        record.planners.push(run);
    }
    Ok(record)
}
