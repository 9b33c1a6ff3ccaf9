//! `atamp datagen DOMAIN --states N --out DIR`: the arguments of
//! [`atamp_experiment::datagen::generate`], which labels random states of a domain's scene with
//! their exact anticipatory cost in resumable parts, and its progress bar and summary.

use std::path::{Path, PathBuf};

use atamp_experiment::datagen::{generate, generated_model, pending_states, Shard};
use atamp_experiment::label::DatasetSpec;
use atamp_tamp::anticipate::DEFAULT_PENALTY;
use atamp_tamp::Model;
use indicatif::{ProgressBar, ProgressStyle};

use super::error::CommandError;
use super::exit;
use super::inputs::compile_domain;
use super::read::{InputArguments, InputLimit};
use super::sampling::SamplingArguments;

/// `datagen`'s default `--candidates`, as clap takes a default: `atamp_tamp::anticipate::DEFAULT_CANDIDATES` written
/// out (`tests/datagen.rs` holds the two equal).
const DEFAULT_CANDIDATES_TEXT: &str = "10";

/// Arguments of `atamp datagen`.
#[derive(clap::Args)]
#[command(mut_arg("candidates", |arg| arg.default_value(DEFAULT_CANDIDATES_TEXT)))]
pub struct DatagenArguments {
    /// The domain: a folder holding `FOLDER-NAME.atamp` (as `domains/namo`), or an `.atamp` file.
    /// Its first scene with `(:place …)` forms generates the states.
    pub domain: PathBuf,
    /// How many states the dataset has (all shards together).
    #[arg(long)]
    pub states: u64,
    /// The dataset folder: created if missing; parts already in it are kept and skipped.
    #[arg(long)]
    pub out: PathBuf,
    /// Label only part indices `i` with `i mod N = K - 1`: shard K of N, K counted from 1.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Threads labelling parts (default: the machine's available parallelism).
    #[arg(long)]
    pub threads: Option<usize>,
    /// The dataset's seed, and the candidate plans per task: each task's cost is the cheapest.
    #[command(flatten)]
    pub sampling: SamplingArguments,
    /// States per part file.
    #[arg(long, default_value_t = 100)]
    pub part_size: u64,
    /// Solve a task none of whose candidates found a plan again, with as many fresh
    /// candidates, up to this many more times before it counts at the penalty.
    #[arg(long, default_value_t = 0)]
    pub retries: usize,
    /// The cost of a task for which no candidate found a plan.
    #[arg(long, default_value_t = DEFAULT_PENALTY)]
    pub penalty: f64,
    /// Draw no progress bar and print no summary.
    #[arg(long)]
    pub quiet: bool,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

/// The arguments, checked: the numbers by [`DatasetSpec::check`], the shard by [`Shard::parse`].
fn checked_arguments(arguments: &DatagenArguments) -> Result<(DatasetSpec, Shard), CommandError> {
    let spec = DatasetSpec {
        states: arguments.states,
        part_size: arguments.part_size,
        seed: arguments.sampling.seed,
        candidates: arguments.sampling.candidates,
        retries: arguments.retries,
        penalty: arguments.penalty,
    };
    spec.check(arguments.threads)?;
    let shard = match &arguments.shard {
        None => Shard::ALL,
        Some(text) => Shard::parse(text).ok_or_else(|| {
            CommandError::bad_input(
                "atamp::datagen::shard",
                format!("bad shard `{text}`: expected `K/N` with 1 ≤ K ≤ N"),
                "write `--shard 1/4` … `--shard 4/4` for four machines, K counted from 1",
            )
        })?,
    };
    Ok((spec, shard))
}

/// Compiles the domain and reads its scene, which must be generated.
fn load(domain: &Path, limit: InputLimit) -> Result<Model, CommandError> {
    let program = compile_domain(domain, &[], limit)?;
    Ok(generated_model(&program, "atamp::datagen::no_scene", "atamp::datagen::model")?)
}

fn progress_bar(states: u64, quiet: bool) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    // Drawn on stderr, and only when it is a terminal (indicatif hides it otherwise).
    let bar = ProgressBar::new(states);
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] [{wide_bar}] {pos}/{len} states, {per_sec}, ETA {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Runs `atamp datagen`, returning the exit code.
pub fn run(arguments: &DatagenArguments) -> Result<i32, CommandError> {
    let (spec, shard) = checked_arguments(arguments)?;
    let model = load(&arguments.domain, arguments.input.limit())?;
    let threads = arguments
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get));
    let folder = &arguments.out;
    let bar = progress_bar(pending_states(folder, &spec, shard), arguments.quiet);
    let on_state = || bar.inc(1);
    let generated = generate(&model, &spec, shard, folder, threads, &on_state);
    bar.finish_and_clear();
    let generated = generated?;
    for (index, problem) in &generated.damaged {
        eprintln!("warning: part {index} of {} was damaged ({problem}): labelled again", folder.display());
    }
    if !arguments.quiet {
        println!(
            "labelled {} states in {} parts into {} ({} of {} parts of this shard were already there)",
            generated.states,
            generated.written,
            folder.display(),
            generated.already_there,
            generated.shard_parts
        );
    }
    Ok(exit::SUCCESS)
}
