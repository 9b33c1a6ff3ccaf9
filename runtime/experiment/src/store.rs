//! An evaluation's files, so that a killed `atamp eval` loses only the trials in flight. Each
//! finished trial is written whole to `trials/trial-NNNNN.ron` (a temporary name, then renamed);
//! when every trial is done they are gathered, in trial order, into `trials.ron` and the folder
//! is removed. `eval.ron` records what the trials were run with, so that a resumed run refuses to
//! mix trials of other settings or of another model; `stages.ron` adds up each stage's wall time.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::evaluate::TrialRecord;
use crate::label_check::LabelCheck;
use serde::{Deserialize, Serialize};

/// The version of these files' format.
pub const TRIALS_VERSION: u32 = 1;

/// What the trials of a results folder were run with (everything but how many).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalManifest {
    /// [`TRIALS_VERSION`] when written.
    pub version: u32,
    /// The domain's name.
    pub domain: String,
    /// The FNV-1a digest of the model file's bytes.
    pub model_digest: String,
    /// Tasks per sequence.
    pub tasks: usize,
    /// Candidate plans per task.
    pub candidates: usize,
    /// Annealing iterations per preparation.
    pub iterations: usize,
    /// The first trial's scene seed.
    pub scene_seed: u64,
    /// The seed of sequences, decisions and preparations.
    pub seed: u64,
    /// Trials whose start states are labelled exactly.
    #[serde(default)]
    pub exact_labels: u64,
}

/// Every finished trial, in order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialsFile {
    /// [`TRIALS_VERSION`] when written.
    pub version: u32,
    /// The trials.
    pub trials: Vec<TrialRecord>,
}

/// Wall-clock seconds spent in each stage, added up over every run that worked on it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StageTimes {
    /// Labelling the dataset.
    pub datagen_s: f64,
    /// Training the estimator.
    pub train_s: f64,
    /// Running the trials.
    pub eval_s: f64,
    /// Labelling the label check's states again with the decisions' candidates.
    #[serde(default)]
    pub label_check_s: f64,
    /// Worker threads of the last run.
    pub threads: usize,
    /// The cores of the machine of the last run (0: not recorded).
    #[serde(default)]
    pub cores: usize,
}

/// The results folder.
pub struct Store {
    folder: PathBuf,
}

impl Store {
    /// The store in `folder`.
    pub fn new(folder: &Path) -> Store {
        Store { folder: folder.to_path_buf() }
    }

    fn pending(&self) -> PathBuf {
        self.folder.join("trials")
    }

    fn trial_path(&self, trial: u64) -> PathBuf {
        self.pending().join(format!("trial-{trial:05}.ron"))
    }

    /// Every finished trial, gathered or not, by index.
    pub fn read(&self) -> Result<BTreeMap<u64, TrialRecord>, String> {
        self.read_with(false).map(|(trials, _)| trials)
    }

    /// [`Store::read`] for resuming: a single trial file that does not read back as its trial
    /// (damaged after it was written: truncated, overwritten) is removed, to be run again, and
    /// named in the list returned beside the trials, with what was wrong.
    pub fn read_resuming(&self) -> Result<(BTreeMap<u64, TrialRecord>, Vec<String>), String> {
        self.read_with(true)
    }

