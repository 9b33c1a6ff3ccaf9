//! Labelled states for learning the anticipatory cost: the file format `atamp datagen` writes and
//! `atamp train` reads. A dataset is a folder of parts, `part-00000.ron` …, each a versioned RON
//! document of consecutive records, written whole (to a temporary name, then renamed), so a part
//! that exists is complete and a killed run resumes at the first missing one.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::TampError;
use crate::state::NamedValue;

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

/// One task's part of a label.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskCost {
    /// The task, `(reach b3)`.
    pub task: String,
    /// Its probability under the distribution.
    pub probability: f64,
    /// The cheapest plan's cost among the candidates, if any found one.
    pub cost: Option<f64>,
}

/// The file of part `index` in `folder`.
pub fn part_path(folder: &Path, index: u64) -> PathBuf {
    folder.join(format!("part-{index:05}.ron"))
}

impl DatasetPart {
    /// Writes the part whole: to a temporary file beside it, then renamed into place.
    pub fn write(&self, folder: &Path) -> Result<PathBuf, TampError> {
        let config = ron::ser::PrettyConfig::new().indentor("  ".to_string()).compact_arrays(true);
        let mut text =
            ron::ser::to_string_pretty(self, config).map_err(|e| TampError::PlanFile(e.to_string()))?;
        text.push('\n');
        let path = part_path(folder, self.index);
        let temporary = folder.join(format!(".part-{:05}.ron.tmp", self.index));
        std::fs::write(&temporary, text)
            .map_err(|e| TampError::PlanFile(format!("{}: {e}", temporary.display())))?;
        std::fs::rename(&temporary, &path)
            .map_err(|e| TampError::PlanFile(format!("{}: {e}", path.display())))?;
        Ok(path)
    }

    /// Reads a part, checking its version.
    pub fn read(path: &Path) -> Result<DatasetPart, TampError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| TampError::PlanFile(format!("{}: {e}", path.display())))?;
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
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("part-") && n.ends_with(".ron"))
        })
        .collect();
    paths.sort();
    paths.iter().map(|p| DatasetPart::read(p)).collect()
}
