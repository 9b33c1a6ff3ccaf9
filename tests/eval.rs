//! `atamp eval` end to end: the shipped NAMO experiment's `--quick` pipeline (datagen, train,
//! trials, results, plot, report) and the cabinet's in 3-D, results that do not depend on the thread count, a killed
//! evaluation resumed to the same bytes, refusals of mixed settings and bad files, and the
//! committed NAMO report regenerated from the committed results.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use support::cli::{atamp, text};

fn scratch(test: &str) -> PathBuf {
    support::cli::scratch("eval", test)
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn experiment() -> String {
    root().join("domains/namo/experiment.ron").display().to_string()
}

/// The shipped experiment's quick pipeline, run once per test process into a scratch folder.
fn quick() -> &'static Path {
    static OUT: OnceLock<PathBuf> = OnceLock::new();
    OUT.get_or_init(|| {
        let out = scratch("quick");
        let output = atamp(&["eval", &experiment(), "--quick", "--out", out.to_str().unwrap()]);
        assert_eq!(output.status.code(), Some(0), "{}\n{}", text(&output.stdout), text(&output.stderr));
        out
    })
}

/// An experiment file in `dir` for small evaluations, its trials from the quick pipeline's model.
fn small_experiment(dir: &Path, trials: u64, seed: u64) -> PathBuf {
    std::fs::copy(quick().join("model.safetensors"), dir.join("model.safetensors")).unwrap();
    let text = format!(
        r#"(
    title: "small",
    domain: "{}",
    paper: [("Myopic", 56.1)],
    full: (out: ".", report: "RESULTS.md",
        datagen: (states: 10, candidates: 1, seed: 0), train: (epochs: 5, seed: 0),
        eval: (trials: {trials}, tasks: 3, candidates: 3, iterations: 30, scene_seed: 500, seed: {seed})),
    quick: (out: ".", report: "RESULTS.md",
        datagen: (states: 10, candidates: 1, seed: 0), train: (epochs: 1, seed: 0),
        eval: (trials: 1, tasks: 1, candidates: 1, iterations: 1, scene_seed: 500, seed: 0)),
)"#,
        root().join("domains/namo").display()
    );
    let path = dir.join("experiment.ron");
    std::fs::write(&path, text).unwrap();
    path
}

fn eval(experiment: &Path, extra: &[&str]) -> std::process::Output {
    let mut arguments = vec!["eval", experiment.to_str().unwrap()];
    arguments.extend_from_slice(extra);
    atamp(&arguments)
}