    fn read_with(&self, redo_damaged: bool) -> Result<(BTreeMap<u64, TrialRecord>, Vec<String>), String> {
        let mut damaged = Vec::new();
        let mut trials = BTreeMap::new();
        let gathered = self.folder.join("trials.ron");
        if gathered.exists() {
            let file: TrialsFile = read_ron(&gathered)?;
            check_version(&gathered, file.version)?;
            trials.extend(file.trials.into_iter().map(|t| (t.trial, t)));
        }
        if let Ok(entries) = std::fs::read_dir(self.pending()) {
            let mut paths: Vec<PathBuf> = entries
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|e| e == "ron"))
                .collect();
            paths.sort();
            for path in paths {
                let named = path
                    .file_stem()
                    .and_then(|s| s.to_str())
                    .and_then(|s| s.strip_prefix("trial-"))
                    .and_then(|s| s.parse::<u64>().ok());
                let record = read_checked::<TrialRecord>(&path).and_then(|record| match named {
                    Some(index) if index == record.trial => Ok(record),
                    _ => Err(format!("{} holds trial {}", path.display(), record.trial)),
                });
                match record {
                    Ok(record) => {
                        trials.insert(record.trial, record);
                    }
                    Err(problem) if redo_damaged => {
                        let _ = std::fs::remove_file(&path);
                        damaged.push(problem);
                    }
                    Err(problem) => return Err(problem),
                }
            }
        }
        Ok((trials, damaged))
    }

    /// Writes one finished trial, whole.
    pub fn write_trial(&self, record: &TrialRecord) -> Result<(), String> {
        std::fs::create_dir_all(self.pending())
            .map_err(|e| format!("cannot create {}: {e}", self.pending().display()))?;
        write_atomically(&self.trial_path(record.trial), &with_digest(&to_ron(record)?))
    }

    /// Gathers every trial into `trials.ron` and removes the single files.
    pub fn gather(&self, trials: &BTreeMap<u64, TrialRecord>) -> Result<(), String> {
        let file = TrialsFile { version: TRIALS_VERSION, trials: trials.values().cloned().collect() };
        write_atomically(&self.folder.join("trials.ron"), &to_ron(&file)?)?;
        match std::fs::remove_dir_all(self.pending()) {
            Err(error) if error.kind() != std::io::ErrorKind::NotFound => {
                Err(format!("cannot remove {}: {error}", self.pending().display()))
            }
            _ => Ok(()),
        }
    }

    /// The manifest, if the folder has one.
    pub fn manifest(&self) -> Result<Option<EvalManifest>, String> {
        let path = self.folder.join("eval.ron");
        match path.exists() {
            true => read_ron(&path).map(Some),
            false => Ok(None),
        }
    }

    /// Writes the manifest.
    pub fn write_manifest(&self, manifest: &EvalManifest) -> Result<(), String> {
        write_atomically(&self.folder.join("eval.ron"), &to_ron(manifest)?)
    }

    /// The stage times so far (zero where none were recorded).
    pub fn stage_times(&self) -> Result<StageTimes, String> {
        let path = self.folder.join("stages.ron");
        match path.exists() {
            true => read_ron(&path),
            false => Ok(StageTimes::default()),
        }
    }

    /// Writes the stage times.
    pub fn write_stage_times(&self, times: &StageTimes) -> Result<(), String> {
        write_atomically(&self.folder.join("stages.ron"), &to_ron(times)?)
    }

    /// The label check's finding, if it ran ([`crate::label_check`]).
    pub fn label_check(&self) -> Result<Option<LabelCheck>, String> {
        let path = self.folder.join(LABEL_CHECK_FILE);
        match path.exists() {
            true => read_ron(&path).map(Some),
            false => Ok(None),
        }
    }

    /// Writes the label check's finding.
    pub fn write_label_check(&self, check: &LabelCheck) -> Result<(), String> {
        write_atomically(&self.folder.join(LABEL_CHECK_FILE), &to_ron(check)?)
    }

    /// The folder the label check's dataset is labelled into.
    pub fn label_check_data(&self) -> PathBuf {
        self.folder.join("label-check")
    }
}

/// The label check's file in the results folder.
const LABEL_CHECK_FILE: &str = "label-check.ron";

/// What differs between the manifest found and the one wanted, field by field.
pub fn differences(found: &EvalManifest, wanted: &EvalManifest) -> Vec<String> {
    let mut out = Vec::new();
    let mut compare = |name: &str, a: String, b: String| {
        if a != b {
            out.push(format!("{name} {a} ≠ {b}"));
        }
    };
    compare("version", found.version.to_string(), wanted.version.to_string());
    compare("domain", found.domain.clone(), wanted.domain.clone());
    compare("model", found.model_digest.clone(), wanted.model_digest.clone());
    compare("tasks", found.tasks.to_string(), wanted.tasks.to_string());
    compare("candidates", found.candidates.to_string(), wanted.candidates.to_string());
    compare("iterations", found.iterations.to_string(), wanted.iterations.to_string());
    compare("scene_seed", found.scene_seed.to_string(), wanted.scene_seed.to_string());
    compare("seed", found.seed.to_string(), wanted.seed.to_string());
    compare("exact_labels", found.exact_labels.to_string(), wanted.exact_labels.to_string());
    out
}

/// The stable digest of a file's bytes, in hex ([`atamp_keys::digest_hex`]).
pub fn digest(path: &Path) -> Result<String, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    Ok(atamp_keys::digest_hex(&bytes))
}

