//! `atamp eval EXPERIMENT.ron [--quick]`: the paper's evaluation as one resumable pipeline. It
//! labels the dataset (`atamp datagen`) and trains the estimator (`atamp train`) unless the model
//! file is there, then runs the trials in parallel: per trial one random scene, one task
//! sequence and one prepared state, shared by the four planners (Myopic, AntTAMP, Prep+Myopic,
//! Prep+AntTAMP). Each finished trial is written whole, so a killed run continues from its
//! finished trials; every result depends on seeds only, never on the thread count. At the end it
//! prints the table and writes `results.ron`, `results.csv`, the plot and the Markdown report.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

use atamp_tamp::decide::candidate_seed;
use atamp_tamp::evaluate::{run_trial, TrialRecord, TrialSpec};
use atamp_tamp::generate::start;
use atamp_tamp::plot::plot_by_position;
use atamp_tamp::prepare::AnnealOptions;
use atamp_tamp::summary::summarise;
use atamp_tamp::{Model, Options, Planner, Situation, TampError, TampPlan};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::estimator::Anticipation;
use super::experiment::{Experiment, Paths};
use super::inputs::compile_domain;
use super::trials::{
    differences, digest, to_ron, write_atomically, EvalManifest, StageTimes, Store, TRIALS_VERSION,
};
use super::{datagen, exit, report, train};

/// Arguments of `atamp eval`.
#[derive(clap::Args)]
pub struct EvalArguments {
    /// The experiment file (`domains/namo/experiment.ron`).
    pub experiment: PathBuf,
    /// Run the experiment's small pipeline (its `quick` section) instead of the full one.
    #[arg(long)]
    pub quick: bool,
    /// Write every output into this folder instead of the pipeline's `out` (the report too).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads (default: every core). Results are the same for any number.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run nothing: rewrite the results, the plot and the report from the finished trials.
    #[arg(long)]
    pub report_only: bool,
    /// With `--report-only`, write nothing: exit 1 when a results file or the report is not
    /// what the trials give.
    #[arg(long, requires = "report_only")]
    pub check: bool,
}

fn fail(code: &str, message: impl std::fmt::Display, help: impl std::fmt::Display) -> i32 {
    eprintln!("error[atamp::eval::{code}]: {message}");
    eprintln!("  help: {help}");
    exit::BAD_INPUT
}

/// Runs `atamp eval`, returning the exit code.
pub fn run(arguments: &EvalArguments) -> i32 {
    let experiment = match Experiment::read(&arguments.experiment) {
        Ok(experiment) => experiment,
        Err(message) => {
            return fail(
                "experiment",
                message,
                "see the book's `atamp eval` page for the experiment file's fields",
            )
        }
    };
    let pipeline = experiment.pipeline(arguments.quick).clone();
    let paths = experiment.paths(&arguments.experiment, &pipeline, arguments.out.as_deref());
    if let Err(error) = std::fs::create_dir_all(&paths.out) {
        return fail(
            "write",
            format!("cannot create {}: {error}", paths.out.display()),
            "give a writable `--out`",
        );
    }
    let store = Store::new(&paths.out);
    if !arguments.report_only {
        let threads = arguments
            .threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get));
        if threads == 0 {
            return fail("threads", "`--threads` must be at least 1", "leave it out to use every core");
        }
        if let Err(code) = run_stages(arguments, &experiment, &paths, &store, threads) {
            return code;
        }
    }
    write_outputs(arguments, &experiment, &paths, &store)
}

/// Labels, trains and runs the trials still missing.
fn run_stages(
    arguments: &EvalArguments,
    experiment: &Experiment,
    paths: &Paths,
    store: &Store,
    threads: usize,
) -> Result<(), i32> {
    let pipeline = experiment.pipeline(arguments.quick);
    let mut times =
        store.stage_times().map_err(|m| fail("results", m, "remove the results folder's `stages.ron`"))?;
    times.threads = threads;
    times.cores = std::thread::available_parallelism().map_or(0, std::num::NonZeroUsize::get);
    let model_path = paths.model();
    if !model_path.exists() {
        println!("== datagen: {} states into {}", pipeline.datagen.states, paths.data().display());
        let started = Instant::now();
        let code = datagen::run(&datagen::DatagenArguments {
            domain: paths.domain.clone(),
            states: pipeline.datagen.states,
            out: paths.data(),
            shard: None,
            threads: Some(threads),
            candidates: pipeline.datagen.candidates,
            seed: pipeline.datagen.seed,
            part_size: 100,
            penalty: atamp_tamp::anticipate::DEFAULT_PENALTY,
            quiet: false,
        });
        times.datagen_s += started.elapsed().as_secs_f64();
        save_times(store, &times)?;
        if code != exit::SUCCESS {
            return Err(code);
        }
        println!("== train: {} epochs into {}", pipeline.train.epochs, model_path.display());
        let started = Instant::now();
        let defaults = atamp_learn::TrainOptions::default();
        let code = train::run(&train::TrainArguments {
            data: paths.data(),
            domain: paths.domain.clone(),
            out: model_path.clone(),
            epochs: pipeline.train.epochs,
            batch_size: defaults.batch_size,
            learning_rate: defaults.learning_rate,
            seed: pipeline.train.seed,
            held_out: defaults.held_out_fraction,
            features: None,
            raw_labels: false,
        });
        // Training does not resume, so its time is that of the run that made the model.
        times.train_s = started.elapsed().as_secs_f64();
        save_times(store, &times)?;
        if code != exit::SUCCESS {
            return Err(code);
        }
    } else {
        check_training(&model_path, &pipeline.train)?;
        println!("== {} exists: datagen and train skipped (remove it to train again)", model_path.display());
    }
    let started = Instant::now();
    let outcome = run_trials(arguments, experiment, paths, store, threads);
    times.eval_s += started.elapsed().as_secs_f64();
    save_times(store, &times)?;
    outcome
}