#[test]
fn the_quick_pipeline_writes_results_plot_and_report() {
    let out = quick();
    // Datagen and training ran: the dataset and the model are there.
    assert!(out.join("data/dataset.ron").exists());
    assert!(out.join("model.safetensors").exists());
    // The trials are gathered in order and the single files are gone.
    let trials = std::fs::read_to_string(out.join("trials.ron")).unwrap();
    assert!(!out.join("trials").exists());
    let report = std::fs::read_to_string(out.join("RESULTS.md")).unwrap();
    // The headline table is the first; the estimator's, of as many columns, comes later.
    let headline =
        report.split("\n\n").find(|block| block.starts_with("| planner | atamp | paper |")).unwrap();
    let rows: Vec<&str> =
        headline.lines().filter(|l| l.starts_with("| ") && l.matches('|').count() == 4).collect();
    let planners: Vec<&str> = rows.iter().skip(1).map(|r| r.split('|').nth(1).unwrap().trim()).collect();
    assert_eq!(planners, ["Myopic", "AntTAMP", "Prep+Myopic", "Prep+AntTAMP"], "{report}");
    for (row, paper) in rows.iter().skip(1).zip(["56.1", "37.8", "9.5", "9.5"]) {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let cost: f64 = cells[2].parse().unwrap();
        assert!(cost >= 0.0 && cells[2].split('.').nth(1).map(str::len) == Some(2), "{row}");
        assert_eq!(cells[3], paper);
    }
    assert!(report.contains("![Average cost of each task"), "{report}");
    // The model trained here has held-out measures; no peer was run for it.
    assert!(report.contains("\n| estimator | held-out MAE | pairwise order accuracy |\n"), "{report}");
    let atamp_row = report.lines().find(|l| l.starts_with("| atamp (tch) | ")).unwrap();
    let cells: Vec<&str> = atamp_row.split('|').map(str::trim).collect();
    let (mae, order): (f64, f64) = (cells[2].parse().unwrap(), cells[3].parse().unwrap());
    assert!(mae > 0.0 && (0.0..=1.0).contains(&order), "{atamp_row}");
    assert!(report.contains("| constant (median label) | "), "{report}");
    assert!(
        report.contains(
            "| PyTorch Geometric, same architecture and data | not measured: run `make estimator-peer` |"
        ),
        "{report}"
    );
    assert!(report.contains("| datagen |") && report.contains("atamp datagen "), "{report}");
    let svg = std::fs::read_to_string(out.join("cost-per-task.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.matches("<polyline").count() == 4, "{svg}");
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let n_trials = trials.matches("trial: ").count();
    assert!(n_trials >= 2, "{trials}");
    assert_eq!(csv.lines().count(), 1 + 4 * n_trials, "{csv}");
    let results = std::fs::read_to_string(out.join("results.ron")).unwrap();
    assert!(results.contains("no_move_fraction") && results.contains("Prep+AntTAMP"), "{results}");
}

#[test]
fn the_cabinet_quick_pipeline_runs_in_three_dimensions_end_to_end() {
    // Datagen labels random cabinet scenes, the estimator trains on their 3-D graphs, and the four
    // planners' trials run (preparation setting items down afresh); every plan a trial keeps is
    // validated in 3-D before it is recorded.
    let out = scratch("cabinet-quick");
    let experiment = root().join("domains/cabinet/experiment.ron");
    let output = atamp(&["eval", experiment.to_str().unwrap(), "--quick", "--out", out.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}\n{}", text(&output.stdout), text(&output.stderr));
    let report = std::fs::read_to_string(out.join("RESULTS.md")).unwrap();
    let headline =
        report.split("\n\n").find(|block| block.starts_with("| planner | atamp | paper |")).unwrap();
    let rows: Vec<Vec<&str>> = headline
        .lines()
        .skip(2)
        .map(|row| row.split('|').map(str::trim).filter(|cell| !cell.is_empty()).collect())
        .collect();
    let papers: Vec<(&str, &str)> = rows.iter().map(|row| (row[0], row[2])).collect();
    assert_eq!(
        papers,
        [("Myopic", "283.2"), ("AntTAMP", "235.8"), ("Prep+Myopic", "267.7"), ("Prep+AntTAMP", "219.9")],
        "{report}"
    );
    // Every task moves items at 20 a pick and 20 a place: a planner's average is a real cost.
    for row in &rows {
        let cost: f64 = row[1].parse().unwrap();
        assert!(cost > 0.0, "{report}");
    }
    let trials = std::fs::read_to_string(out.join("trials.ron")).unwrap();
    assert_eq!(trials.matches("trial: ").count(), 2, "{trials}");
    // The experiment's own words: items moved out of the way (a load moves its own items
    // whatever it plans), and none of NAMO's drive-alone bounds.
    assert!(
        report.contains(
            "| tasks with no item moved out of the way | tasks whose plan moves an item out of the way |"
        ),
        "{report}"
    );
    assert!(!report.contains("a block") && !report.contains("drives alone"), "{report}");
    // The qualitative claim, measured after every load: a share of the items counted per planner.
    let blocking = report
        .split("\n\n")
        .find(|block| {
            block.starts_with("| planner | share of cabinet items blocking another class after load tasks |")
        })
        .unwrap_or_else(|| panic!("no blocking table in\n{report}"));
    let shares: Vec<&str> = blocking.lines().skip(2).collect();
    assert_eq!(shares.len(), 4, "{blocking}");
    assert!(shares.iter().all(|row| row.contains(" of ") || row.ends_with("| — |")), "{blocking}");
    assert!(trials.contains("blocked: ["), "{trials}");
    // Trial 0 drawn after each of its 4 tasks, Myopic above AntTAMP: the start and 4 states a row.
    assert_eq!(trials.matches("states: [").count(), 2, "only trial 0's Myopic and AntTAMP record states");
    let strip = std::fs::read_to_string(out.join("trial-0.svg")).unwrap();
    assert!(
        strip.starts_with("<svg") && strip.contains(">Myopic<") && strip.contains(">AntTAMP<"),
        "{strip}"
    );
    assert_eq!(strip.matches("<g transform=").count(), 2 * 5, "{strip}");
    assert!(strip.contains("trial 0: the start") && strip.contains("1. ("), "{strip}");
    assert!(report.contains("![Trial 0's states after each task](trial-0.svg)"), "{report}");
}

#[test]
fn results_are_the_same_for_one_thread_or_two() {
    let (one, two) = (scratch("one-thread"), scratch("two-threads"));
    for (dir, threads) in [(&one, "1"), (&two, "2")] {
        let file = small_experiment(dir, 3, 0);
        let output = eval(&file, &["--threads", threads]);
        assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
        let stdout = text(&output.stdout);
        assert!(stdout.contains("datagen and train skipped") && stdout.contains("Prep+AntTAMP"), "{stdout}");
    }
    let read = |dir: &Path| std::fs::read(dir.join("trials.ron")).unwrap();
    assert_eq!(read(&one), read(&two));
    // Other settings in the same folder are refused, naming what differs.
    let file = small_experiment(&one, 3, 9);
    let output = eval(&file, &[]);
    assert_eq!(output.status.code(), Some(30));
    let stderr = text(&output.stderr);
    assert!(stderr.contains("error[atamp::eval::results]") && stderr.contains("seed 0 ≠ 9"), "{stderr}");
    assert!(stderr.contains("help: "), "{stderr}");
}

#[test]
fn a_killed_evaluation_resumes_to_the_same_trials() {
    let (whole, killed) = (scratch("uninterrupted"), scratch("killed"));
    let file = small_experiment(&whole, 4, 1);
    assert_eq!(eval(&file, &["--threads", "1"]).status.code(), Some(0));
    let file = small_experiment(&killed, 4, 1);
    let mut child = Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["eval", file.to_str().unwrap(), "--threads", "1"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Killed as soon as its first trial is written.
    let started = Instant::now();
    while !killed.join("trials/trial-00000.ron").exists() && started.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!killed.join("trials.ron").exists(), "the run finished before it was killed");
    // The finished trial's file damaged after it was written (a truncated copy): it is removed
    // and its trial run again, to the same record.
    let first = killed.join("trials/trial-00000.ron");
    let bytes = std::fs::read(&first).unwrap();
    std::fs::write(&first, &bytes[..bytes.len() / 2]).unwrap();
    let output = eval(&file, &["--threads", "1"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let stdout = text(&output.stdout);
    let all = stdout.clone() + &text(&output.stderr);
    assert!(all.contains("warning: a damaged trial file was removed, to run again"), "{all}");
    assert_eq!(
        std::fs::read(killed.join("trials.ron")).unwrap(),
        std::fs::read(whole.join("trials.ron")).unwrap()
    );
}

#[test]
fn a_bad_experiment_file_exits_30_with_its_position() {
    let dir = scratch("bad-file");
    let path = dir.join("experiment.ron");
    std::fs::write(&path, "(title: \"x\", domain: \".\", ful: ())").unwrap();
    let output = eval(&path, &[]);
    assert_eq!(output.status.code(), Some(30));
    let stderr = text(&output.stderr);
    assert!(
        stderr.contains("error[atamp::eval::experiment]") && stderr.contains("experiment.ron:1:"),
        "{stderr}"
    );
    let output = eval(&dir.join("missing.ron"), &[]);
    assert_eq!(output.status.code(), Some(30));
    // A model trained otherwise than the experiment says is refused.
    let file = small_experiment(&dir, 1, 0);
    std::fs::write(&file, std::fs::read_to_string(&file).unwrap().replacen("epochs: 5", "epochs: 7", 1))
        .unwrap();
    let output = eval(&file, &[]);
    assert_eq!(output.status.code(), Some(30));
    let stderr = text(&output.stderr);
    assert!(
        stderr.contains("error[atamp::eval::model_file]") && stderr.contains("trained for 5 epochs"),
        "{stderr}"
    );
    // A report of no trials is refused, not written empty.
    let file = small_experiment(&dir, 1, 0);
    let output = eval(&file, &["--report-only"]);
    assert_eq!(output.status.code(), Some(30));
    assert!(text(&output.stderr).contains("holds no finished trial"));
}

#[test]
fn the_committed_reports_are_what_their_trials_give() {
    // From the repository root, as the reports' commands are written: NAMO's and the cabinet's
    // reproductions, and the Fetch demonstration's domain.
    for experiment in
        ["domains/namo/experiment.ron", "domains/cabinet/experiment.ron", "domains/fetch/experiment.ron"]
    {
        let output = Command::new(env!("CARGO_BIN_EXE_atamp"))
            .current_dir(root())
            .args(["eval", experiment, "--report-only", "--check"])
            .output()
            .unwrap();
        assert_eq!(
            output.status.code(),
            Some(0),
            "{experiment}: {}\n{}",
            text(&output.stdout),
            text(&output.stderr)
        );
    }
    // A report edited by hand is found stale, and rewritten.
    let dir = scratch("stale");
    std::fs::create_dir_all(dir.join("results")).unwrap();
    std::fs::copy(root().join("domains/namo/experiment.ron"), dir.join("experiment.ron")).unwrap();
    for file in ["trials.ron", "stages.ron", "eval.ron"] {
        std::fs::copy(root().join("domains/namo/results").join(file), dir.join("results").join(file))
            .unwrap();
    }
    let file = dir.join("experiment.ron");
    assert_eq!(eval(&file, &["--report-only"]).status.code(), Some(0));
    let report = dir.join("RESULTS.md");
    std::fs::write(
        &report,
        std::fs::read_to_string(&report).unwrap().replace("| Myopic |", "| Myopic (edited) |"),
    )
    .unwrap();
    let output = eval(&file, &["--report-only", "--check"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(text(&output.stderr).contains("error[atamp::eval::stale]"));
    assert_eq!(eval(&file, &["--report-only"]).status.code(), Some(0));
    assert_eq!(eval(&file, &["--report-only", "--check"]).status.code(), Some(0));
}

#[test]
fn the_books_experiment_file_is_one() {
    let page = std::fs::read_to_string(root().join("book/src/reference/eval.md")).unwrap();
    let block = page.split("```ron\n").nth(1).and_then(|rest| rest.split("```").next()).unwrap();
    let dir = scratch("book");
    let path = dir.join("experiment.ron");
    std::fs::write(&path, block).unwrap();
    // It parses: what stops `--report-only` is that no trial has run yet.
    let output = eval(&path, &["--report-only"]);
    let stderr = text(&output.stderr);
    assert!(
        stderr.contains("error[atamp::eval::results]") && stderr.contains("holds no finished trial"),
        "{stderr}"
    );
}

#[test]
fn stages_run_one_by_one_and_sharded_give_the_results_of_one_run() {
    let (whole, staged) = (scratch("unstaged"), scratch("staged"));
    let experiment = format!(
        r#"(
    title: "staged",
    domain: "{}",
    paper: [("Myopic", 56.1)],
    full: (out: "full", report: "full/RESULTS.md",
        datagen: (states: 10, candidates: 1, seed: 0), train: (epochs: 1, seed: 0),
        eval: (trials: 1, tasks: 1, candidates: 1, iterations: 1, scene_seed: 500, seed: 0)),
    quick: (out: "quick", report: "quick/RESULTS.md",
        datagen: (states: 150, candidates: 1, seed: 0, check: Some((states: 4, candidates: 2))),
        train: (epochs: 1, seed: 0),
        eval: (trials: 3, tasks: 2, candidates: 2, iterations: 20, scene_seed: 500, seed: 0)),
)"#,
        root().join("domains/namo").display()
    );
    let file = whole.join("experiment.ron");
    std::fs::write(&file, experiment).unwrap();
    let (a, b) = (whole.join("a").display().to_string(), staged.join("b").display().to_string());
    let run = |extra: &[&str]| {
        let mut arguments = vec!["--quick", "--threads", "1"];
        arguments.extend_from_slice(extra);
        let output = eval(&file, &arguments);
        assert_eq!(output.status.code(), Some(0), "{extra:?}: {}", text(&output.stderr));
        output
    };
    run(&["--out", &a]);
    // Training refuses a dataset with a shard missing, and the report trials with one missing.
    run(&["--out", &b, "--stage", "datagen", "--shard", "1/2"]);
    let early = eval(&file, &["--quick", "--out", &b, "--stage", "train"]);
    assert_eq!(early.status.code(), Some(30));
    assert!(text(&early.stderr).contains("error[atamp::eval::stage]"), "{}", text(&early.stderr));
    run(&["--out", &b, "--stage", "datagen", "--shard", "2/2"]);
    run(&["--out", &b, "--stage", "train"]);
    run(&["--out", &b, "--stage", "trials", "--shard", "2/2"]);
    let early = eval(&file, &["--quick", "--out", &b, "--stage", "report"]);
    assert_eq!(early.status.code(), Some(30));
    assert!(
        text(&early.stderr).contains("2 of 3 trials are not finished (trials 0, 2)"),
        "{}",
        text(&early.stderr)
    );
    run(&["--out", &b, "--stage", "trials", "--shard", "1/2"]);
    let report = run(&["--out", &b, "--stage", "report"]);
    assert!(text(&report.stdout).contains("wrote "), "{}", text(&report.stdout));
    for name in ["trials.ron", "results.csv", "label-check.ron", "model.safetensors"] {
        let (left, right) = (whole.join("a").join(name), staged.join("b").join(name));
        assert_eq!(std::fs::read(&left).unwrap(), std::fs::read(&right).unwrap(), "{name} differs");
    }
    // `--shard` splits only datagen and trials.
    let usage = eval(&file, &["--quick", "--out", &b, "--stage", "train", "--shard", "1/2"]);
    assert_eq!(usage.status.code(), Some(2));
}
