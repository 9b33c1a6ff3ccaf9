//! `atamp datagen DOMAIN --states N --out DIR`: labels random states of a domain's scene with
//! their exact anticipatory cost, the estimator's training data. States are cut into parts of
//! `--part-size` consecutive states; parts are labelled in parallel on a local rayon pool (one
//! planner per part, the model shared) and each is written whole, so a killed run loses only the
//! parts in flight and a rerun skips the parts already there. `--shard K/N` takes every N-th part
//! so that machines can split the work. Each state's label depends on its seeds only: the bytes
//! are the same for any thread count, shard split or number of interruptions.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use atamp_tamp::anticipate::{label_part, DatasetSpec, DEFAULT_CANDIDATES, DEFAULT_PENALTY};
use atamp_tamp::dataset::{part_path, Manifest, DATASET_VERSION};
use atamp_tamp::{Model, Options, Planner, TampError};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::exit;
use super::inputs::{compile_domain, entry_file};

/// Arguments of `atamp datagen`.
#[derive(clap::Args)]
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
    /// Candidate plans per task: each task's cost is the cheapest of them.
    #[arg(long, default_value_t = DEFAULT_CANDIDATES)]
    pub candidates: usize,
    /// The dataset's seed: state i's scene and planner seeds derive from it and i.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// States per part file.
    #[arg(long, default_value_t = 100)]
    pub part_size: u64,
    /// The cost of a task for which no candidate found a plan.
    #[arg(long, default_value_t = DEFAULT_PENALTY)]
    pub penalty: f64,
    /// Draw no progress bar and print no summary.
    #[arg(long)]
    pub quiet: bool,
}

/// One shard of the parts: part `i` is its when `i % count == index`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Shard {
    index: u64,
    count: u64,
}

/// Reads `K/N` with `1 ≤ K ≤ N`.
fn parse_shard(text: &str) -> Option<Shard> {
    let (k, n) = text.split_once('/')?;
    let k: u64 = k.trim().parse().ok()?;
    let n: u64 = n.trim().parse().ok()?;
    if k == 0 || k > n {
        return None;
    }
    Some(Shard { index: k - 1, count: n })
}

fn fail(code: &str, message: impl std::fmt::Display, help: impl std::fmt::Display) {
    eprintln!("error[{code}]: {message}");
    eprintln!("  help: {help}");
}

/// Reports a refinement or file error; returns the exit code.
fn tamp_error(error: &TampError) -> i32 {
    match error {
        TampError::PlanFile(_) => {
            fail("atamp::datagen::write", error, "check that the `--out` folder is writable and has space")
        }
        _ => fail(
            "atamp::datagen::model",
            error,
            error.help().unwrap_or("check the domain and scene with `atamp check`"),
        ),
    }
    exit::BAD_INPUT
}

/// The arguments' numbers, checked: `Err` with the exit code after reporting.
fn checked_arguments(arguments: &DatagenArguments) -> Result<(DatasetSpec, Shard), i32> {
    let positive = [
        ("--states", arguments.states, "label at least one state: `--states 1000`"),
        ("--part-size", arguments.part_size, "give parts at least one state: `--part-size 100`"),
        ("--candidates", arguments.candidates as u64, "solve each task at least once: `--candidates 10`"),
    ];
    for (flag, value, help) in positive {
        if value == 0 {
            fail("atamp::datagen::argument", format!("`{flag}` must be at least 1"), help);
            return Err(exit::BAD_INPUT);
        }
    }
    if arguments.threads == Some(0) {
        fail(
            "atamp::datagen::argument",
            "`--threads` must be at least 1",
            "leave it out to use every core, or give `--threads 1`",
        );
        return Err(exit::BAD_INPUT);
    }
    if !arguments.penalty.is_finite() {
        fail(
            "atamp::datagen::argument",
            format!("`--penalty` must be a finite number, not `{}`", arguments.penalty),
            "give a cost well above any plan's: `--penalty 1000`",
        );
        return Err(exit::BAD_INPUT);
    }
    let shard = match &arguments.shard {
        None => Shard { index: 0, count: 1 },
        Some(text) => parse_shard(text).ok_or_else(|| {
            fail(
                "atamp::datagen::shard",
                format!("bad shard `{text}`: expected `K/N` with 1 ≤ K ≤ N"),
                "write `--shard 1/4` … `--shard 4/4` for four machines, K counted from 1",
            );
            exit::BAD_INPUT
        })?,
    };
    let spec = DatasetSpec {
        states: arguments.states,
        part_size: arguments.part_size,
        seed: arguments.seed,
        candidates: arguments.candidates,
        penalty: arguments.penalty,
    };
    Ok((spec, shard))
}

/// Compiles the domain and reads its first generated scene: `Err` with the exit code.
fn load(domain: &Path) -> Result<Model, i32> {
    let entry = entry_file(domain);
    let program = compile_domain(domain, &[])?;
    let Some(scene) = program.scenes.iter().position(|s| !s.placements.is_empty()) else {
        fail(
            "atamp::datagen::no_scene",
            format!("{} defines no scene with `(:place …)` forms to draw states from", entry.display()),
            "add a scene whose `(:place (?b - block) :state (pose ?b) :draw …)` generates states",
        );
        return Err(exit::BAD_INPUT);
    };
    Model::new(&program, scene).map_err(|error| tamp_error(&error))
}

