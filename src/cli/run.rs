//! `atamp run DOMAIN (--task T… | --sequence N)`: refinement TAMP on a domain's scene. Given
//! tasks are solved in order, each from where the last one left the scene, and each prints its
//! plan and cost breakdown; a sequence runs tasks drawn from the domain's distribution in a
//! persistent scene and prints each one's cost. Every plan is re-validated
//! (symbolic replay, motions re-checked at 1 cm) before it is printed or written.

use std::path::PathBuf;

use atamp_tamp::decide::{decide, myopic, run_sequence, Decision, Estimator};
use atamp_tamp::generate::start;
use atamp_tamp::plan_file::{PlanFile, PlannedTask, PLAN_FILE_VERSION};
use atamp_tamp::task::{instances, parse};
use atamp_tamp::trajectory::{trajectories, TrajectorySettings};
use atamp_tamp::validate::validate_solved;
use atamp_tamp::viewer::{playable, viewer_plan};
use atamp_tamp::{Model, NoPlan, NoPlanReason, Options, Planner, Situation, TampError, TampPlan};

use atamp_experiment::estimator::Anticipation;

use super::error::{fail, CommandError};
use super::exit;
use super::read::{check_input, InputArguments};
use super::sampling::SamplingArguments;
use super::scene::{SceneArguments, SceneCodes};
use super::values::{self, TimeLimit};

/// Arguments of `atamp run`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("what").required(true).args(["task", "sequence"])))]
pub struct RunArguments {
    /// The domain: a folder holding `FOLDER-NAME.atamp` (as `domains/namo`), or an `.atamp` file.
    pub domain: PathBuf,
    /// Solve this task, written as `(reach b3)`. Given more than once, the tasks are solved in
    /// order, each from where the last one left the scene.
    #[arg(long)]
    pub task: Vec<String>,
    /// Run this many tasks drawn from the domain's task distribution, each from where the last
    /// one left the scene.
    #[arg(long, value_parser = values::count)]
    pub sequence: Option<usize>,
    /// Which scene to start from.
    #[command(flatten)]
    pub scene: SceneArguments,
    /// The seed, and how many plans each task samples.
    #[command(flatten)]
    pub sampling: SamplingArguments,
    /// Write the plans here, as versioned RON.
    #[arg(long)]
    pub plan_file: Option<PathBuf>,
    /// Write every action's motion, timed, as JSON here: arm motions as ROS
    /// `trajectory_msgs/JointTrajectory`, base motions as `nav_msgs/Path` (a path ending in
    /// `.json`).
    #[arg(long, value_name = "FILE.json", value_parser = values::json_path)]
    pub trajectory: Option<PathBuf>,
    /// Draw the plans: `FILE.svg`, the scene from above before and after with the robot's path;
    /// `FILE.html`, one self-contained page that plays them in 3-D (spatial domains), the robot
    /// drawn from its URDF, with play/pause, a time scrubber and the current action and its cost.
    /// Given more than once, each file is written.
    #[arg(long, value_name = "FILE.svg|FILE.html", value_parser = values::render_path)]
    pub render: Vec<values::Render>,
    /// Skeletons the classical planner may propose per solve (at least 1).
    #[arg(long, default_value_t = Options::default().max_skeletons, value_parser = values::count)]
    pub skeletons: usize,
    /// Route variants solves draw from (at least 1): where several sets of blocks, equally many,
    /// clear the way, candidates of different variants move different sets; 1 always names the
    /// shortest route's blocks.
    #[arg(long, default_value_t = Options::default().route_variants, value_parser = values::count)]
    pub route_variants: usize,
    /// Refinement attempts per step (at least 1).
    #[arg(long, default_value_t = Options::default().samples_per_step, value_parser = values::count)]
    pub samples_per_step: usize,
    /// Times refinement steps back to redraw one earlier step's samples (where the robot stood,
    /// where an item went) when a step fails and no test says why, before it refines the whole
    /// skeleton again from the start; 0 never steps back.
    #[arg(long, default_value_t = Options::default().step_backs)]
    pub step_backs: usize,
    /// Seconds one solve may take: a positive number, or `inf` (as any limit above 1e9 s) for none.
    #[arg(
        long,
        value_name = "SECONDS",
        default_value = "10",
        value_parser = values::time_limit,
        allow_negative_numbers = true
    )]
    pub time_limit: TimeLimit,
    /// Choose among the candidates by cost plus the future cost this model file (from `atamp
    /// train`) estimates from each plan's final state: Algorithm 1. Without it, the cheapest.
    #[arg(long)]
    pub anticipatory: Option<PathBuf>,
    /// The featurisation the model was trained with, when the domain has several.
    #[arg(long, requires = "anticipatory")]
    pub features: Option<String>,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

