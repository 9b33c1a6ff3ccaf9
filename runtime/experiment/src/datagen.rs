//! Generating a dataset: states cut into parts of consecutive states, parts labelled in parallel
//! on a local rayon pool (one planner per part, the model shared), each written whole, so a
//! killed run loses only the parts in flight and a rerun skips the parts already there. A shard
//! takes every N-th part so that machines can split the work. Each state's label depends on its
//! seeds only: the bytes are the same for any thread count, shard split or interruption.

use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use atamp_compiler::ir::Program;
use atamp_tamp::scene_choice::choose_scene;
use atamp_tamp::{Model, Options, Planner, TampError};
use rayon::prelude::*;

use crate::dataset::{is_part_file, part_path, DatasetPart, Manifest, DATASET_VERSION};
use crate::error::ExperimentError;
use crate::label::{label_part, DatasetSpec};

/// One shard of the parts: part `i` is its when `i % count == index`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, from 0.
    pub index: u64,
    /// How many shards there are.
    pub count: u64,
}

impl Shard {
    /// Every part.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Reads `K/N` with `1 ≤ K ≤ N` (K counted from 1, as users say it).
    pub fn parse(text: &str) -> Option<Shard> {
        let (k, n) = text.split_once('/')?;
        let k: u64 = k.trim().parse().ok()?;
        let n: u64 = n.trim().parse().ok()?;
        if k == 0 || k > n {
            return None;
        }
        Some(Shard { index: k - 1, count: n })
    }
}

/// The domain's scene by the one rule ([`choose_scene`]), which must be generated: datasets and
/// trials draw random states from it. `no_scene` codes a missing or fixed scene, `model` a scene
/// refinement cannot read.
pub fn generated_model(program: &Program, no_scene: &str, model: &str) -> Result<Model, ExperimentError> {
    let scene = choose_scene(program, None, None).map_err(|e| ExperimentError::tamp(no_scene, &e.into()))?;
    if program.scenes[scene].placements.is_empty() {
        return Err(ExperimentError::bad_input(
            no_scene,
            format!(
                "scene `{}` places nothing at random (no `(:place …)`): there are no states to draw",
                program.scenes[scene].name
            ),
            "add a scene whose `(:place (?b - block) :state (pose ?b) :draw …)` generates states",
        ));
    }
    Model::new(program, scene).map_err(|e| ExperimentError::tamp(model, &e))
}

/// What a run of [`generate`] did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Generated {
    /// States labelled by this run.
    pub states: u64,
    /// Parts written by this run.
    pub written: u64,
    /// Parts of the shard that were already there.
    pub already_there: u64,
    /// Parts in the shard.
    pub shard_parts: u64,
    /// Parts that were there but damaged (unreadable, of another index, or short of records),
    /// labelled again by this run: index and what was wrong.
    pub damaged: Vec<(u64, String)>,
}

const CODE_WRITE: &str = "atamp::datagen::write";
const CODE_MANIFEST: &str = "atamp::datagen::manifest";

/// The states `generate` would label now in `folder`, for a progress bar sized before it starts.
pub fn pending_states(folder: &Path, spec: &DatasetSpec, shard: Shard) -> u64 {
    pending_parts(folder, spec, shard).1.iter().map(|&i| spec.part_states(i).count() as u64).sum()
}

/// The shard's parts, those still to label, and the damaged ones among them (with why).
fn pending_parts(
    folder: &Path,
    spec: &DatasetSpec,
    shard: Shard,
) -> (Vec<u64>, Vec<u64>, Vec<(u64, String)>) {
    let mine: Vec<u64> = (0..spec.parts()).filter(|i| i % shard.count == shard.index).collect();
    let mut pending = Vec::new();
    let mut damaged = Vec::new();
    for &index in &mine {
        let path = part_path(folder, index);
        if !path.exists() {
            pending.push(index);
        } else if let Some(problem) = damage(&path, spec, index) {
            pending.push(index);
            damaged.push((index, problem));
        }
    }
    (mine, pending, damaged)
}

/// What is wrong with the part file at `path`, if anything: parts are written whole, so a part
/// that does not read back as part `index` with all its records was damaged after it was written
/// (a truncated copy, a disk error), and is labelled again rather than taken as done.
fn damage(path: &Path, spec: &DatasetSpec, index: u64) -> Option<String> {
    let part = match DatasetPart::read(path) {
        Ok(part) => part,
        Err(TampError::PlanFile(message)) => return Some(message),
        Err(error) => return Some(error.to_string()),
    };
    let expected: Vec<u64> = spec.part_states(index).collect();
    let found: Vec<u64> = part.records.iter().map(|r| r.state).collect();
    if part.index != index {
        Some(format!("it holds part {} instead", part.index))
    } else if found != expected {
        Some(format!("it holds {} of its {} states", found.len(), expected.len()))
    } else {
        None
    }
}

