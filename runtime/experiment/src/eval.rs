//! The paper's evaluation as one resumable pipeline: label the dataset and train the estimator
//! unless the model file is there, then run the trials in parallel (per trial one random scene,
//! one task sequence and one prepared state, shared by Myopic, AntTAMP, Prep+Myopic and
//! Prep+AntTAMP), each written whole as it finishes, and from the finished trials the results,
//! the plot and the report. Every result depends on seeds only, never on the thread count.
//!
//! Training is the caller's ([`Trainer`]): it links libtorch, which this crate does not.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

use atamp_compiler::ir::Program;
use atamp_keys::derive_seed;
use atamp_tamp::generate::start;
use atamp_tamp::prepare::AnnealOptions;
use atamp_tamp::strip::{strip, StripRow};
use atamp_tamp::{ContinuousState, Model, Options, Planner, Situation, TampError, TampPlan};
use rayon::prelude::*;

use crate::blocking::BlockingMeasure;
use crate::datagen::{self, generated_model, Shard};
use crate::error::ExperimentError;
use crate::estimator::Anticipation;
use crate::estimator_report;
use crate::evaluate::{run_trial, ExactLabels, TrialRecord, TrialSpec, PLANNERS};
use crate::label::DatasetSpec;
use crate::label_check::{self, CheckSpec, LabelCheck};
use crate::plot::plot_by_position;
use crate::report;
use crate::schema::{EvalStage, Experiment, Paths, TrainStage};
use crate::store::{
    differences, digest, to_ron, write_atomically, EvalManifest, StageTimes, Store, TRIALS_VERSION,
};
use crate::summary::summarise;

/// What the pipeline asks the trainer for: fit the estimator to `data` and write `out`.
pub struct TrainRequest<'a> {
    /// The dataset folder.
    pub data: &'a Path,
    /// The domain (its folder or entry file).
    pub domain: &'a Path,
    /// The model file to write.
    pub out: &'a Path,
    /// The pipeline's training stage: epochs and seed.
    pub stage: &'a TrainStage,
}

/// Trains a model as asked (the CLI runs `atamp-train`).
pub type Trainer<'a> = dyn Fn(&TrainRequest<'_>) -> Result<(), ExperimentError> + 'a;

/// What the pipeline reports as it goes, for the caller to show.
pub enum Event {
    /// A stage starts or is skipped: one line to show.
    Stage(String),
    /// The trials start: how many there are to run.
    TrialsStarting(u64),
    /// A dataset state was labelled.
    StateLabelled,
    /// A trial finished.
    TrialFinished,
}

/// The trial the strip draws: the first, as the paper's figure 5 does.
const STRIP_TRIAL: u64 = 0;
/// The strip's file in the output folder.
pub const STRIP_FILE: &str = "trial-0.svg";

/// An evaluation: the experiment, which pipeline and where its files go.
pub struct Evaluation<'a> {
    /// The experiment file's contents.
    pub experiment: &'a Experiment,
    /// The experiment file, as given (the report names it in its commands).
    pub experiment_file: &'a Path,
    /// Whether the `quick` pipeline runs.
    pub quick: bool,
    /// Where the domain, the outputs and the report are.
    pub paths: &'a Paths,
}

/// One stage of the pipeline, run on its own (`atamp eval --stage`), so that a cluster can run
/// each where it fits: the sharded ones as job arrays over a shared results folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Label the dataset (or one shard of its parts).
    Datagen,
    /// Train the estimator on the whole dataset, and run the label check if the experiment has
    /// one.
    Train,
    /// Run the trials (or one shard of them) that are not finished.
    Trials,
    /// Gather every trial; the caller then writes the results and the report.
    Report,
}