fn model_error(error: TampError) -> CommandError {
    let code = match error {
        TampError::BadCost { .. } => "atamp::run::bad_cost",
        _ => "atamp::run::model",
    };
    fail(code, &error, error.help().unwrap_or("check the domain and scene with `atamp check`"))
}

/// Runs `atamp run`, returning the exit code.
pub fn run(arguments: &RunArguments) -> Result<i32, CommandError> {
    if let Some(path) = &arguments.anticipatory {
        // The estimator reads the model file itself: refuse a device or a pipe before it does.
        check_input(path, arguments.input.limit()).map_err(|error| error.command_error(path))?;
    }
    let codes = SceneCodes { no_scene: "atamp::run::no_scene", unknown_scene: "atamp::run::unknown_scene" };
    let (program, scene) = arguments.scene.compile(&arguments.domain, codes, arguments.input.limit())?;
    let model = Model::new(&program, scene).map_err(model_error)?;
    let wants_viewer = arguments.render.iter().any(|r| matches!(r, values::Render::Viewer(_)));
    if wants_viewer {
        // Refused before planning, not after.
        playable(&model).map_err(|error| {
            fail(
                "atamp::run::planar_viewer",
                &error,
                error.help().unwrap_or("draw it with `--render FILE.svg`"),
            )
        })?;
    }
    let defaults = Options::default();
    let options = Options {
        max_skeletons: arguments.skeletons,
        samples_per_step: arguments.samples_per_step,
        step_backs: arguments.step_backs,
        route_variants: arguments.route_variants,
        time_limit: arguments.time_limit.duration(),
        ..defaults
    };
    let settings = options.settings.clone();
    let mut planner = Planner::new(&model, options).map_err(model_error)?;
    let generated = !model.scene.placements.is_empty();
    let start = start(&model, arguments.scene.scene_seed, &settings).map_err(model_error)?;
    let pairs = start.overlaps().map_err(model_error)?;
    if !pairs.is_empty() {
        let list: Vec<String> = pairs.iter().map(|(a, b)| format!("`{a}` and `{b}`")).collect();
        return Err(fail(
            "atamp::run::overlap",
            format!("scene `{}` starts with bodies overlapping: {}", model.scene.name, list.join(", ")),
            "move them apart in the scene's `:init` (shapes are in the domain's `(:shape …)`)",
        ));
    }
    let anticipation = match &arguments.anticipatory {
        Some(path) => Some(
            Anticipation::load(&program, &model, path, arguments.features.as_deref()).map_err(|error| {
                fail(
                    "atamp::run::model_file",
                    &error,
                    error.help().unwrap_or("give a model file `atamp train` wrote"),
                )
            })?,
        ),
        None => None,
    };
    let mut estimate = |plans: &[TampPlan]| match &anticipation {
        Some(anticipation) => anticipation.estimate(&model, plans),
        None => myopic(plans),
    };
    let plans = match (arguments.task.as_slice(), arguments.sequence) {
        ([], Some(length)) => run_tasks(&mut planner, &start, length, arguments, &mut estimate)?,
        ([], None) => return Ok(exit::BAD_INPUT),
        (tasks, _) => run_given(&mut planner, &start, tasks, arguments, &mut estimate)?,
    };
    let file = PlanFile {
        version: PLAN_FILE_VERSION,
        domain: model.domain.name.clone(),
        scene: model.scene.name.clone(),
        scene_file: arguments.scene.scene.as_ref().map(|path| path.display().to_string()),
        scene_seed: generated.then_some(arguments.scene.scene_seed),
        seed: arguments.sampling.seed,
        candidates: arguments.sampling.candidates,
        tasks: plans.iter().map(|p| PlannedTask::of(&model, p)).collect(),
    };
    // Each output is written whole (a temporary file, then renamed): a run killed at any point
    // leaves a file as it was or complete.
    if let Some(path) = &arguments.plan_file {
        let text = file.to_ron().map_err(|error| write_error(path, error))?;
        atamp_experiment::store::write_atomically(path, &text).map_err(|message| write_failed(&message))?;
    }
    // The viewer plays the same timed motions the trajectory file holds.
    let timed = if arguments.trajectory.is_some() || wants_viewer {
        let planner = if arguments.anticipatory.is_some() { "AntTAMP" } else { "Myopic" };
        Some(trajectories(&model, planner, &plans, &TrajectorySettings::default()).map_err(model_error)?)
    } else {
        None
    };
    if let (Some(path), Some((file, seconds))) = (&arguments.trajectory, &timed) {
        let text = file.to_json().map_err(|error| write_error(path, error))?;
        atamp_experiment::store::write_atomically(path, &text).map_err(|message| write_failed(&message))?;
        let total: f64 = seconds.iter().sum();
        println!(
            "execution {total:.1} s ({})",
            seconds.iter().map(|s| format!("{s:.1}")).collect::<Vec<_>>().join(" + ")
        );
    }
    for render in &arguments.render {
        let (path, text) = match (render, &timed) {
            (values::Render::TopView(path), _) => (path, atamp_tamp::render::render(&model, &plans)),
            (values::Render::Viewer(path), Some((file, _))) => {
                let plan = viewer_plan(&model, &plans, file).map_err(model_error)?;
                (path, super::page::page(&plan).map_err(|error| write_error(path, error))?)
            }
            (values::Render::Viewer(_), None) => continue,
        };
        atamp_experiment::store::write_atomically(path, &text).map_err(|message| write_failed(&message))?;
        if matches!(render, values::Render::Viewer(_)) && !super::page::has_bundle() {
            eprintln!(
                "warning: {} says the viewer bundle is missing: build it with `make viewer`, then rebuild atamp",
                path.display()
            );
        }
    }
    Ok(exit::SUCCESS)
}

