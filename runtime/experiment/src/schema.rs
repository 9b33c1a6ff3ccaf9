//! Experiment files (`experiment.ron`): what `atamp eval` runs. One file names the domain and
//! the paper's figures, and two sizes of the same pipeline (datagen → train → eval): the full one
//! and the `--quick` one that tests and the README run. Paths inside are relative to the file.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// An experiment file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// A title for the report.
    pub title: String,
    /// The domain: a folder holding `FOLDER-NAME.atamp`, or an `.atamp` file.
    pub domain: String,
    /// The published average cost per task of each planner, for the report's third column.
    #[serde(default)]
    pub paper: Vec<(String, f64)>,
    /// Where this reproduction departs from the paper's recipe, one line each, naming where
    /// the report measures the effect; the report lists them.
    #[serde(default)]
    pub deviations: Vec<String>,
    /// How the report speaks of what plans move (NAMO's blocks by default).
    #[serde(default)]
    pub moves: Moves,
    /// The share of bodies left in another's way after some tasks, which trials measure and
    /// the report tabulates; none unless given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blocking: Option<Blocking>,
    /// The planners whose trial 0 the report draws as a strip of states, one row each (the
    /// paper's figure 5, left: Myopic above AntTAMP); none unless given.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub strip: Vec<String>,
    /// The full-size pipeline.
    pub full: Pipeline,
    /// The small pipeline `--quick` runs.
    pub quick: Pipeline,
}

/// How the report names the bodies plans move, and whether the paper's costs give the move
/// analysis of its `## Against the paper` section.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Moves {
    /// A body a plan moves, in the report's words: `block` in NAMO, `item` in the cabinet.
    pub noun: String,
    /// What one move costs at least in the paper's domain, the rest of a task being its drives:
    /// the report then bounds what preparation can save and how often the paper's Myopic moves
    /// something. None where every task moves bodies (loading a cabinet): the bounds say nothing.
    pub paper_move_cost: Option<f64>,
}

impl Default for Moves {
    fn default() -> Self {
        Moves { noun: "block".to_string(), paper_move_cost: Some(200.0) }
    }
}

impl Moves {
    /// The noun with its indefinite article: `a block`, `an item`.
    pub fn one(&self) -> String {
        let article = if self.noun.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" };
        format!("{article} {}", self.noun)
    }
}

/// Where plans leave bodies in one another's way: after every task named `after`, of the
/// objects `?x` for which `among` holds, the share for which `test` holds with some `?y` of
/// another type. The cabinet's: after `load`, the items `(in ?x cabinet)` that
/// `(obstructs ?x ?y cabinet)` an item of another class, the paper's qualitative claim measured.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Blocking {
    /// The task whose end states are measured, by its name in the distribution.
    pub after: String,
    /// An observed or tested atom over `?x` and objects: the bodies counted.
    pub among: String,
    /// An observed or tested atom over `?x` and `?y`: whether `?x` is in `?y`'s way.
    pub test: String,
    /// The table's heading for the share, as the report prints it.
    pub heading: String,
}

/// One size of the pipeline, and where it writes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pipeline {
    /// The folder every output goes to (data, model, results).
    pub out: String,
    /// The Markdown report `atamp eval` writes.
    pub report: String,
    /// Training data.
    pub datagen: DatagenStage,
    /// The estimator.
    pub train: TrainStage,
    /// The trials.
    pub eval: EvalStage,
    /// The wall time, in seconds, the whole pipeline should fit in on the machine it runs on:
    /// the report says whether this run did, beside each stage's time per unit of work.
    #[serde(default)]
    pub budget_s: Option<f64>,
}