impl Evaluation<'_> {
    /// Labels, trains and runs the trials still missing, on `threads` threads.
    pub fn run_stages(
        &self,
        program: &Program,
        threads: usize,
        trainer: &Trainer<'_>,
        events: &(dyn Fn(Event) + Sync),
    ) -> Result<(), ExperimentError> {
        self.run_stage(None, Shard::ALL, program, threads, trainer, events)
    }

    /// Runs `stage` alone (every stage when `None`), over `shard` of its parts or trials for the
    /// datagen and trials stages. A sharded run writes no wall times (each machine would
    /// overwrite the others') and leaves the trials for the report stage to gather.
    pub fn run_stage(
        &self,
        stage: Option<Stage>,
        shard: Shard,
        program: &Program,
        threads: usize,
        trainer: &Trainer<'_>,
        events: &(dyn Fn(Event) + Sync),
    ) -> Result<(), ExperimentError> {
        let (paths, pipeline) = (self.paths, self.experiment.pipeline(self.quick));
        let store = Store::new(&paths.out);
        let mut times = store.stage_times().map_err(|m| {
            ExperimentError::bad_input("atamp::eval::results", m, "remove the results folder's `stages.ron`")
        })?;
        let timed = shard == Shard::ALL;
        let save = |times: &StageTimes| if timed { save_times(&store, times) } else { Ok(()) };
        if stage != Some(Stage::Report) {
            times.threads = threads;
            times.cores = std::thread::available_parallelism().map_or(0, std::num::NonZeroUsize::get);
        }
        let runs = |wanted: Stage| stage.is_none() || stage == Some(wanted);
        let model_path = paths.model();
        let model_missing = !model_path.exists();
        if stage == Some(Stage::Datagen) || (stage.is_none() && model_missing) {
            events(Event::Stage(format!(
                "== datagen: {} states into {}{}",
                pipeline.datagen.states,
                paths.data().display(),
                shard_words(shard)
            )));
            let started = Instant::now();
            let labelled = self.datagen(program, shard, threads, events);
            times.datagen_s += started.elapsed().as_secs_f64();
            save(&times)?;
            labelled?;
        }
        if runs(Stage::Train) && model_missing {
            let missing = datagen::pending_states(&paths.data(), &self.dataset_spec(), Shard::ALL);
            if missing > 0 {
                return Err(ExperimentError::bad_input(
                    "atamp::eval::stage",
                    format!(
                        "the dataset in {} lacks {missing} states: training needs it whole",
                        paths.data().display()
                    ),
                    "run `--stage datagen` (every shard of it) first",
                ));
            }
            events(Event::Stage(format!(
                "== train: {} epochs into {}",
                pipeline.train.epochs,
                model_path.display()
            )));
            let started = Instant::now();
            let data = paths.data();
            let trained = trainer(&TrainRequest {
                data: &data,
                domain: &paths.domain,
                out: &model_path,
                stage: &pipeline.train,
            });
            // Training does not resume, so its time is that of the run that made the model.
            times.train_s = started.elapsed().as_secs_f64();
            save(&times)?;
            trained?;
        } else if runs(Stage::Train) || runs(Stage::Trials) {
            check_training(&model_path, &pipeline.train)?;
            if stage.is_none() {
                events(Event::Stage(format!(
                    "== {} exists: datagen and train skipped (remove it to train again)",
                    model_path.display()
                )));
            }
        }
        if runs(Stage::Train) {
            if let Some(check) = &pipeline.datagen.check {
                if store.label_check().map_err(results_error)?.is_none() {
                    events(Event::Stage(format!(
                        "== label check: the first {} states again at {} candidates into {}",
                        check.states,
                        check.candidates,
                        store.label_check_data().display()
                    )));
                    let started = Instant::now();
                    let checked = self.label_check(program, &store, threads, events);
                    times.label_check_s += started.elapsed().as_secs_f64();
                    save(&times)?;
                    store.write_label_check(&checked?).map_err(write_error)?;
                }
            }
        }
        if runs(Stage::Trials) {
            let started = Instant::now();
            let outcome = self.run_trials(program, &store, shard, threads, events);
            times.eval_s += started.elapsed().as_secs_f64();
            save(&times)?;
            outcome?;
        }
        if stage == Some(Stage::Report) {
            self.gather(&store)?;
        }
        Ok(())
    }

    /// Gathers every trial of the experiment into `trials.ron`; an error names those missing.
    fn gather(&self, store: &Store) -> Result<(), ExperimentError> {
        let wanted = self.experiment.pipeline(self.quick).eval.trials;
        let (finished, damaged) = store.read_resuming().map_err(results_error)?;
        let missing: Vec<String> =
            (0..wanted).filter(|t| !finished.contains_key(t)).map(|t| t.to_string()).collect();
        if !missing.is_empty() || !damaged.is_empty() {
            let shown: Vec<String> = missing.iter().take(10).cloned().collect();
            return Err(ExperimentError::bad_input(
                "atamp::eval::stage",
                format!(
                    "{} of {wanted} trials are not finished (trials {}{})",
                    missing.len(),
                    shown.join(", "),
                    if missing.len() > shown.len() { ", …" } else { "" }
                ),
                "run `--stage trials` (every shard of it) first",
            ));
        }
        store.gather(&finished).map_err(write_error)
    }

    /// The dataset the pipeline labels.
    fn dataset_spec(&self) -> DatasetSpec {
        let stage = &self.experiment.pipeline(self.quick).datagen;
        DatasetSpec {
            states: stage.states,
            part_size: 100,
            seed: stage.seed,
            candidates: stage.candidates,
            retries: stage.retries,
            penalty: atamp_tamp::anticipate::DEFAULT_PENALTY,
        }
    }

    fn datagen(
        &self,
        program: &Program,
        shard: Shard,
        threads: usize,
        events: &(dyn Fn(Event) + Sync),
    ) -> Result<(), ExperimentError> {
        let model = generated_model(program, "atamp::datagen::no_scene", "atamp::datagen::model")?;
        let on_state = || events(Event::StateLabelled);
        datagen::generate(&model, &self.dataset_spec(), shard, &self.paths.data(), threads, &on_state)
            .map(|_| ())
    }

    /// Labels the label check's states again and compares ([`crate::label_check`]).
    fn label_check(
        &self,
        program: &Program,
        store: &Store,
        threads: usize,
        events: &(dyn Fn(Event) + Sync),
    ) -> Result<LabelCheck, ExperimentError> {
        let Some(check) = &self.experiment.pipeline(self.quick).datagen.check else {
            return Err(ExperimentError::internal(
                "atamp::eval::label_check",
                "the pipeline asks for no label check",
                "this is a bug in atamp",
            ));
        };
        let model = generated_model(program, "atamp::datagen::no_scene", "atamp::datagen::model")?;
        let on_state = || events(Event::StateLabelled);
        let (dataset, data, folder) = (self.dataset_spec(), self.paths.data(), store.label_check_data());
        let spec = CheckSpec {
            dataset: &dataset,
            data: &data,
            states: check.states,
            candidates: check.candidates,
            folder: &folder,
        };
        label_check::run(&model, &spec, threads, &on_state)
    }

    /// Runs the trials of `shard` that are not finished yet; for every shard at once, then
    /// gathers them all.
    fn run_trials(
        &self,
        program: &Program,
        store: &Store,
        shard: Shard,
        threads: usize,
        events: &(dyn Fn(Event) + Sync),
    ) -> Result<(), ExperimentError> {
        let eval = &self.experiment.pipeline(self.quick).eval;
        let dataset = self.dataset_spec();
        let model = generated_model(program, "atamp::eval::no_scene", "atamp::eval::model")?;
        let model_path = self.paths.model();
        let manifest = EvalManifest {
            version: TRIALS_VERSION,
            domain: model.domain.name.clone(),
            model_digest: digest(&model_path).map_err(|m| {
                ExperimentError::bad_input("atamp::eval::model_file", m, "train the model again")
            })?,
            tasks: eval.tasks,
            candidates: eval.candidates,
            iterations: eval.iterations,
            scene_seed: eval.scene_seed,
            seed: eval.seed,
            exact_labels: eval.exact_labels,
        };
        check_manifest(store, &manifest, &self.paths.out)?;
        // One estimator for every trial: the plain-Rust forward pass is shared across threads.
        let anticipation = Anticipation::load(program, &model, &model_path, None).map_err(|e| {
            ExperimentError::bad_input("atamp::eval::model_file", &e, "train the model again")
        })?;
        let (done, damaged) = store.read_resuming().map_err(|m| {
            ExperimentError::bad_input(
                "atamp::eval::results",
                m,
                "remove the damaged trial file to run that trial again",
            )
        })?;
        for problem in damaged {
            events(Event::Stage(format!(
                "warning: a damaged trial file was removed, to run again: {problem}"
            )));
        }
        let blocking = match &self.experiment.blocking {
            Some(blocking) => Some(BlockingMeasure::resolve(&model, blocking).map_err(|e| {
                ExperimentError::bad_input(
                    "atamp::eval::blocking",
                    e.to_string(),
                    "fix `blocking` in the experiment file",
                )
            })?),
            None => None,
        };
        let pending: Vec<u64> =
            (0..eval.trials).filter(|t| t % shard.count == shard.index && !done.contains_key(t)).collect();
        events(Event::Stage(format!(
            "== eval: {} trials × {} tasks × 4 planners at {} candidates, {} preparation iterations ({} finished, {} to run)",
            eval.trials,
            eval.tasks,
            eval.candidates,
            eval.iterations,
            done.len(),
            pending.len()
        )));
        events(Event::TrialsStarting(pending.len() as u64));
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| {
            ExperimentError::internal(
                "atamp::eval::threads",
                format!("cannot start {threads} threads: {e}"),
                "give fewer `--threads`",
            )
        })?;
        let finished = Mutex::new(done);
        let outcome: Result<(), String> = pool.install(|| {
            pending.par_iter().try_for_each(|&trial| {
                let record = one_trial(
                    &model,
                    &anticipation,
                    eval,
                    &dataset,
                    &blocking,
                    &self.experiment.strip,
                    trial,
                )
                .map_err(|e| e.to_string())?;
                store.write_trial(&record)?;
                if let Ok(mut finished) = finished.lock() {
                    finished.insert(trial, record);
                }
                events(Event::TrialFinished);
                Ok(())
            })
        });
        outcome.map_err(|message| {
            ExperimentError::bad_input(
                "atamp::eval::trial",
                message,
                "fix the cause and run again: finished trials are kept",
            )
        })?;
        if shard != Shard::ALL {
            // The report stage gathers, once every shard has run.
            return Ok(());
        }
        let finished = finished.into_inner().unwrap_or_default();
        store.gather(&finished).map_err(|m| {
            ExperimentError::bad_input("atamp::eval::write", m, "check the folder is writable")
        })?;
        match finished.get(&STRIP_TRIAL) {
            Some(record) if !self.experiment.strip.is_empty() => self.draw_strip(&model, record),
            _ => Ok(()),
        }
    }

    /// Draws trial 0's recorded states as a strip (`strip.svg`), one row per planner the
    /// experiment names, in its order.
    fn draw_strip(&self, model: &Model, record: &TrialRecord) -> Result<(), ExperimentError> {
        let mut states = Vec::new();
        for name in &self.experiment.strip {
            let run = record.planners.iter().find(|p| &p.planner == name).ok_or_else(|| {
                ExperimentError::bad_input(
                    "atamp::eval::strip",
                    format!("`strip` names `{name}`, which is not a planner"),
                    format!("name some of {}", PLANNERS.join(", ")),
                )
            })?;
            let read: Result<Vec<ContinuousState>, TampError> =
                run.states.iter().map(|named| ContinuousState::from_named(model, named)).collect();
            states.push((name.as_str(), read.map_err(|e| ExperimentError::tamp("atamp::eval::strip", &e))?));
        }
        let rows: Vec<StripRow<'_>> =
            states.iter().map(|(name, states)| StripRow { name, states: states.as_slice() }).collect();
        let mut captions = vec![format!("trial {}: the start", record.trial)];
        captions.extend(record.tasks.iter().enumerate().map(|(k, task)| format!("{}. {task}", k + 1)));
        let path = self.paths.out.join(STRIP_FILE);
        write_atomically(&path, &strip(model, &rows, &captions)).map_err(write_error)
    }

    /// Writes the results, the plot and the report from the finished trials, or with `check`
    /// compares them and writes nothing; returns the printed table and the stale files.
    pub fn outputs(&self, check: bool) -> Result<Outputs, ExperimentError> {
        let (experiment, paths) = (self.experiment, self.paths);
        let store = Store::new(&paths.out);
        let trials = store.read().map_err(|m| {
            ExperimentError::bad_input(
                "atamp::eval::results",
                m,
                "run `atamp eval` again to redo the damaged trial",
            )
        })?;
        let times = store
            .stage_times()
            .map_err(|m| ExperimentError::bad_input("atamp::eval::results", m, "remove `stages.ron`"))?;
        // The experiment's trials: a folder may hold more, run when it asked for more.
        let pipeline = experiment.pipeline(self.quick);
        let ordered = wanted_trials(&trials, pipeline.eval.trials);
        if ordered.is_empty() {
            return Err(ExperimentError::bad_input(
                "atamp::eval::results",
                format!("{} holds no finished trial", paths.out.display()),
                "run `atamp eval` without `--report-only`",
            ));
        }
        let summary = summarise(&ordered);
        let plot_path = paths.out.join("cost-per-task.svg");
        let plot_link = relative_link(&paths.report, &plot_path);
        let strip_link =
            (!experiment.strip.is_empty()).then(|| relative_link(&paths.report, &paths.out.join(STRIP_FILE)));
        let results =
            report::Results { title: &experiment.title, pipeline, summary: &summary, stages: &times };
        let results_text = to_ron(&results)
            .map_err(|m| ExperimentError::internal("atamp::eval::write", m, "this is a bug in atamp"))?;
        let title = format!("{}: average cost of each task", experiment.title);
        let estimator = self.estimator_table()?;
        let label_check = store.label_check().map_err(results_error)?;
        let validation = std::fs::read_to_string(paths.out.join("validation.md")).ok();
        let markdown = report::markdown(&report::Sources {
            experiment,
            file: self.experiment_file,
            quick: self.quick,
            paths,
            trials: &ordered,
            summary: &summary,
            stages: &times,
            plot: &plot_link,
            strip: strip_link.as_deref(),
            label_check: label_check.as_ref(),
            validation: validation.as_deref(),
            estimator: &estimator,
        });
        let files: Vec<(PathBuf, String)> = vec![
            (paths.out.join("results.ron"), results_text),
            (paths.out.join("results.csv"), report::csv(&ordered)),
            (plot_path, plot_by_position(&summary, &title)),
            (paths.report.clone(), markdown),
        ];
        let mut stale = Vec::new();
        for (path, text) in &files {
            if check {
                if std::fs::read_to_string(path).ok().as_deref() != Some(text.as_str()) {
                    stale.push(path.display().to_string());
                }
            } else {
                write_atomically(path, text).map_err(|m| {
                    ExperimentError::bad_input("atamp::eval::write", m, "check the folder is writable")
                })?;
            }
        }
        Ok(Outputs { table: report::table(&summary, experiment), stale })
    }
}

