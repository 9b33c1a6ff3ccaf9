//! `atamp eval EXPERIMENT.ron [--quick]`: the arguments of [`atamp_experiment::eval`], the
//! paper's evaluation as one resumable pipeline; its progress bars, its table, and the trainer
//! it is given: the `atamp-train` executable, so that only training loads libtorch.

use std::path::PathBuf;

use atamp_experiment::datagen::Shard;
use atamp_experiment::eval::{Evaluation, Event, Stage, TrainRequest};
use atamp_experiment::schema::Experiment;
use atamp_experiment::ExperimentError;
use indicatif::{ProgressBar, ProgressStyle};

use super::error::{fail, CommandError};
use super::inputs::compile_domain;
use super::read::{read_text, InputArguments};
use super::{exit, train};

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
    /// Run one stage only, for a cluster: `datagen` (label the dataset, or `--shard` of it),
    /// `train` (train and check labels: needs the whole dataset), `trials` (run the trials, or
    /// `--shard` of them, into the results folder's `trials/`), `report` (gather every trial and
    /// write the results and the report). Without it, every stage runs in turn.
    #[arg(long, value_enum, conflicts_with = "report_only")]
    pub stage: Option<StageArgument>,
    /// With `--stage datagen` or `--stage trials`: run shard K of N (from 1), the parts or
    /// trials whose index is K − 1 modulo N, so that N machines share one results folder.
    #[arg(long, value_name = "K/N", requires = "stage", value_parser = shard)]
    pub shard: Option<Shard>,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

/// The stages `--stage` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StageArgument {
    /// Label the dataset.
    Datagen,
    /// Train the estimator (and run the label check).
    Train,
    /// Run the trials.
    Trials,
    /// Gather the trials, write the results and the report.
    Report,
}

impl StageArgument {
    fn stage(self) -> Stage {
        match self {
            StageArgument::Datagen => Stage::Datagen,
            StageArgument::Train => Stage::Train,
            StageArgument::Trials => Stage::Trials,
            StageArgument::Report => Stage::Report,
        }
    }
}

/// `K/N`, `1 ≤ K ≤ N`.
fn shard(text: &str) -> Result<Shard, String> {
    Shard::parse(text).ok_or_else(|| format!("`{text}` is not K/N with 1 <= K <= N, e.g. `2/4`"))
}

/// Runs `atamp eval`, returning the exit code.
pub fn run(arguments: &EvalArguments) -> Result<i32, CommandError> {
    let limit = arguments.input.limit();
    let text = read_text(&arguments.experiment, limit)
        .map_err(|error| error.command_error(&arguments.experiment))?;
    let experiment = Experiment::parse(&text, &arguments.experiment).map_err(|message| {
        fail(
            "atamp::eval::experiment",
            message,
            "see the book's `atamp eval` page for the experiment file's fields",
        )
    })?;
    let pipeline = experiment.pipeline(arguments.quick).clone();
    let paths = experiment.paths(&arguments.experiment, &pipeline, arguments.out.as_deref());
    std::fs::create_dir_all(&paths.out).map_err(|error| {
        fail(
            "atamp::eval::write",
            format!("cannot create {}: {error}", paths.out.display()),
            "give a writable `--out`",
        )
    })?;
    let evaluation = Evaluation {
        experiment: &experiment,
        experiment_file: &arguments.experiment,
        quick: arguments.quick,
        paths: &paths,
    };
    if !arguments.report_only {
        let threads = arguments
            .threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get));
        if threads == 0 {
            return Err(fail(
                "atamp::eval::threads",
                "`--threads` must be at least 1",
                "leave it out to use every core",
            ));
        }
        let program = compile_domain(&paths.domain, &[], limit)?;
        let bar = ProgressBar::new(0);
        restart(&bar, pipeline.datagen.states, "states");
        let events = |event: Event| match event {
            Event::Stage(line) => bar.suspend(|| println!("{line}")),
            Event::TrialsStarting(trials) => restart(&bar, trials, "trials"),
            Event::StateLabelled | Event::TrialFinished => bar.inc(1),
        };
        let stage = arguments.stage.map(StageArgument::stage);
        let shard = arguments.shard.unwrap_or(Shard::ALL);
        if shard != Shard::ALL && !matches!(stage, Some(Stage::Datagen | Stage::Trials)) {
            return Err(CommandError::new(
                "atamp::eval::shard",
                "`--shard` splits only the datagen and trials stages",
                "give `--stage datagen` or `--stage trials` with it; train and report run once",
                exit::USAGE,
            ));
        }
        let outcome = evaluation.run_stage(stage, shard, &program, threads, &trainer, &events);
        bar.finish_and_clear();
        outcome?;
    }
    // The datagen, train and trials stages leave the report to the report stage.
    if matches!(arguments.stage, Some(StageArgument::Datagen | StageArgument::Train | StageArgument::Trials))
    {
        return Ok(exit::SUCCESS);
    }
    let outputs = evaluation.outputs(arguments.check)?;
    print!("{}", outputs.table);
    if !outputs.stale.is_empty() {
        return Err(CommandError::new(
            "atamp::eval::stale",
            format!("not what the trials give: {}", outputs.stale.join(", ")),
            format!("rewrite them with `atamp eval {} --report-only`", arguments.experiment.display()),
            exit::WOULD_REFORMAT,
        ));
    }
    if !arguments.check {
        println!("wrote {} and the results in {}", paths.report.display(), paths.out.display());
    }
    Ok(exit::SUCCESS)
}

/// Trains as `atamp train` would, with the pipeline's epochs and seed and the defaults otherwise.
fn trainer(request: &TrainRequest<'_>) -> Result<(), ExperimentError> {
    let arguments: Vec<std::ffi::OsString> = vec![
        request.data.into(),
        "--domain".into(),
        request.domain.into(),
        "--out".into(),
        request.out.into(),
        "--epochs".into(),
        request.stage.epochs.to_string().into(),
        "--seed".into(),
        request.stage.seed.to_string().into(),
    ];
    match train::run_trainer(&arguments) {
        Ok(exit::SUCCESS) => Ok(()),
        Ok(code) => Err(ExperimentError::reported("atamp::eval::train", code)),
        Err(error) => Err(ExperimentError::internal(
            "atamp::eval::train",
            error.message,
            error.help.unwrap_or_default(),
        )),
    }
}

/// Points the bar at a new stage of `length` steps.
fn restart(bar: &ProgressBar, length: u64, what: &str) {
    // Drawn on stderr, and only when it is a terminal (indicatif hides it otherwise).
    bar.set_length(length);
    bar.set_position(0);
    let template =
        format!("{{spinner}} [{{elapsed_precise}}] [{{wide_bar}}] {{pos}}/{{len}} {what}, ETA {{eta}}");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        bar.set_style(style.progress_chars("=> "));
    }
}
