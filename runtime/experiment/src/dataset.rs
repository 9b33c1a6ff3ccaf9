//! Labelled states for learning the anticipatory cost: the file format `atamp datagen` writes and
//! `atamp train` reads. A dataset is a folder of parts, `part-00000.ron` …, each a versioned RON
//! document of consecutive records, written whole (to a temporary name, then renamed) and ending
//! in a checksum of itself, so a part that exists is complete, one damaged since is found, and a
//! killed run resumes at the first missing one. Beside the parts,
//! `dataset.ron` records what the dataset is (domain, scene, states, part size, seed, candidates,
//! penalty), so that a resumed run can refuse to mix parts of different datasets.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use atamp_tamp::anticipate::TaskCost;
use atamp_tamp::state::NamedValue;

use crate::store;
use atamp_tamp::TampError;

/// The dataset format's version; bump it on any change a reader would notice.
pub const DATASET_VERSION: u32 = 1;

/// One part of a dataset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DatasetPart {
    /// [`DATASET_VERSION`] when written.
    pub version: u32,
    /// The domain's name.
    pub domain: String,
    /// The scene generator's name.
    pub scene: String,
    /// The part's index: its records are states `index × part_size …`.
    pub index: u64,
    /// The records, in state order.
    pub records: Vec<Record>,
}

/// One labelled state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// The state's index in the dataset.
    pub state: u64,
    /// The seed its scene was generated from.
    pub scene_seed: u64,
    /// The continuous state.
    pub values: Vec<NamedValue>,
    /// The exact anticipatory cost: Σ over the distribution's tasks of P(task) × cost.
    pub v_ap: f64,
    /// Each task's share and best cost (`None`: no plan, counted at the penalty).
    pub tasks: Vec<TaskCost>,
}

/// What a dataset folder holds: written once, before any part, and compared on every resume.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// [`DATASET_VERSION`] when written.
    pub version: u32,
    /// The domain's name.
    pub domain: String,
    /// The scene generator's name.
    pub scene: String,
    /// How many states the whole dataset has (all shards together).
    pub states: u64,
    /// States per part.
    pub part_size: u64,
    /// The dataset's seed.
    pub seed: u64,
    /// Candidate plans per task.
    pub candidates: usize,
    /// Further rounds of candidates for a task none of whose candidates found a plan; written
    /// only where there are any, so datasets labelled without retries keep their bytes.
    #[serde(default, skip_serializing_if = "crate::schema::is_zero")]
    pub retries: usize,
    /// The cost of a task without a plan.
    pub penalty: f64,
}

/// The manifest's file name in a dataset folder.
pub const MANIFEST_FILE: &str = "dataset.ron";

impl Manifest {
    /// Writes the manifest whole ([`store::write_atomically`]).
    pub fn write(&self, folder: &Path) -> Result<PathBuf, TampError> {
        let path = folder.join(MANIFEST_FILE);
        store::write_atomically(&path, &store::with_digest(&to_ron(self)?)).map_err(TampError::PlanFile)?;
        Ok(path)
    }

    /// The manifest of `folder`, if it has one.
    pub fn read(folder: &Path) -> Result<Option<Manifest>, TampError> {
        let path = folder.join(MANIFEST_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(error) => return Err(TampError::PlanFile(format!("{}: {error}", path.display()))),
        };
        store::verify_digest(&text)
            .map_err(|problem| TampError::PlanFile(format!("{}: {problem}", path.display())))?;
        let manifest: Manifest =
            ron::from_str(&text).map_err(|e| TampError::PlanFile(format!("{}: {e}", path.display())))?;
        Ok(Some(manifest))
    }

    /// Each field in which `other` differs from `self`, as `field: ours ≠ theirs`.
    pub fn differences(&self, other: &Manifest) -> Vec<String> {
        let mut out = Vec::new();
        let mut compare = |field: &str, ours: String, theirs: String| {
            if ours != theirs {
                out.push(format!("{field}: {ours} ≠ {theirs}"));
            }
        };
        compare("version", self.version.to_string(), other.version.to_string());
        compare("domain", self.domain.clone(), other.domain.clone());
        compare("scene", self.scene.clone(), other.scene.clone());
        compare("states", self.states.to_string(), other.states.to_string());
        compare("part size", self.part_size.to_string(), other.part_size.to_string());
        compare("seed", self.seed.to_string(), other.seed.to_string());
        compare("candidates", self.candidates.to_string(), other.candidates.to_string());
        compare("retries", self.retries.to_string(), other.retries.to_string());
        compare("penalty", format!("{:?}", self.penalty), format!("{:?}", other.penalty));
        out
    }
}

/// `value` in the RON layout of every file the experiment crate writes ([`store::to_ron`]).
fn to_ron<T: Serialize>(value: &T) -> Result<String, TampError> {
    store::to_ron(value).map_err(TampError::PlanFile)
}

/// Whether `name` is a part's file name, as [`part_path`] writes them.
pub fn is_part_file(name: &str) -> bool {
    name.starts_with("part-") && name.ends_with(".ron")
}

/// The file of part `index` in `folder`.
pub fn part_path(folder: &Path, index: u64) -> PathBuf {
    folder.join(format!("part-{index:05}.ron"))
}

impl DatasetPart {
    /// Writes the part whole ([`store::write_atomically`]).
    pub fn write(&self, folder: &Path) -> Result<PathBuf, TampError> {
        let path = part_path(folder, self.index);
        store::write_atomically(&path, &store::with_digest(&to_ron(self)?)).map_err(TampError::PlanFile)?;
        Ok(path)
    }

    /// Reads a part, checking its version.
    pub fn read(path: &Path) -> Result<DatasetPart, TampError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| TampError::PlanFile(format!("{}: {e}", path.display())))?;
        store::verify_digest(&text)
            .map_err(|problem| TampError::PlanFile(format!("{}: {problem}", path.display())))?;
        let part: DatasetPart =
            ron::from_str(&text).map_err(|e| TampError::PlanFile(format!("{}: {e}", path.display())))?;
        if part.version != DATASET_VERSION {
            return Err(TampError::PlanFile(format!(
                "{}: dataset version {} is not the version this atamp reads ({DATASET_VERSION})",
                path.display(),
                part.version
            )));
        }
        Ok(part)
    }
}

/// Every part of a dataset folder, in index order.
pub fn read_dataset(folder: &Path) -> Result<Vec<DatasetPart>, TampError> {
    let entries =
        std::fs::read_dir(folder).map_err(|e| TampError::PlanFile(format!("{}: {e}", folder.display())))?;
    let mut paths: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(is_part_file))
        .collect();
    paths.sort();
    paths.iter().map(|p| DatasetPart::read(p)).collect()
}