impl Evaluation<'_> {
    /// The report's estimator table, from the model file's training record and the peer's file
    /// beside it (a model file without a record, or none, shows how to get one).
    fn estimator_table(&self) -> Result<String, ExperimentError> {
        let training =
            atamp_estimator::read_header(&self.paths.model()).ok().and_then(|header| header.training);
        let peer =
            estimator_report::read_peer(&self.paths.out.join(estimator_report::PEER_FILE)).map_err(|m| {
                ExperimentError::bad_input(
                    "atamp::eval::results",
                    m,
                    format!("run `{}` again, or remove the file", estimator_report::PEER_COMMAND),
                )
            })?;
        Ok(estimator_report::estimator_table(training.as_ref(), peer.as_ref()))
    }
}

/// What [`Evaluation::outputs`] produced.
pub struct Outputs {
    /// The table to print.
    pub table: String,
    /// With `check`, the files that are not what the trials give.
    pub stale: Vec<String>,
}

fn wanted_trials(trials: &BTreeMap<u64, TrialRecord>, wanted: u64) -> Vec<&TrialRecord> {
    trials.values().filter(|t| t.trial < wanted).collect()
}

/// `, shard 2 of 4` for a shard, nothing for the whole.
fn shard_words(shard: Shard) -> String {
    if shard == Shard::ALL {
        String::new()
    } else {
        format!(", shard {} of {}", shard.index + 1, shard.count)
    }
}

