//! Input that must never crash atamp or mislead it: devices, pipes and folders where a file is
//! expected, files above the input limit, imports of either, counts of zero, time limits that
//! are not a positive number of seconds, drawings in formats atamp does not write, a problem of
//! another domain, and a domain folder named `.`.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use support::cli::{atamp, namo, text};

fn scratch(test: &str) -> PathBuf {
    support::cli::scratch("inputs", test)
}

fn write(dir: &Path, name: &str, contents: impl AsRef<[u8]>) -> String {
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path.display().to_string()
}

/// The binary run with `arguments`, killed (and the test failed) if it takes more than 30 s: a
/// file read without end must fail the test, not hang the suite.
fn atamp_quickly(arguments: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(arguments)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(30) {
            child.kill().unwrap();
            panic!("`atamp {}` did not finish in 30 s", arguments.join(" "));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

/// Asserts a usage error: clap's exit 2 and its message naming the flag, with `reason`.
fn assert_usage_error(output: &Output, flag: &str, reason: &str) {
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{flag}: {err}");
    assert!(err.contains("invalid value") && err.contains(flag) && err.contains(reason), "{flag}: {err}");
}

const DOMAIN: &str =
    "(define (domain d) (:requirements :strips) (:predicates (p)) (:action a :effect (p)))\n";
const PROBLEM: &str = "(define (problem q) (:domain d) (:init) (:goal (p)))\n";

#[test]
fn a_device_a_pipe_or_a_folder_is_not_read() {
    let dir = scratch("not_a_file");
    let domain = write(&dir, "domain.pddl", DOMAIN);
    let problem = write(&dir, "p01.pddl", PROBLEM);
    let plan = write(&dir, "plan.txt", "(a)\n");
    let fifo = dir.join("pipe.pddl");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let fifo = fifo.display().to_string();
    let folder = dir.display().to_string();
    let namo = namo();
    let cases: Vec<(Vec<&str>, &str, &str)> = vec![
        (vec!["check", "/dev/zero"], "/dev/zero", "a device"),
        (vec!["check", &fifo], &fifo, "a pipe"),
        (vec!["fmt", "--check", "/dev/zero"], "/dev/zero", "a device"),
        (vec!["plan", &domain, "/dev/zero"], "/dev/zero", "a device"),
        (vec!["plan", &folder, &problem], &folder, "a folder"),
        (vec!["validate", &domain, &problem, "/dev/zero"], "/dev/zero", "a device"),
        (vec!["validate", &domain, &problem, &fifo], &fifo, "a pipe"),
        (vec!["run", "/dev/zero", "--task", "(reach b1)"], "/dev/zero", "a device"),
        (vec!["eval", "/dev/zero"], "/dev/zero", "a device"),
        // Model files are read by the estimator, after the same check.
        (vec!["run", &namo, "--task", "(reach b1)", "--anticipatory", "/dev/zero"], "/dev/zero", "a device"),
        (vec!["prepare", &namo, "--model", &fifo], &fifo, "a pipe"),
    ];
    for (arguments, name, what) in &cases {
        let output = atamp_quickly(arguments);
        let err = text(&output.stderr);
        assert_eq!(output.status.code(), Some(30), "{arguments:?}: {err}");
        assert!(err.contains("error[atamp::io::not_a_file]"), "{arguments:?}: {err}");
        assert!(err.contains(&format!("`{name}` is not a regular file but {what}")), "{arguments:?}: {err}");
        assert!(
            err.contains("help: give the file itself: atamp reads only regular files"),
            "{arguments:?}: {err}"
        );
    }
    // The plan read fine beside them.
    assert_eq!(atamp(&["validate", &domain, &problem, &plan]).status.code(), Some(0));
}

#[test]
fn an_import_of_a_device_is_an_error_at_the_import() {
    let dir = scratch("import_device");
    // The same device three ways: by absolute path, by a relative path up to `/`, by a link.
    let depth = std::fs::canonicalize(&dir).unwrap().components().count() - 1;
    let upwards = format!("{}dev/zero", "../".repeat(depth));
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.atamp")).unwrap();
    for path in ["/dev/zero", upwards.as_str(), "zero.atamp"] {
        let domain = write(
            &dir,
            "d.atamp",
            format!("(define (domain d)\n  (:import \"{path}\")\n  (:predicates (p)))\n"),
        );
        let output = atamp_quickly(&["check", &domain]);
        let err = text(&output.stderr);
        assert_eq!(output.status.code(), Some(30), "{path}: {err}");
        assert!(
            err.contains(&format!("{domain}:2:12: error[atamp::resolve::unresolved_import]")),
            "{path}: {err}"
        );
        assert!(err.contains("not a regular file but a device"), "{path}: {err}");
    }
}

#[test]
fn a_file_above_the_input_limit_is_refused_and_the_flag_raises_it() {
    let dir = scratch("too_large");
    // A clean domain of just over one MiB: a comment makes up the size.
    let padding = format!(";{}\n", "x".repeat(1 << 20));
    let large = write(&dir, "large.pddl", format!("{DOMAIN}{padding}"));
    let output = atamp_quickly(&["check", "--max-input-size", "1", &large]);
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{err}");
    assert!(
        err.contains(&format!(
            "{large}:1:1: error[atamp::io::too_large]: `{large}` is larger than the input limit of 1 MiB"
        )),
        "{err}"
    );
    assert!(
        err.contains("help: if the file is meant to be this large, raise the limit: `--max-input-size 4`"),
        "{err}"
    );
    let output = atamp_quickly(&["check", "--max-input-size", "2", &large]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    // The default, 256 MiB, reads it.
    assert_eq!(atamp_quickly(&["check", &large]).status.code(), Some(0));
    // An import above the limit is refused at the import.
    write(&dir, "module.atamp", format!("(define (module lab/big))\n{padding}"));
    let importer = write(&dir, "d.atamp", "(define (domain d)\n  (:import \"module.atamp\"))\n");
    let output = atamp_quickly(&["check", "--max-input-size", "1", &importer]);
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{err}");
    assert!(err.contains("error[atamp::resolve::unresolved_import]"), "{err}");
    assert!(
        err.contains("larger than the input limit of 1 MiB (raise it with `--max-input-size MIB`)"),
        "{err}"
    );
    // Every command that reads sources takes the flag; a limit of 0 is a usage error.
    let output = atamp(&["check", "--max-input-size", "0", &large]);
    assert_usage_error(&output, "--max-input-size", "0");
    let problem = write(&dir, "p01.pddl", PROBLEM);
    let output = atamp_quickly(&["plan", "--max-input-size", "1", &large, &problem]);
    assert!(text(&output.stderr).contains("error[atamp::io::too_large]"), "{}", text(&output.stderr));
    let output = atamp_quickly(&["fmt", "--check", "--max-input-size", "1", &large]);
    assert!(text(&output.stderr).contains("error[atamp::io::too_large]"), "{}", text(&output.stderr));
}

#[test]
fn counts_of_zero_are_usage_errors() {
    let task = ["run", &namo(), "--task", "(reach b1)"].map(String::from);
    for flag in ["--candidates", "--samples-per-step", "--skeletons"] {
        let mut arguments: Vec<&str> = task.iter().map(String::as_str).collect();
        arguments.extend([flag, "0"]);
        assert_usage_error(&atamp(&arguments), flag, "must be at least 1");
    }
    assert_usage_error(&atamp(&["run", &namo(), "--sequence", "0"]), "--sequence", "must be at least 1");
    let dir = scratch("counts");
    let out = dir.join("data").display().to_string();
    let output = atamp(&["datagen", &namo(), "--states", "4", "--out", &out, "--candidates", "0"]);
    assert_usage_error(&output, "--candidates", "must be at least 1");
}

#[test]
fn time_limits_are_positive_seconds_and_inf_means_none() {
    let dir = scratch("time_limits");
    let domain = write(&dir, "domain.pddl", DOMAIN);
    let problem = write(&dir, "p01.pddl", PROBLEM);
    for (value, reason) in [
        ("0", "a limit of 0 s ends every run at once"),
        ("-1", "cannot be negative"),
        ("NaN", "give a positive number of seconds, or `inf`"),
        ("soon", "is not a number of seconds"),
    ] {
        let output = atamp(&["plan", &domain, &problem, "--time-limit", value]);
        assert_usage_error(&output, "--time-limit", reason);
        let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--time-limit", value]);
        assert_usage_error(&output, "--time-limit", reason);
    }
    // `inf`, and limits too long for any run, mean none; they used to panic.
    for value in ["inf", "1e20", "1e300"] {
        let output = atamp(&["plan", &domain, &problem, "--time-limit", value]);
        assert_eq!(output.status.code(), Some(0), "{value}: {}", text(&output.stderr));
    }
    let open = Path::new(&namo()).join("open.atamp").display().to_string();
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", &open, "--time-limit", "inf"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let help = text(&atamp(&["run", "--help"]).stdout);
    assert!(help.contains("`inf`") && help.contains("for none"), "{help}");
}

#[test]
fn render_takes_svg_or_html_and_prepare_only_svg() {
    let dir = scratch("render");
    let model = dir.join("model.safetensors").display().to_string();
    for (path, reason) in [
        ("plan.png", "atamp draws SVG (from above) or an HTML page (in 3-D), not `.png`"),
        ("plan", "give a path ending in `.svg` or `.html`"),
    ] {
        let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--render", path]);
        assert_usage_error(&output, "--render", reason);
    }
    for (path, reason) in [
        ("plan.png", "atamp prepare draws only SVG, not `.png`"),
        ("plan", "give a path ending in `.svg`"),
        ("plan.html", "a preparation is drawn from above, not played"),
    ] {
        let output = atamp(&["prepare", &namo(), "--model", &model, "--render", path]);
        assert_usage_error(&output, "--render", reason);
    }
}

#[test]
fn trajectories_take_only_json() {
    for path in ["plan.txt", "plan"] {
        let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--trajectory", path]);
        assert_usage_error(&output, "--trajectory", "give a path ending in `.json`");
    }
}

#[test]
fn a_problem_of_another_domain_is_refused_at_its_domain_name() {
    let dir = scratch("other_domain");
    let domain = write(&dir, "domain.pddl", DOMAIN);
    let problem = write(&dir, "p01.pddl", "(define (problem q) (:domain e) (:init) (:goal (p)))\n");
    let plan = write(&dir, "plan.txt", "(a)\n");
    for arguments in [vec!["plan", &domain, &problem], vec!["validate", &domain, &problem, &plan]] {
        let output = atamp(&arguments);
        let err = text(&output.stderr);
        assert_eq!(output.status.code(), Some(30), "{err}");
        assert!(
            err.contains(&format!(
                "{problem}:1:30: error[atamp::plan::other_domain]: this problem is of domain `e`, but the domain file defines `d`"
            )),
            "{err}"
        );
        assert!(err.contains("help: give the file that defines domain `e`, or write `(:domain d)`"), "{err}");
        // The error replaces `check`'s warning, which would say the problem was checked on its own.
        assert!(!err.contains("atamp::link::missing_domain") && !err.contains("no_problem"), "{err}");
    }
    // `check` still only warns.
    let output = atamp(&["check", &domain, &problem]);
    assert_eq!(output.status.code(), Some(0));
    assert!(text(&output.stderr).contains("warning[atamp::link::missing_domain]"));
}

#[test]
fn a_domain_folder_given_as_dot_reads_its_entry_file() {
    // `.` has no file name of its own: its entry file is that of the folder it stands for.
    let output = Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["run", ".", "--task", "(reach b99)"])
        .current_dir(namo())
        .output()
        .unwrap();
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{err}");
    assert!(err.contains("error[atamp::run::task]") && err.contains("no object `b99`"), "{err}");
    let output = Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["run", "..", "--task", "(reach b99)"])
        .current_dir(Path::new(&namo()).join("results"))
        .output()
        .unwrap();
    let err = text(&output.stderr);
    assert!(err.contains("no object `b99`"), "{err}");
}