/// Refuses a model file that says it was trained with other epochs or another seed than the
/// pipeline's: its trials would not be the experiment's.
fn check_training(model_path: &Path, train: &super::experiment::TrainStage) -> Result<(), i32> {
    let header = atamp_learn::read_header(model_path)
        .map_err(|e| fail("model_file", e, "remove the model file to train it again"))?;
    if let Some(training) = header.training {
        let (epochs, seed) = (training.options.epochs, training.report.seed);
        if (epochs, seed) != (train.epochs, train.seed) {
            return Err(fail(
                "model_file",
                format!(
                    "{} was trained for {epochs} epochs with seed {seed}, the experiment asks for {} with seed {}",
                    model_path.display(),
                    train.epochs,
                    train.seed
                ),
                "remove the model file to train it again, or restore the experiment's `train` settings",
            ));
        }
    }
    Ok(())
}

fn save_times(store: &Store, times: &StageTimes) -> Result<(), i32> {
    store.write_stage_times(times).map_err(|m| fail("write", m, "check the output folder is writable"))
}

/// Runs the trials that are not finished yet, then gathers them all.
fn run_trials(
    arguments: &EvalArguments,
    experiment: &Experiment,
    paths: &Paths,
    store: &Store,
    threads: usize,
) -> Result<(), i32> {
    let eval = &experiment.pipeline(arguments.quick).eval;
    let program = compile_domain(&paths.domain, &[])?;
    let Some(scene) = program.scenes.iter().position(|s| !s.placements.is_empty()) else {
        return Err(fail(
            "no_scene",
            "the domain defines no scene with `(:place …)` to draw trials from",
            "add a generated scene",
        ));
    };
    let model = Model::new(&program, scene).map_err(|e| tamp_error(&e))?;
    let model_path = paths.model();
    let manifest = EvalManifest {
        version: TRIALS_VERSION,
        domain: model.domain.name.clone(),
        model_digest: digest(&model_path).map_err(|m| fail("model_file", m, "train the model again"))?,
        tasks: eval.tasks,
        candidates: eval.candidates,
        iterations: eval.iterations,
        scene_seed: eval.scene_seed,
        seed: eval.seed,
    };
    match store.manifest().map_err(|m| fail("results", m, "remove the results folder to start afresh"))? {
        Some(found) => {
            let differing = differences(&found, &manifest);
            if !differing.is_empty() {
                return Err(fail(
                    "results",
                    format!(
                        "{} holds trials run with other settings: {}",
                        paths.out.display(),
                        differing.join("; ")
                    ),
                    "restore the experiment's settings to resume, or give another `--out`",
                ));
            }
        }
        None => {
            store.write_manifest(&manifest).map_err(|m| fail("write", m, "check the folder is writable"))?
        }
    }
    // Loaded once here, so that a model of another featurisation is reported before any work.
    Anticipation::load(&program, &model, &model_path, None)
        .map_err(|e| fail("model_file", &e, "train the model again"))?;
    let done = store
        .read()
        .map_err(|m| fail("results", m, "remove the damaged trial file to run that trial again"))?;
    let pending: Vec<u64> = (0..eval.trials).filter(|t| !done.contains_key(t)).collect();
    println!(
        "== eval: {} trials × {} tasks × 4 planners at {} candidates, {} preparation iterations ({} finished, {} to run)",
        eval.trials,
        eval.tasks,
        eval.candidates,
        eval.iterations,
        done.len(),
        pending.len()
    );
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| {
        fail("threads", format!("cannot start {threads} threads: {e}"), "give fewer `--threads`")
    })?;
    let bar = progress_bar(pending.len() as u64);
    let finished = Mutex::new(done);
    let outcome: Result<(), String> = pool.install(|| {
        pending.par_iter().try_for_each(|&trial| {
            let record = one_trial(&program, &model, &model_path, eval, trial).map_err(|e| e.to_string())?;
            store.write_trial(&record)?;
            if let Ok(mut finished) = finished.lock() {
                finished.insert(trial, record);
            }
            bar.inc(1);
            Ok(())
        })
    });
    bar.finish_and_clear();
    outcome
        .map_err(|message| fail("trial", message, "fix the cause and run again: finished trials are kept"))?;
    let finished = finished.into_inner().unwrap_or_default();
    store.gather(&finished).map_err(|m| fail("write", m, "check the folder is writable"))
}

