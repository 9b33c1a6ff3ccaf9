//! `atamp-train DATA --domain DOMAIN --out MODEL`, which `atamp train` runs: the estimator fitted
//! to a dataset of labelled states. The only executable that links libtorch (through
//! `atamp-learn`). Each record is featurised into the training set
//! ([`atamp_experiment::training_set`]), the graphs are trained on with a seeded split, every
//! epoch's errors are printed, and the model file carries the weights (the best held-out
//! epoch's), the featurisation's signature and the training record. With `--export-graphs` it
//! trains nothing and writes the featurised graphs, the split and the order pairs as JSON, for
//! the PyTorch Geometric peer (`bench/estimator/pyg_peer.py`).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use atamp::cli::error::{fail, CommandError};
use atamp::cli::exit;
use atamp::cli::inputs::compile_domain;
use atamp::cli::read::InputLimit;
use atamp_experiment::training_set::{read_parts, training_set, TrainingSet};
use atamp_learn::{EpochReport, EstimatorError, Graph, LearnError, TrainOptions};
use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};

/// Train the cost estimator on a dataset of labelled states and write a model file.
///
/// Featurises every record with the domain's `(define (features …))`, prints each epoch's
/// train and held-out mean absolute error, and exits 0 with the model written, 30 on bad
/// input (a missing or unreadable dataset, a scene or featurisation the domain lacks).
#[derive(Parser)]
#[command(name = "atamp train", version)]
struct TrainArguments {
    /// The dataset: a folder of `part-NNNNN.ron` files, as `atamp datagen` writes.
    data: PathBuf,
    /// The domain the dataset was generated on: a folder holding `FOLDER-NAME.atamp`, or an
    /// `.atamp` file.
    #[arg(long)]
    domain: PathBuf,
    /// Write the model file here (safetensors with a JSON header).
    #[arg(long, required_unless_present = "export_graphs")]
    out: Option<PathBuf>,
    /// Train nothing: write the featurised graphs, the split this training would draw and the
    /// order pairs it would measure, as JSON, for `bench/estimator/pyg_peer.py`.
    #[arg(long, value_name = "FILE.json", conflicts_with = "out")]
    export_graphs: Option<PathBuf>,
    /// Passes over the training graphs.
    #[arg(long, default_value_t = TrainOptions::default().epochs)]
    epochs: usize,
    /// Graphs per gradient step.
    #[arg(long, default_value_t = TrainOptions::default().batch_size)]
    batch_size: usize,
    /// AdaGrad's learning rate.
    #[arg(long, default_value_t = TrainOptions::default().learning_rate)]
    learning_rate: f64,
    /// Seed of the split, the shuffles and the initial parameters.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The share of graphs held out to measure the model, in [0, 1).
    #[arg(long, default_value_t = TrainOptions::default().held_out_fraction)]
    held_out: f64,
    /// The featurisation to use, by name; by default the domain's first.
    #[arg(long)]
    features: Option<String>,
    /// Learn the labels as they are, not standardised by the training labels' mean and
    /// standard deviation.
    #[arg(long)]
    raw_labels: bool,
}

fn main() -> ExitCode {
    let arguments = TrainArguments::parse();
    let code = match train(&arguments) {
        Ok(code) => code,
        Err(error) => {
            eprint!("{}", error.render());
            error.exit
        }
    };
    ExitCode::from(u8::try_from(code).unwrap_or(u8::MAX))
}

