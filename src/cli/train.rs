//! `atamp train DATA --domain DOMAIN --out MODEL`: the estimator fitted to a dataset of labelled
//! states. Each record's situation is rebuilt from its values, featurised with the domain's
//! `(define (features …))`, labelled with its anticipatory cost, and the graphs are trained on
//! by `atamp-learn` with a seeded split; every epoch's errors are printed, and the model file
//! carries the weights, the featurisation's signature and the training record.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Duration;

use atamp_compiler::ir::{self, Program};
use atamp_learn::{Dataset, EpochReport, Graph, LearnError, Origin, TrainOptions};
use atamp_tamp::dataset::{part_path, read_dataset, DatasetPart};
use atamp_tamp::featurise::{self, Signature};
use atamp_tamp::{ContinuousState, Model, Options, Situation};
use indicatif::{ProgressBar, ProgressStyle};

use super::estimator::{learn_graph, learn_signature};
use super::exit;
use super::inputs::compile_domain;

/// Arguments of `atamp train`.
#[derive(clap::Args)]
pub struct TrainArguments {
    /// The dataset: a folder of `part-NNNNN.ron` files, as `atamp datagen` writes.
    pub data: PathBuf,
    /// The domain the dataset was generated on: a folder holding `FOLDER-NAME.atamp`, or an
    /// `.atamp` file.
    #[arg(long)]
    pub domain: PathBuf,
    /// Write the model file here (safetensors with a JSON header).
    #[arg(long)]
    pub out: PathBuf,
    /// Passes over the training graphs.
    #[arg(long, default_value_t = TrainOptions::default().epochs)]
    pub epochs: usize,
    /// Graphs per gradient step.
    #[arg(long, default_value_t = TrainOptions::default().batch_size)]
    pub batch_size: usize,
    /// AdaGrad's learning rate.
    #[arg(long, default_value_t = TrainOptions::default().learning_rate)]
    pub learning_rate: f64,
    /// Seed of the split, the shuffles and the initial parameters.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The share of graphs held out to measure the model, in [0, 1).
    #[arg(long, default_value_t = TrainOptions::default().held_out_fraction)]
    pub held_out: f64,
    /// The featurisation to use, by name; by default the domain's first.
    #[arg(long)]
    pub features: Option<String>,
    /// Learn the labels as they are, not standardised by the training labels' mean and
    /// standard deviation.
    #[arg(long)]
    pub raw_labels: bool,
}

fn fail(code: &str, message: impl std::fmt::Display, help: impl std::fmt::Display) -> i32 {
    eprintln!("error[atamp::train::{code}]: {message}");
    eprintln!("  help: {help}");
    exit::BAD_INPUT
}

/// Runs `atamp train`, returning the exit code.
pub fn run(arguments: &TrainArguments) -> i32 {
    atamp_learn::init_threads();
    let program = match compile_domain(&arguments.domain, &[]) {
        Ok(program) => program,
        Err(code) => return code,
    };
    let parts = match read_parts(&arguments.data) {
        Ok(parts) => parts,
        Err(code) => return code,
    };
    let options = TrainOptions {
        epochs: arguments.epochs,
        batch_size: arguments.batch_size,
        learning_rate: arguments.learning_rate,
        held_out_fraction: arguments.held_out,
        normalise_labels: !arguments.raw_labels,
        ..TrainOptions::default()
    };
    if let Err(error) = options.validate() {
        return fail("options", error, "see `atamp train --help` for each option's range");
    }
    let n_records: usize = parts.iter().map(|p| p.records.len()).sum();
    let bar = progress_bar(n_records as u64, "featurising");
    let (signature, graphs, origin) = match featurise_parts(&program, &parts, arguments, &bar) {
        Ok(featurised) => featurised,
        Err(code) => {
            bar.finish_and_clear();
            return code;
        }
    };
    bar.finish_and_clear();
    let dataset = match Dataset::new(learn_signature(&signature), graphs) {
        Ok(dataset) => dataset,
        Err(error) => return fail("dataset", error, "regenerate the dataset with `atamp datagen`"),
    };
    println!(
        "{} graphs of {} nodes, {} edges; node width {}, edge width {}",
        dataset.len(),
        dataset.graphs().first().map_or(0, Graph::n_nodes),
        dataset.graphs().first().map_or(0, Graph::n_edges),
        signature.node_width(),
        signature.edge_width()
    );
    let bar = progress_bar(options.epochs as u64 + 1, "training");
    let started = std::time::Instant::now();
    let show = |report: &EpochReport| {
        let held_out = report.held_out_mae.map_or_else(|| "-".to_string(), |mae| format!("{mae:.4}"));
        bar.suspend(|| {
            println!("epoch {:>3}: train MAE {:.4}, held-out MAE {held_out}", report.epoch, report.train_mae)
        });
        bar.inc(1);
    };
    let trained = atamp_learn::train(&dataset, &options, arguments.seed, show);
    bar.finish_and_clear();
    let (mut estimator, report) = match trained {
        Ok(trained) => trained,
        Err(error @ (LearnError::DatasetTooSmall { .. } | LearnError::InvalidOption { .. })) => {
            return fail("options", error, "give a dataset of more records, or check the options' ranges")
        }
        Err(error) => {
            eprintln!("error[atamp::train::internal]: training failed: {error}");
            eprintln!("  help: this is a bug in atamp: report it with the dataset and the command");
            return exit::INTERNAL;
        }
    };
    estimator.set_origin(origin);
    // Written under a temporary name, then renamed: a model file that exists is whole.
    let temporary = arguments.out.with_extension("partial");
    if let Err(error) = estimator.save(&temporary).and_then(|_| {
        std::fs::rename(&temporary, &arguments.out).map_err(|source| LearnError::Io {
            action: "write",
            path: arguments.out.clone(),
            source,
        })
    }) {
        return fail("write", error, "check the folder exists and is writable");
    }
    println!(
        "wrote {}: {} graphs trained on, {} held out, {} epochs in {:.1} s",
        arguments.out.display(),
        report.n_train,
        report.n_held_out,
        options.epochs,
        started.elapsed().as_secs_f64()
    );
    exit::SUCCESS
}