/// Creates the folder and checks or writes its manifest: `Err` with the exit code.
fn prepare_folder(folder: &Path, manifest: &Manifest) -> Result<(), i32> {
    if let Err(error) = std::fs::create_dir_all(folder) {
        fail(
            "atamp::datagen::write",
            format!("cannot create {}: {error}", folder.display()),
            "give an `--out` folder that can be created and written",
        );
        return Err(exit::BAD_INPUT);
    }
    match Manifest::read(folder) {
        Err(error) => {
            fail(
                "atamp::datagen::manifest",
                format!("cannot read the dataset's manifest: {error}"),
                "remove the folder, or give another `--out`",
            );
            Err(exit::BAD_INPUT)
        }
        Ok(Some(found)) => {
            let differences = found.differences(manifest);
            if differences.is_empty() {
                return Ok(());
            }
            fail(
                "atamp::datagen::manifest",
                format!(
                    "{} holds a dataset made with other arguments (its `dataset.ron` ≠ the command line): {}",
                    folder.display(),
                    differences.join("; ")
                ),
                "repeat the arguments that made it to resume it, or give another `--out`",
            );
            Err(exit::BAD_INPUT)
        }
        Ok(None) => {
            if has_parts(folder) {
                fail(
                    "atamp::datagen::manifest",
                    format!("{} holds parts but no `dataset.ron` saying what they are", folder.display()),
                    "give another `--out`, or remove the parts to start afresh",
                );
                return Err(exit::BAD_INPUT);
            }
            manifest.write(folder).map(|_| ()).map_err(|error| tamp_error(&error))
        }
    }
}

fn has_parts(folder: &Path) -> bool {
    let Ok(entries) = std::fs::read_dir(folder) else { return false };
    entries.flatten().any(|entry| {
        entry.file_name().to_str().is_some_and(|name| name.starts_with("part-") && name.ends_with(".ron"))
    })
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
pub fn run(arguments: &DatagenArguments) -> i32 {
    let (spec, shard) = match checked_arguments(arguments) {
        Ok(checked) => checked,
        Err(code) => return code,
    };
    let model = match load(&arguments.domain) {
        Ok(model) => model,
        Err(code) => return code,
    };
    let options = Options::default();
    // Built once here so that a bad search string is reported before any work starts.
    if let Err(error) = Planner::new(&model, options.clone()) {
        return tamp_error(&error);
    }
    let manifest = Manifest {
        version: DATASET_VERSION,
        domain: model.domain.name.clone(),
        scene: model.scene.name.clone(),
        states: spec.states,
        part_size: spec.part_size,
        seed: spec.seed,
        candidates: spec.candidates,
        penalty: spec.penalty,
    };
    let folder = &arguments.out;
    if let Err(code) = prepare_folder(folder, &manifest) {
        return code;
    }
    let mine: Vec<u64> = (0..spec.parts()).filter(|i| i % shard.count == shard.index).collect();
    let pending: Vec<u64> = mine.iter().copied().filter(|&i| !part_path(folder, i).exists()).collect();
    let states: u64 = pending.iter().map(|&i| spec.part_states(i).count() as u64).sum();
    let threads = arguments
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get));
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool,
        Err(error) => {
            fail(
                "atamp::datagen::threads",
                format!("cannot start {threads} threads: {error}"),
                "give fewer `--threads`",
            );
            return exit::INTERNAL;
        }
    };
    let bar = progress_bar(states, arguments.quiet);
    let written = AtomicU64::new(0);
    let outcome: Result<(), TampError> = pool.install(|| {
        pending.par_iter().try_for_each(|&index| {
            // A planner per part: planners keep per-task caches and are not shared across threads.
            let mut planner = Planner::new(&model, options.clone())?;
            let part = label_part(&mut planner, &spec, index, || bar.inc(1))?;
            part.write(folder)?;
            written.fetch_add(1, Ordering::Relaxed);
            Ok(())
        })
    });
    bar.finish_and_clear();
    if let Err(error) = outcome {
        return tamp_error(&error);
    }
    if !arguments.quiet {
        println!(
            "labelled {states} states in {} parts into {} ({} of {} parts of this shard were already there)",
            written.load(Ordering::Relaxed),
            folder.display(),
            mine.len() - pending.len(),
            mine.len()
        );
    }
    exit::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::{parse_shard, Shard};

    #[test]
    fn shards_are_k_of_n_counted_from_one() {
        assert_eq!(parse_shard("1/1"), Some(Shard { index: 0, count: 1 }));
        assert_eq!(parse_shard("3/4"), Some(Shard { index: 2, count: 4 }));
        for bad in ["0/2", "3/2", "1/0", "2", "a/b", "1/2/3", "-1/2", ""] {
            assert_eq!(parse_shard(bad), None, "{bad}");
        }
    }
}