/// Featurises the dataset, trains, and writes the model file; the exit code.
fn train(arguments: &TrainArguments) -> Result<i32, CommandError> {
    atamp_learn::init_threads();
    // `atamp train` takes no `--max-input-size`: the domain is read within the default limit.
    let program = compile_domain(&arguments.domain, &[], InputLimit::default())?;
    let parts = read_parts(&arguments.data)?;
    let options = TrainOptions {
        epochs: arguments.epochs,
        batch_size: arguments.batch_size,
        learning_rate: arguments.learning_rate,
        held_out_fraction: arguments.held_out,
        normalise_labels: !arguments.raw_labels,
        ..TrainOptions::default()
    };
    options
        .validate()
        .map_err(|e| fail("atamp::train::options", e, "see `atamp train --help` for each option's range"))?;
    let n_records: usize = parts.iter().map(|p| p.records.len()).sum();
    let bar = progress_bar(n_records as u64, "featurising");
    let featurised =
        training_set(&program, &arguments.data, &parts, arguments.features.as_deref(), &mut || bar.inc(1));
    bar.finish_and_clear();
    let TrainingSet { dataset, origin } = featurised?;
    let signature = dataset.signature();
    println!(
        "{} graphs of {} nodes, {} edges; node width {}, edge width {}",
        dataset.len(),
        dataset.graphs().first().map_or(0, Graph::n_nodes),
        dataset.graphs().first().map_or(0, Graph::n_edges),
        signature.node_width(),
        signature.edge_width()
    );
    let out = match (&arguments.export_graphs, &arguments.out) {
        (Some(export), _) => return export_graphs(&dataset, &options, arguments.seed, export),
        (None, Some(out)) => out,
        // clap requires one of the two.
        (None, None) => {
            return Err(fail("atamp::train::options", "no `--out` given", "give `--out MODEL.safetensors`"))
        }
    };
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
    let (mut estimator, report) = trained.map_err(training_error)?;
    estimator.set_origin(origin);
    save(&estimator, out)?;
    println!(
        "wrote {}: {} graphs trained on, {} held out, {} epochs in {:.1} s; kept epoch {}",
        out.display(),
        report.n_train,
        report.n_held_out,
        options.epochs,
        started.elapsed().as_secs_f64(),
        report.best_epoch
    );
    if let Some(measures) = report.held_out {
        let order = measures.order.map_or_else(|| "-".to_string(), |o| format!("{:.4}", o.accuracy));
        println!(
            "held out: MAE {:.4}, pairwise order accuracy {order}; constant (median label {:.4}) MAE {:.4}",
            measures.mae, measures.constant_label, measures.constant_mae
        );
    }
    Ok(exit::SUCCESS)
}

/// Writes the peer's JSON to `path` (under a temporary name, then renamed, as the model file).
fn export_graphs(
    dataset: &atamp_learn::Dataset,
    options: &TrainOptions,
    seed: u64,
    path: &std::path::Path,
) -> Result<i32, CommandError> {
    let export = atamp_learn::PeerExport::new(dataset, options, seed);
    export
        .write(path)
        .map_err(|error| fail("atamp::train::write", error, "check the folder exists and is writable"))?;
    println!(
        "wrote {}: {} graphs, {} trained on, {} held out, {} order pairs",
        path.display(),
        export.graphs.len(),
        export.split.train.len(),
        export.split.held_out.len(),
        export.pairs.len()
    );
    Ok(exit::SUCCESS)
}

/// What a failed training run is: bad options or too small a dataset, else a bug.
fn training_error(error: LearnError) -> CommandError {
    match error {
        LearnError::Estimator(
            error @ (EstimatorError::DatasetTooSmall { .. } | EstimatorError::InvalidOption { .. }),
        ) => fail(
            "atamp::train::options",
            error,
            "give a dataset of more records, or check the options' ranges",
        ),
        error => CommandError::new(
            "atamp::train::internal",
            format!("training failed: {error}"),
            "this is a bug in atamp: report it with the dataset and the command",
            exit::INTERNAL,
        ),
    }
}

/// Writes the model file under a temporary name, then renames it: a model file that exists is
/// whole.
fn save(estimator: &atamp_learn::Estimator, out: &std::path::Path) -> Result<(), CommandError> {
    let temporary = out.with_extension("partial");
    estimator
        .save(&temporary)
        .and_then(|_| {
            std::fs::rename(&temporary, out).map_err(|source| {
                LearnError::from(EstimatorError::Io { action: "write", path: out.to_path_buf(), source })
            })
        })
        .map_err(|error| fail("atamp::train::write", error, "check the folder exists and is writable"))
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
