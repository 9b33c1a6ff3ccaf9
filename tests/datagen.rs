//! `atamp datagen` end to end: a run killed with SIGKILL and resumed writes the same bytes as an
//! uninterrupted one; thread counts and shard splits change no byte; a folder of another dataset
//! is refused; bad arguments exit 30 with a code and a help line.

use std::collections::BTreeMap;
mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use support::cli::{namo, text};

fn scratch(test: &str) -> PathBuf {
    support::cli::scratch("datagen", test)
}

/// `atamp datagen domains/namo --out OUT` with small defaults and `more` arguments after them.
fn datagen_command(out: &Path, more: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_atamp"));
    command.args(["datagen", &namo(), "--out", out.to_str().unwrap(), "--candidates", "2", "--seed", "3"]);
    command.args(more);
    command
}

fn datagen(out: &Path, more: &[&str]) -> Output {
    datagen_command(out, more).output().unwrap()
}

fn succeeded(output: &Output) {
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
}

/// Every file a reader sees (temporary files start with a dot), by name, with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| (e.file_name().to_string_lossy().into_owned(), e.path()))
        .filter(|(name, _)| !name.starts_with('.'))
        .map(|(name, path)| (name, std::fs::read(path).unwrap()))
        .collect()
}

fn part_names(n: usize) -> Vec<String> {
    let mut names: Vec<String> = (0..n).map(|i| format!("part-{i:05}.ron")).collect();
    names.push("dataset.ron".to_string());
    names.sort();
    names
}

#[test]
fn a_killed_run_resumed_writes_the_bytes_of_an_uninterrupted_one() {
    let dir = scratch("killed");
    let (killed, fresh) = (dir.join("killed"), dir.join("fresh"));
    let arguments = ["--states", "40", "--part-size", "5", "--threads", "1", "--quiet"];
    let mut child = datagen_command(&killed, &arguments).stdout(Stdio::null()).spawn().unwrap();
    let first = killed.join("part-00000.ron");
    let began = Instant::now();
    while !first.exists() {
        assert!(child.try_wait().unwrap().is_none(), "datagen ended before writing a part");
        assert!(began.elapsed() < Duration::from_secs(120), "no part after two minutes");
        std::thread::sleep(Duration::from_millis(2));
    }
    // SIGKILL on unix: nothing gets to clean up.
    child.kill().unwrap();
    child.wait().unwrap();
    let survived = files(&killed);
    assert!(
        survived.len() < part_names(8).len(),
        "the run finished before it was killed: {:?}",
        survived.keys()
    );
    succeeded(&datagen(&killed, &arguments));
    succeeded(&datagen(&fresh, &arguments));
    let (resumed, uninterrupted) = (files(&killed), files(&fresh));
    assert_eq!(resumed.keys().cloned().collect::<Vec<_>>(), part_names(8));
    for (name, bytes) in &resumed {
        assert!(uninterrupted.get(name) == Some(bytes), "{name} differs");
    }
    // Parts that were complete before the kill were kept as they were, not written again.
    for (name, bytes) in &survived {
        assert_eq!(resumed.get(name), Some(bytes), "{name}");
    }
    let records = atamp_experiment::dataset::read_dataset(&killed).unwrap();
    let states: Vec<u64> = records.iter().flat_map(|p| p.records.iter().map(|r| r.state)).collect();
    assert_eq!(states, (0..40).collect::<Vec<_>>());
}

#[test]
fn threads_and_shards_change_no_byte() {
    let dir = scratch("threads");
    let arguments = ["--states", "9", "--part-size", "2", "--quiet"];
    let one = dir.join("one");
    let two = dir.join("two");
    let sharded = dir.join("sharded");
    succeeded(&datagen(&one, &[&arguments[..], &["--threads", "1"]].concat()));
    succeeded(&datagen(&two, &[&arguments[..], &["--threads", "2"]].concat()));
    // Two shards into one folder: 2/2 takes parts 1 and 3, then 1/2 adds 0, 2 and 4.
    succeeded(&datagen(&sharded, &[&arguments[..], &["--shard", "2/2"]].concat()));
    assert_eq!(
        files(&sharded).keys().cloned().collect::<Vec<_>>(),
        ["dataset.ron", "part-00001.ron", "part-00003.ron"]
    );
    succeeded(&datagen(&sharded, &[&arguments[..], &["--shard", "1/2"]].concat()));
    let reference = files(&one);
    assert_eq!(reference.keys().cloned().collect::<Vec<_>>(), part_names(5));
    assert!(files(&two) == reference, "--threads 2 wrote other bytes than --threads 1");
    assert!(files(&sharded) == reference, "two shards wrote other bytes than one run");
    // The last part holds what remains.
    let parts = atamp_experiment::dataset::read_dataset(&one).unwrap();
    assert_eq!(parts[4].records.len(), 1);
    for record in parts.iter().flat_map(|p| &p.records) {
        let sum: f64 = record.tasks.iter().map(|t| t.probability * t.cost.unwrap_or(1000.0)).sum();
        assert!((record.v_ap - sum).abs() < 1e-9, "{record:?}");
    }
}

#[test]
fn the_summary_counts_parts_already_there() {
    let dir = scratch("summary");
    let arguments = ["--states", "3", "--part-size", "2"];
    let first = datagen(&dir, &arguments);
    succeeded(&first);
    assert!(text(&first.stdout).contains("labelled 3 states in 2 parts"), "{}", text(&first.stdout));
    let again = datagen(&dir, &arguments);
    succeeded(&again);
    assert!(
        text(&again.stdout).contains("(2 of 2 parts of this shard were already there)"),
        "{}",
        text(&again.stdout)
    );
    // Not a terminal: no progress bar reaches stderr.
    assert_eq!(text(&again.stderr), "");
}