/// A failed write, whose message names the file already.
fn write_failed(message: &str) -> CommandError {
    fail("atamp::run::write", message, "check the folder exists and is writable")
}

fn write_error(path: &std::path::Path, error: impl std::fmt::Display) -> CommandError {
    fail(
        "atamp::run::write",
        format!("cannot write {}: {error}", path.display()),
        "check the folder exists and is writable",
    )
}

/// Validates a plan before it is shown.
fn checked(planner: &mut Planner<'_>, decision: &Decision) -> Result<(), CommandError> {
    let Some(plan) = &decision.best else { return Ok(()) };
    validate_solved(planner, plan).map_err(|problem| {
        CommandError::new(
            "atamp::run::invalid_plan",
            format!("the plan for {} failed validation: {problem}", plan.task),
            "this is a bug in atamp: please report it with the command line",
            exit::INTERNAL_INVALID_PLAN,
        )
    })
}

/// Solves the given tasks in order, each from the state the last one's plan ended in. Every
/// task is read before any is solved, so a misspelt second task fails at once. The first task's
/// candidates are seeded by `--seed` as a lone task's are; task i's (from 0) by the seed derived
/// from it and i.
fn run_given(
    planner: &mut Planner<'_>,
    start: &Situation,
    tasks: &[String],
    arguments: &RunArguments,
    estimate: &mut Estimator<'_>,
) -> Result<Vec<TampPlan>, CommandError> {
    let instances = tasks
        .iter()
        .map(|task| {
            parse(planner.model(), task).map_err(|error| {
                fail("atamp::run::task", &error, error.help().unwrap_or("write the task as `(NAME ARG…)`"))
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut situation = start.clone();
    let mut plans = Vec::new();
    for (index, (task, instance)) in tasks.iter().zip(&instances).enumerate() {
        let seed = match index {
            0 => arguments.sampling.seed,
            i => atamp_keys::derive_seed(arguments.sampling.seed, i as u64),
        };
        let plan = run_task(planner, &situation, task, instance, seed, arguments, estimate)?;
        if index + 1 < tasks.len() {
            situation = Situation::new(planner.model(), plan.end.clone(), &planner.options().settings)
                .map_err(model_error)?;
        }
        plans.push(plan);
    }
    if plans.len() > 1 {
        let total: f64 = plans.iter().map(|p| p.cost).sum();
        println!("total cost over {} tasks: {total:.2}", plans.len());
    }
    Ok(plans)
}

/// Decides one task from `start` and prints its plan.
fn run_task(
    planner: &mut Planner<'_>,
    start: &Situation,
    task: &str,
    instance: &atamp_tamp::task::TaskInstance,
    seed: u64,
    arguments: &RunArguments,
    estimate: &mut Estimator<'_>,
) -> Result<TampPlan, CommandError> {
    let decision = decide(planner, start, instance, seed, arguments.sampling.candidates, estimate)
        .map_err(model_error)?;
    checked(planner, &decision)?;
    let Some(plan) = decision.best.clone() else {
        let report = decision.failure.unwrap_or_else(|| NoPlan {
            task: task.to_string(),
            reason: NoPlanReason::Unexplained,
            skeletons: Vec::new(),
            asserted: Vec::new(),
        });
        return Err(no_plan(&report));
    };
    print!("{}", decision.describe(&plan));
    Ok(plan)
}

fn run_tasks(
    planner: &mut Planner<'_>,
    start: &Situation,
    length: usize,
    arguments: &RunArguments,
    estimate: &mut Estimator<'_>,
) -> Result<Vec<TampPlan>, CommandError> {
    let model = planner.model();
    // The task column is as wide as the longest task the distribution can draw.
    let width = instances(model)
        .map_err(model_error)?
        .iter()
        .map(|(t, _)| t.describe(model).len())
        .max()
        .unwrap_or(0);
    println!("{:>4}  {:<width$} {:>10}  {:>5}", "task", "", "cost", "moved");
    let (tasks, _) = run_sequence(
        planner,
        start,
        length,
        arguments.sampling.seed,
        arguments.sampling.candidates,
        estimate,
        |index, done: &atamp_tamp::decide::SequenceTask| match &done.decision.best {
            Some(plan) => {
                println!(
                    "{:>4}  {:<width$} {:>10.2}  {:>5}",
                    index + 1,
                    plan.task,
                    plan.cost,
                    plan.moved(model)
                )
            }
            // Why, in the solve's own words: the whole report is the single-task run's.
            None => {
                println!(
                    "{:>4}  {:<width$} {:>10}  ({})",
                    index + 1,
                    done.task.describe(model),
                    "no plan",
                    done.decision
                        .failure
                        .as_ref()
                        .and_then(|f| f.explain().into_iter().next())
                        .unwrap_or_default()
                )
            }
        },
    )
    .map_err(model_error)?;
    let mut plans = Vec::new();
    for task in &tasks {
        checked(planner, &task.decision)?;
        plans.extend(task.decision.best.clone());
    }
    let total: f64 = plans.iter().map(|p| p.cost).sum();
    let failed = tasks.len() - plans.len();
    println!(
        "average cost per task: {:.2} over {} tasks{}",
        // An empty sum of floats is -0.0: no plans average 0.
        total / plans.len().max(1) as f64 + 0.0,
        plans.len(),
        if failed > 0 { format!(" ({failed} without a plan)") } else { String::new() }
    );
    Ok(plans)
}

/// Why a task has no plan, with the exit code its reason has.
fn no_plan(report: &NoPlan) -> CommandError {
    let lines = report.explain();
    let exit = match report.reason {
        NoPlanReason::SymbolicallyUnsolvable => exit::UNSOLVABLE,
        NoPlanReason::Unexplained | NoPlanReason::ArmPaths => exit::REFINEMENT_FAILED,
        NoPlanReason::SkeletonLimit(_) => exit::SKELETON_LIMIT,
        NoPlanReason::TimeLimit => exit::TIME_LIMIT,
    };
    let message = format!("no plan for {}: {}", report.task, lines.first().map_or("", String::as_str));
    let notes = lines.iter().skip(1).cloned().collect();
    CommandError { notes, ..CommandError::new("atamp::run::no_plan", message, report.help(), exit) }
}