/// `atamp datagen`'s share: random states labelled with their exact anticipatory cost.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatagenStage {
    /// States to label.
    pub states: u64,
    /// Candidate plans per task in a label.
    pub candidates: usize,
    /// Further rounds of as many candidates for a task none of whose candidates found a plan
    /// ([`atamp_tamp::anticipate::Labelling::retries`]); none unless given, and then not written
    /// back (results files of experiments without retries keep their bytes).
    #[serde(default, skip_serializing_if = "crate::schema::is_zero")]
    pub retries: usize,
    /// The dataset's seed.
    pub seed: u64,
    /// Label the first states again with the decisions' candidates and compare
    /// ([`crate::label_check`]).
    #[serde(default)]
    pub check: Option<LabelCheckStage>,
}

/// The label check's share of datagen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LabelCheckStage {
    /// States labelled again: the dataset's first.
    pub states: u64,
    /// Candidate plans per task of the second labelling.
    pub candidates: usize,
}

/// `atamp train`'s share.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainStage {
    /// Passes over the training graphs.
    pub epochs: usize,
    /// The seed of the split, the shuffles and the initial parameters.
    pub seed: u64,
}

/// The trials.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalStage {
    /// Trials: random scenes, each with its own task sequence.
    pub trials: u64,
    /// Tasks per sequence.
    pub tasks: usize,
    /// Candidate plans per task.
    pub candidates: usize,
    /// Annealing iterations of each trial's preparation.
    pub iterations: usize,
    /// Trial `t`'s scene is generated from seed `scene_seed + t`.
    pub scene_seed: u64,
    /// The seed of the task sequences, decisions and preparations.
    pub seed: u64,
    /// In trials `0..exact_labels`, label the random scene and the prepared state exactly (as
    /// datagen does) beside their estimates.
    #[serde(default)]
    pub exact_labels: u64,
}

/// Where one pipeline's files are: the output folder holds `data/` (the dataset),
/// `model.safetensors`, and the results (`trials.ron`, `results.ron`, `results.csv`,
/// `cost-per-task.svg`, `stages.ron`).
#[derive(Clone, Debug)]
pub struct Paths {
    /// The domain.
    pub domain: PathBuf,
    /// The output folder.
    pub out: PathBuf,
    /// The report.
    pub report: PathBuf,
}

impl Paths {
    /// The dataset folder.
    pub fn data(&self) -> PathBuf {
        self.out.join("data")
    }

    /// The model file.
    pub fn model(&self) -> PathBuf {
        self.out.join("model.safetensors")
    }
}

impl Experiment {
    /// Reads an experiment file; the error is a message for a diagnostic.
    pub fn read(path: &Path) -> Result<Experiment, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|error| format!("cannot read {}: {error}", path.display()))?;
        Experiment::parse(&text, path)
    }

    /// The experiment file `path` holding `text` (read by the caller, as the CLI reads every
    /// input: regular files only, within a size limit); the error is a message for a diagnostic.
    pub fn parse(text: &str, path: &Path) -> Result<Experiment, String> {
        ron::from_str(text).map_err(|error| format!("{}:{error}", path.display()))
    }

    /// The pipeline asked for.
    pub fn pipeline(&self, quick: bool) -> &Pipeline {
        if quick {
            &self.quick
        } else {
            &self.full
        }
    }

    /// The paths of `pipeline`, resolved against the experiment file `file`; `out` replaces the
    /// pipeline's output folder, and then the report goes inside it.
    pub fn paths(&self, file: &Path, pipeline: &Pipeline, out: Option<&Path>) -> Paths {
        let folder = file.parent().unwrap_or(Path::new("."));
        let resolve = |relative: &str| match relative {
            "." | "" => folder.to_path_buf(),
            _ => folder.join(relative),
        };
        match out {
            Some(out) => Paths {
                domain: resolve(&self.domain),
                out: out.to_path_buf(),
                report: out.join(Path::new(&pipeline.report).file_name().unwrap_or("RESULTS.md".as_ref())),
            },
            None => Paths {
                domain: resolve(&self.domain),
                out: resolve(&pipeline.out),
                report: resolve(&pipeline.report),
            },
        }
    }
}

/// Whether a count is zero: fields that are zero unless given are left out where written.
pub(crate) fn is_zero(count: &usize) -> bool {
    *count == 0
}