/// `value` as the pretty RON these files hold (arrays on one line).
pub fn to_ron<T: Serialize>(value: &T) -> Result<String, String> {
    let config = ron::ser::PrettyConfig::new().indentor("  ".to_string()).compact_arrays(true);
    ron::ser::to_string_pretty(value, config)
        .map(|mut text| {
            text.push('\n');
            text
        })
        .map_err(|e| e.to_string())
}

fn read_ron<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    ron::from_str(&text).map_err(|e| format!("{}:{e}", path.display()))
}

/// The line a checksummed file ends with: a RON comment, so the file still reads as RON.
const DIGEST_PREFIX: &str = "// digest: ";

/// `text` with a last line holding the digest of everything before it: a part or trial file
/// carries its own checksum, which needs no manifest that shards would have to share.
pub fn with_digest(text: &str) -> String {
    format!("{text}{DIGEST_PREFIX}{}\n", atamp_keys::digest_hex(text.as_bytes()))
}

/// Checks the digest line [`with_digest`] wrote, if the file has one (files written before
/// there were digests have none, and read as they are): a file damaged after it was written,
/// even where it still reads as RON, fails.
pub fn verify_digest(text: &str) -> Result<(), String> {
    let body = text.strip_suffix('\n').unwrap_or(text);
    let Some((before, last)) = body.rsplit_once('\n') else { return Ok(()) };
    let Some(written) = last.strip_prefix(DIGEST_PREFIX) else { return Ok(()) };
    let content = &text[..before.len() + 1];
    let actual = atamp_keys::digest_hex(content.as_bytes());
    match actual == written.trim() {
        true => Ok(()),
        false => Err(format!("its checksum is {written}, but its contents give {actual}")),
    }
}

/// Reads a checksummed RON file: its digest checked, then parsed.
fn read_checked<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    verify_digest(&text).map_err(|problem| format!("{}: {problem}", path.display()))?;
    ron::from_str(&text).map_err(|e| format!("{}:{e}", path.display()))
}

fn check_version(path: &Path, version: u32) -> Result<(), String> {
    match version == TRIALS_VERSION {
        true => Ok(()),
        false => Err(format!(
            "{} is of format version {version}; this atamp reads {TRIALS_VERSION}",
            path.display()
        )),
    }
}

/// Writes `text` to a temporary file beside `path`, then renames it: `path` is whole or absent.
/// The temporary file is hidden and named after this process, so shards in other processes
/// writing the same file (a dataset's manifest) never write into each other's. Temporary files
/// of `path` that a killed process left are removed first.
pub fn write_atomically(path: &Path, text: &str) -> Result<(), String> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    remove_stale_temporaries(folder, Some(&name));
    let temporary = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&temporary, text)
        .and_then(|_| std::fs::rename(&temporary, path))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Removes the temporary files [`write_atomically`] names (`.NAME.PID.tmp`) in `folder` — those
/// of the file `of`, or all — whose process no longer runs on this machine: a killed run's. A
/// live process's, such as another shard's writing into the same folder, is left alone.
pub fn remove_stale_temporaries(folder: &Path, of: Option<&str>) {
    let Ok(entries) = std::fs::read_dir(folder) else { return };
    for entry in entries.flatten() {
        let file = entry.file_name().to_string_lossy().into_owned();
        let Some((name, pid)) = file
            .strip_prefix('.')
            .and_then(|rest| rest.strip_suffix(".tmp"))
            .and_then(|rest| rest.rsplit_once('.'))
            .and_then(|(name, pid)| Some((name, pid.parse::<u32>().ok()?)))
        else {
            continue;
        };
        if of.is_some_and(|of| of != name) {
            continue;
        }
        let alive = pid == std::process::id() || Path::new(&format!("/proc/{pid}")).exists();
        if !alive {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_digest_line_finds_any_change_and_files_without_one_still_read() {
        let text = with_digest("(\n  trial: 3,\n  cost: 12.5,\n)\n");
        assert_eq!(verify_digest(&text), Ok(()));
        let changed = text.replace("12.5", "13.5");
        assert!(verify_digest(&changed).is_err_and(|e| e.contains("checksum")));
        assert_eq!(verify_digest("(\n  trial: 3,\n)\n"), Ok(()));
        let value: BTreeMap<String, f64> = ron::from_str(&with_digest("{\"a\": 1.0}\n")).unwrap_or_default();
        assert_eq!(value.get("a"), Some(&1.0), "a checksummed file still reads as RON");
    }
}