/// Labels the parts of `shard` still missing from `folder` on `threads` threads, calling
/// `on_state` after every state. The folder is created, and its manifest written or compared.
pub fn generate(
    model: &Model,
    spec: &DatasetSpec,
    shard: Shard,
    folder: &Path,
    threads: usize,
    on_state: &(dyn Fn() + Sync),
) -> Result<Generated, ExperimentError> {
    let options = Options::default();
    // Built once here so that a bad search string is reported before any work starts.
    Planner::new(model, options.clone()).map_err(|e| tamp_error(&e))?;
    let manifest = Manifest {
        version: DATASET_VERSION,
        domain: model.domain.name.clone(),
        scene: model.scene.name.clone(),
        states: spec.states,
        part_size: spec.part_size,
        seed: spec.seed,
        candidates: spec.candidates,
        retries: spec.retries,
        penalty: spec.penalty,
    };
    prepare_folder(folder, &manifest)?;
    crate::store::remove_stale_temporaries(folder, None);
    let (mine, pending, damaged) = pending_parts(folder, spec, shard);
    let states: u64 = pending.iter().map(|&i| spec.part_states(i).count() as u64).sum();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|error| {
        ExperimentError::internal(
            "atamp::datagen::threads",
            format!("cannot start {threads} threads: {error}"),
            "give fewer `--threads`",
        )
    })?;
    let written = AtomicU64::new(0);
    let outcome: Result<(), TampError> = pool.install(|| {
        pending.par_iter().try_for_each(|&index| {
            // A planner per part: planners keep per-task caches and are not shared across threads.
            let mut planner = Planner::new(model, options.clone())?;
            let part = label_part(&mut planner, spec, index, on_state)?;
            part.write(folder)?;
            written.fetch_add(1, Ordering::Relaxed);
            Ok(())
        })
    });
    outcome.map_err(|e| tamp_error(&e))?;
    Ok(Generated {
        states,
        written: written.load(Ordering::Relaxed),
        already_there: (mine.len() - pending.len()) as u64,
        shard_parts: mine.len() as u64,
        damaged,
    })
}

/// A refinement or file error of datagen.
fn tamp_error(error: &TampError) -> ExperimentError {
    match error {
        TampError::PlanFile(_) => ExperimentError::bad_input(
            CODE_WRITE,
            error,
            "check that the `--out` folder is writable and has space",
        ),
        _ => ExperimentError::tamp("atamp::datagen::model", error),
    }
}

/// Creates the folder and checks or writes its manifest.
fn prepare_folder(folder: &Path, manifest: &Manifest) -> Result<(), ExperimentError> {
    std::fs::create_dir_all(folder).map_err(|error| {
        ExperimentError::bad_input(
            CODE_WRITE,
            format!("cannot create {}: {error}", folder.display()),
            "give an `--out` folder that can be created and written",
        )
    })?;
    let found = Manifest::read(folder).map_err(|error| {
        ExperimentError::bad_input(
            CODE_MANIFEST,
            format!("cannot read the dataset's manifest: {error}"),
            "remove the folder, or give another `--out`",
        )
    })?;
    match found {
        Some(found) => {
            let differences = found.differences(manifest);
            if differences.is_empty() {
                return Ok(());
            }
            Err(ExperimentError::bad_input(
                CODE_MANIFEST,
                format!(
                    "{} holds a dataset made with other arguments (its `dataset.ron` ≠ the command line): {}",
                    folder.display(),
                    differences.join("; ")
                ),
                "repeat the arguments that made it to resume it, or give another `--out`",
            ))
        }
        None if has_parts(folder) => Err(ExperimentError::bad_input(
            CODE_MANIFEST,
            format!("{} holds parts but no `dataset.ron` saying what they are", folder.display()),
            "give another `--out`, or remove the parts to start afresh",
        )),
        None => manifest.write(folder).map(|_| ()).map_err(|error| tamp_error(&error)),
    }
}

fn has_parts(folder: &Path) -> bool {
    let Ok(entries) = std::fs::read_dir(folder) else { return false };
    entries.flatten().any(|entry| entry.file_name().to_str().is_some_and(is_part_file))
}

#[cfg(test)]
mod tests {
    use super::Shard;

    #[test]
    fn shards_are_k_of_n_counted_from_one() {
        assert_eq!(Shard::parse("1/1"), Some(Shard { index: 0, count: 1 }));
        assert_eq!(Shard::parse("3/4"), Some(Shard { index: 2, count: 4 }));
        for bad in ["0/2", "3/2", "1/0", "2", "a/b", "1/2/3", "-1/2", ""] {
            assert_eq!(Shard::parse(bad), None, "{bad}");
        }
    }
}