/// The dataset's parts, in index order; an unreadable or empty folder is an error (exit 30).
fn read_parts(folder: &Path) -> Result<Vec<DatasetPart>, i32> {
    if !folder.is_dir() {
        return Err(fail(
            "dataset",
            format!("no dataset folder `{}`", folder.display()),
            "give the folder `atamp datagen --out` wrote, holding `part-00000.ron` …",
        ));
    }
    let parts = read_dataset(folder).map_err(|error| {
        fail(
            "dataset",
            format!("cannot read the dataset: {error}"),
            "regenerate the part with `atamp datagen`",
        )
    })?;
    if parts.iter().all(|p| p.records.is_empty()) {
        return Err(fail(
            "dataset",
            format!("dataset `{}` holds no records", folder.display()),
            format!(
                "give the folder `atamp datagen --out` wrote: it should hold `{}` …",
                file_name(folder, 0)
            ),
        ));
    }
    Ok(parts)
}

fn file_name(folder: &Path, index: u64) -> String {
    part_path(folder, index).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

/// Every record featurised and labelled with its anticipatory cost, with the signature and the
/// names of the domain and featurisation.
fn featurise_parts(
    program: &Program,
    parts: &[DatasetPart],
    arguments: &TrainArguments,
    bar: &ProgressBar,
) -> Result<(Signature, Vec<Graph>, Origin), i32> {
    let settings = Options::default().settings;
    // One model per scene the parts name, built once.
    let mut models: Vec<(String, Model)> = Vec::new();
    let mut featurisation: Option<&ir::Featurisation> = None;
    let mut graphs = Vec::new();
    for part in parts {
        let file = file_name(&arguments.data, part.index);
        let model_at = match models.iter().position(|(name, _)| *name == part.scene) {
            Some(at) => at,
            None => {
                let model = scene_model(program, part, &file)?;
                models.push((part.scene.clone(), model));
                models.len() - 1
            }
        };
        let model = &models[model_at].1;
        let chosen = match featurisation {
            Some(chosen) => chosen,
            None => {
                let domain =
                    program.domains.iter().position(|d| d.name == model.domain.name).unwrap_or(0) as u32;
                let chosen =
                    featurise::find(program, domain, arguments.features.as_deref()).map_err(|error| {
                        fail(
                            "features",
                            &error,
                            error.help().unwrap_or("define one with `(define (features …))`"),
                        )
                    })?;
                *featurisation.insert(chosen)
            }
        };
        for record in &part.records {
            let graph = ContinuousState::from_named(model, &record.values)
                .and_then(|state| Situation::new(model, state, &settings))
                .and_then(|situation| featurise::featurise(model, chosen, &situation))
                .map_err(|error| {
                    fail(
                        "record",
                        format!("{file}: state {}: {error}", record.state),
                        error.help().unwrap_or("regenerate the dataset with `atamp datagen`"),
                    )
                })?;
            graphs.push(learn_graph(graph, record.v_ap).map_err(|error| {
                fail("record", format!("{file}: state {}: {error}", record.state), "regenerate the dataset")
            })?);
            bar.inc(1);
        }
    }
    let (signature, origin) = match (featurisation, models.first()) {
        (Some(chosen), Some((_, model))) => (
            featurise::signature(&model.domain, chosen),
            Origin { domain: Some(model.domain.name.clone()), featurisation: Some(chosen.name.clone()) },
        ),
        _ => (Signature::default(), Origin::default()),
    };
    Ok((signature, graphs, origin))
}

/// The model of the scene a part was generated from, checked against the part's domain.
fn scene_model(program: &Program, part: &DatasetPart, file: &str) -> Result<Model, i32> {
    let Some(scene) = program.scenes.iter().position(|s| s.name == part.scene) else {
        let names: Vec<String> = program.scenes.iter().map(|s| format!("`{}`", s.name)).collect();
        return Err(fail(
            "scene",
            format!(
                "{file} was generated from scene `{}`, which the domain's files do not define",
                part.scene
            ),
            match names.is_empty() {
                true => "give the domain the dataset was generated on".to_string(),
                false => format!(
                    "give the domain the dataset was generated on; these files define {}",
                    names.join(", ")
                ),
            },
        ));
    };
    let model = Model::new(program, scene).map_err(|error| {
        fail("model", &error, error.help().unwrap_or("check the domain with `atamp check`"))
    })?;
    if model.domain.name != part.domain {
        return Err(fail(
            "scene",
            format!(
                "{file} is a dataset of domain `{}`, but scene `{}` is of `{}`",
                part.domain, part.scene, model.domain.name
            ),
            "give the domain the dataset was generated on",
        ));
    }
    Ok(model)
}

/// A bar over `length` steps on stderr, hidden when stderr is not a terminal.
fn progress_bar(length: u64, what: &'static str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(length).with_message(what);
    if let Ok(style) = ProgressStyle::with_template("{msg:>11} [{bar:40}] {pos}/{len} {elapsed}") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.enable_steady_tick(Duration::from_millis(200));
    bar
}