/// Refuses a results folder of other settings; writes the manifest of a new one.
fn check_manifest(store: &Store, manifest: &EvalManifest, out: &Path) -> Result<(), ExperimentError> {
    match store.manifest().map_err(|m| {
        ExperimentError::bad_input("atamp::eval::results", m, "remove the results folder to start afresh")
    })? {
        Some(found) => {
            let differing = differences(&found, manifest);
            if differing.is_empty() {
                return Ok(());
            }
            Err(ExperimentError::bad_input(
                "atamp::eval::results",
                format!("{} holds trials run with other settings: {}", out.display(), differing.join("; ")),
                "restore the experiment's settings to resume, or give another `--out`",
            ))
        }
        None => store
            .write_manifest(manifest)
            .map_err(|m| ExperimentError::bad_input("atamp::eval::write", m, "check the folder is writable")),
    }
}

/// Refuses a model file that says it was trained with other epochs or another seed than the
/// pipeline's: its trials would not be the experiment's.
fn check_training(model_path: &Path, train: &TrainStage) -> Result<(), ExperimentError> {
    let header = atamp_estimator::read_header(model_path).map_err(|e| {
        ExperimentError::bad_input("atamp::eval::model_file", e, "remove the model file to train it again")
    })?;
    if let Some(training) = header.training {
        let (epochs, seed) = (training.options.epochs, training.report.seed);
        if (epochs, seed) != (train.epochs, train.seed) {
            return Err(ExperimentError::bad_input(
                "atamp::eval::model_file",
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

fn results_error(message: String) -> ExperimentError {
    ExperimentError::bad_input("atamp::eval::results", message, "remove the damaged file to compute it again")
}

fn write_error(message: String) -> ExperimentError {
    ExperimentError::bad_input("atamp::eval::write", message, "check the output folder is writable")
}

fn save_times(store: &Store, times: &StageTimes) -> Result<(), ExperimentError> {
    store.write_stage_times(times).map_err(|m| {
        ExperimentError::bad_input("atamp::eval::write", m, "check the output folder is writable")
    })
}

/// One trial, from its index alone.
fn one_trial(
    model: &Model,
    anticipation: &Anticipation<'_>,
    eval: &EvalStage,
    dataset: &DatasetSpec,
    blocking: &Option<BlockingMeasure>,
    strip: &[String],
    trial: u64,
) -> Result<TrialRecord, TampError> {
    let options = Options::default();
    let settings = options.settings.clone();
    let mut planner = Planner::new(model, options)?;
    let spec = TrialSpec {
        trial,
        scene_seed: eval.scene_seed + trial,
        sequence_seed: derive_seed(eval.seed, 2 * trial),
        prepare_seed: derive_seed(eval.seed, 2 * trial + 1),
        tasks: eval.tasks,
        candidates: eval.candidates,
        anneal: AnnealOptions { iterations: eval.iterations, ..AnnealOptions::default() },
        exact: (trial < eval.exact_labels).then(|| ExactLabels {
            labelling: dataset.labelling(),
            seed: derive_seed(derive_seed(eval.seed, 2 * trial + 1), 1),
        }),
        blocking: blocking.clone(),
        strip: if trial == STRIP_TRIAL { strip.to_vec() } else { Vec::new() },
    };
    let start = start(model, spec.scene_seed, &settings)?;
    let mut plans = |plans: &[TampPlan]| anticipation.estimate(model, plans);
    let mut situation =
        |situation: &Situation| -> Result<f64, TampError> { anticipation.estimate_one(model, situation) };
    run_trial(&mut planner, &start, &spec, &mut plans, &mut situation)
}

/// `target` as a link from the file `from` (relative when `target` is inside `from`'s folder).
fn relative_link(from: &Path, target: &Path) -> String {
    let folder = from.parent().unwrap_or(Path::new(""));
    match target.strip_prefix(folder) {
        Ok(inside) => inside.display().to_string(),
        Err(_) => std::path::absolute(target).unwrap_or_else(|_| target.to_path_buf()).display().to_string(),
    }
}