#[test]
fn a_damaged_part_is_labelled_again_and_stale_temporaries_are_removed() {
    let dir = scratch("damaged");
    let arguments = ["--states", "3", "--part-size", "2"];
    succeeded(&datagen(&dir, &arguments));
    let whole = files(&dir);
    // A truncated copy of part 0, part 1 with one number changed (still RON: its checksum finds
    // it), and a killed run's temporary file (of a process that no longer runs: pid 4194304 is
    // above Linux's largest).
    let part0 = dir.join("part-00000.ron");
    let bytes = std::fs::read(&part0).unwrap();
    std::fs::write(&part0, &bytes[..bytes.len() / 2]).unwrap();
    let part1 = dir.join("part-00001.ron");
    let other = std::fs::read_to_string(&part1).unwrap().replacen("v_ap: ", "v_ap: 1", 1);
    std::fs::write(&part1, other).unwrap();
    let stale = dir.join(".part-00001.ron.4194304.tmp");
    std::fs::write(&stale, "half a part").unwrap();
    let again = datagen(&dir, &arguments);
    succeeded(&again);
    let warnings = text(&again.stderr);
    assert!(warnings.contains("warning: part 0 of") && warnings.contains("was damaged"), "{warnings}");
    assert!(warnings.contains("warning: part 1 of") && warnings.contains("its checksum is"), "{warnings}");
    assert!(text(&again.stdout).contains("labelled 3 states in 2 parts"), "{}", text(&again.stdout));
    assert!(!stale.exists(), "the stale temporary file stayed");
    assert_eq!(files(&dir), whole, "the parts labelled again differ from the first run's");
}

#[test]
fn bad_arguments_and_foreign_folders_exit_30_with_a_code_and_help() {
    let dir = scratch("bad");
    let nowhere = dir.join("nowhere").display().to_string();
    let cases: [(&str, Vec<&str>, &str); 6] = [
        ("shard", vec!["--states", "4", "--shard", "3/2"], "atamp::datagen::shard"),
        ("shard0", vec!["--states", "4", "--shard", "0/2"], "atamp::datagen::shard"),
        ("states", vec!["--states", "0"], "atamp::datagen::argument"),
        ("part", vec!["--states", "4", "--part-size", "0"], "atamp::datagen::argument"),
        ("threads", vec!["--states", "4", "--threads", "0"], "atamp::datagen::argument"),
        ("penalty", vec!["--states", "4", "--penalty", "inf"], "atamp::datagen::argument"),
    ];
    for (name, arguments, code) in cases {
        let output = datagen(&dir.join(name), &arguments);
        let stderr = text(&output.stderr);
        assert_eq!(output.status.code(), Some(30), "{name}: {stderr}");
        assert!(stderr.contains(&format!("error[{code}]")), "{name}: {stderr}");
        assert!(stderr.contains("help: "), "{name}: {stderr}");
        assert!(!dir.join(name).exists(), "{name}: bad arguments created the folder");
    }
    let missing = Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["datagen", &nowhere, "--states", "4", "--out", dir.join("missing").to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = text(&missing.stderr);
    assert_eq!(missing.status.code(), Some(30), "{stderr}");
    assert!(stderr.contains("error[atamp::io::unreadable]") && stderr.contains("help: "), "{stderr}");
    // A folder made with other arguments is refused, and named with what differs.
    let other = dir.join("other");
    succeeded(&datagen(&other, &["--states", "2", "--part-size", "2", "--quiet"]));
    let output = datagen(&other, &["--states", "2", "--part-size", "1", "--quiet"]);
    let stderr = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{stderr}");
    assert!(
        stderr.contains("error[atamp::datagen::manifest]") && stderr.contains("part size: 2 ≠ 1"),
        "{stderr}"
    );
    assert!(stderr.contains("help: "), "{stderr}");
    // A manifest changed since it was written (still RON: its checksum finds it) is refused, not
    // taken for what it now says.
    let manifest = other.join("dataset.ron");
    let changed = std::fs::read_to_string(&manifest).unwrap().replacen("seed: 3", "seed: 4", 1);
    std::fs::write(&manifest, changed).unwrap();
    let output = datagen(&other, &["--states", "2", "--part-size", "2", "--quiet"]);
    let stderr = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{stderr}");
    assert!(
        stderr.contains("error[atamp::datagen::manifest]") && stderr.contains("its checksum is"),
        "{stderr}"
    );
    // Parts without a manifest are someone else's.
    let foreign = dir.join("foreign");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("part-00000.ron"), "()").unwrap();
    let output = datagen(&foreign, &["--states", "2"]);
    assert_eq!(output.status.code(), Some(30));
    assert!(text(&output.stderr).contains("error[atamp::datagen::manifest]"));
}

/// `datagen` overrides the shared `--candidates` default with the library's, written out as
/// clap takes a default: the two are held equal here.
#[test]
fn datagen_labels_with_the_library_default_candidates() {
    use clap::Parser;
    #[derive(clap::Parser)]
    struct Datagen {
        #[command(flatten)]
        arguments: atamp::cli::datagen::DatagenArguments,
    }
    let parsed = Datagen::try_parse_from(["datagen", "domains/namo", "--states", "1", "--out", "d"]);
    let candidates = parsed.map(|d| d.arguments.sampling.candidates).ok();
    assert_eq!(candidates, Some(atamp_tamp::anticipate::DEFAULT_CANDIDATES));
}
