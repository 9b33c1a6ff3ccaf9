//! Long jobs lose nothing when killed: `atamp prepare` and `atamp run --plan-file` killed with
//! SIGKILL at seeded points leave their output as it was (absent, or the last complete file),
//! never half written, and running the command again writes the bytes an uninterrupted run
//! writes. (`datagen` and `eval`, which resume, have their kill tests beside their other tests.)

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use support::cli::{namo, scratch, text};

/// The shipped NAMO model, which `prepare` anneals against.
fn model() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/namo/results/model.safetensors").display().to_string()
}

/// Runs `arguments` to completion and returns the bytes of `out`.
fn completed(arguments: &[&str], out: &Path) -> Vec<u8> {
    let output = Command::new(env!("CARGO_BIN_EXE_atamp")).args(arguments).output().unwrap();
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    std::fs::read(out).unwrap()
}

/// Starts `arguments`, kills the process with SIGKILL after `delay`, and waits for it.
fn killed_after(arguments: &[&str], delay: Duration) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(arguments)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(delay);
    let _ = child.kill();
    child.wait().unwrap();
}

/// The kill points: a fixed seed's delays, spread over start-up, the work and the write.
fn delays() -> Vec<Duration> {
    let mut state: u64 = 0x5eed;
    (0..4)
        .map(|_| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            Duration::from_millis(20 + (state >> 33) % 900)
        })
        .collect()
}

/// The files in `dir` but `keep`: what a killed run left beside its output.
fn leftovers(dir: &Path, keep: &[&PathBuf]) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| !keep.contains(&p))
        .map(|p| p.display().to_string())
        .collect()
}

#[test]
fn a_killed_prepare_leaves_its_output_whole_and_a_rerun_writes_the_same_bytes() {
    let dir = scratch("crash", "prepare");
    let out = dir.join("prepared.atamp");
    let model = model();
    let namo = namo();
    let arguments = |out: &Path| -> Vec<String> {
        [
            "prepare",
            &namo,
            "--model",
            &model,
            "--iterations",
            "3000",
            "--scene-seed",
            "1",
            "--seed",
            "2",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain([out.display().to_string()])
        .collect()
    };
    let reference = dir.join("reference.atamp");
    let args = arguments(&reference);
    let whole = completed(&args.iter().map(String::as_str).collect::<Vec<_>>(), &reference);
    for delay in delays() {
        let args = arguments(&out);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let before = std::fs::read(&out).ok();
        killed_after(&args, delay);
        // The output is as it was, or complete: never a part of it.
        match std::fs::read(&out) {
            Ok(bytes) => assert!(
                Some(&bytes) == before.as_ref() || bytes == whole,
                "a half-written output after {delay:?}"
            ),
            Err(_) => assert!(before.is_none()),
        }
        let rerun = completed(&args, &out);
        assert_eq!(rerun, whole, "a rerun after a kill at {delay:?} wrote other bytes");
    }
    // A kill during the write leaves a temporary file; the next write removes it.
    assert_eq!(leftovers(&dir, &[&out, &reference]), Vec::<String>::new());
}

#[test]
fn a_killed_run_leaves_its_plan_file_whole() {
    let dir = scratch("crash", "run");
    let plan = dir.join("plan.ron");
    let namo = namo();
    let plan_arg = plan.display().to_string();
    let arguments = [
        "run",
        &namo,
        "--sequence",
        "20",
        "--scene-seed",
        "2",
        "--seed",
        "3",
        "--candidates",
        "30",
        "--plan-file",
        &plan_arg,
    ];
    let whole = completed(&arguments, &plan);
    for delay in delays() {
        killed_after(&arguments, delay);
        let bytes = std::fs::read(&plan).unwrap();
        assert_eq!(bytes, whole, "the plan file changed after a kill at {delay:?}");
    }
}