/// One trial, from its index alone.
fn one_trial(
    program: &atamp_compiler::ir::Program,
    model: &Model,
    model_path: &Path,
    eval: &super::experiment::EvalStage,
    trial: u64,
) -> Result<TrialRecord, TampError> {
    let options = Options::default();
    let settings = options.settings.clone();
    let mut planner = Planner::new(model, options)?;
    // One estimator per trial: tch modules are not shared across threads.
    let anticipation = Anticipation::load(program, model, model_path, None)?;
    let spec = TrialSpec {
        trial,
        scene_seed: eval.scene_seed + trial,
        sequence_seed: candidate_seed(eval.seed, 2 * trial),
        prepare_seed: candidate_seed(eval.seed, 2 * trial + 1),
        tasks: eval.tasks,
        candidates: eval.candidates,
        anneal: AnnealOptions { iterations: eval.iterations, ..AnnealOptions::default() },
    };
    let start = start(model, spec.scene_seed, &settings)?;
    let mut plans = |plans: &[TampPlan]| anticipation.estimate(model, plans);
    let mut situation =
        |situation: &Situation| -> Result<f64, TampError> { anticipation.estimate_one(model, situation) };
    run_trial(&mut planner, &start, &spec, &mut plans, &mut situation)
}

/// Writes (or, with `--check`, compares) the results, the plot and the report.
fn write_outputs(arguments: &EvalArguments, experiment: &Experiment, paths: &Paths, store: &Store) -> i32 {
    let trials = match store.read() {
        Ok(trials) => trials,
        Err(message) => return fail("results", message, "run `atamp eval` again to redo the damaged trial"),
    };
    let times = match store.stage_times() {
        Ok(times) => times,
        Err(message) => return fail("results", message, "remove `stages.ron`"),
    };
    // The experiment's trials: a folder may hold more, run when it asked for more.
    let wanted = experiment.pipeline(arguments.quick).eval.trials;
    let ordered: Vec<&TrialRecord> = trials.values().filter(|t| t.trial < wanted).collect();
    if ordered.is_empty() {
        return fail(
            "results",
            format!("{} holds no finished trial", paths.out.display()),
            "run `atamp eval` without `--report-only`",
        );
    }
    let summary = summarise(&ordered);
    let pipeline = experiment.pipeline(arguments.quick);
    print!("{}", report::table(&summary, experiment));
    let plot_path = paths.out.join("cost-per-task.svg");
    let plot_link = relative_link(&paths.report, &plot_path);
    let results = report::Results { title: &experiment.title, pipeline, summary: &summary, stages: &times };
    let results_text = match to_ron(&results) {
        Ok(text) => text,
        Err(message) => return fail("write", message, "this is a bug in atamp"),
    };
    let files: Vec<(PathBuf, String)> = vec![
        (paths.out.join("results.ron"), results_text),
        (paths.out.join("results.csv"), report::csv(&ordered)),
        (plot_path, plot_by_position(&summary, &format!("{}: average cost of each task", experiment.title))),
        (
            paths.report.clone(),
            report::markdown(
                experiment,
                &arguments.experiment,
                arguments.quick,
                paths,
                &summary,
                &times,
                &plot_link,
            ),
        ),
    ];
    let mut stale = Vec::new();
    for (path, text) in &files {
        if arguments.check {
            if std::fs::read_to_string(path).ok().as_deref() != Some(text.as_str()) {
                stale.push(path.display().to_string());
            }
        } else if let Err(message) = write_atomically(path, text) {
            return fail("write", message, "check the folder is writable");
        }
    }
    if !stale.is_empty() {
        eprintln!("error[atamp::eval::stale]: not what the trials give: {}", stale.join(", "));
        eprintln!("  help: rewrite them with `atamp eval {} --report-only`", arguments.experiment.display());
        return exit::WOULD_REFORMAT;
    }
    if !arguments.check {
        println!("wrote {} and the results in {}", paths.report.display(), paths.out.display());
    }
    exit::SUCCESS
}

/// `target` as a link from the file `from` (relative when `target` is inside `from`'s folder).
fn relative_link(from: &Path, target: &Path) -> String {
    let folder = from.parent().unwrap_or(Path::new(""));
    match target.strip_prefix(folder) {
        Ok(inside) => inside.display().to_string(),
        Err(_) => std::path::absolute(target).unwrap_or_else(|_| target.to_path_buf()).display().to_string(),
    }
}

fn tamp_error(error: &TampError) -> i32 {
    fail("model", error, error.help().unwrap_or("check the domain and scene with `atamp check`"))
}

fn progress_bar(trials: u64) -> ProgressBar {
    // Drawn on stderr, and only when it is a terminal (indicatif hides it otherwise).
    let bar = ProgressBar::new(trials);
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] [{wide_bar}] {pos}/{len} trials, ETA {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
