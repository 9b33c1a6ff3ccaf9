//! Start-up without libtorch: the `atamp` binary's dynamic section names no libtorch library
//! (only `atamp-train`, its own package in `trainer/`, links it; `trainer/tests/links.rs` checks
//! that one), and `atamp train` reaches the trainer with its arguments as given.

#[path = "support/elf.rs"]
mod elf;
mod support;

use std::path::Path;

use elf::{is_libtorch, needed_libraries};
use support::cli::{atamp, text};

#[test]
fn atamp_needs_no_libtorch() {
    let atamp = needed_libraries(Path::new(env!("CARGO_BIN_EXE_atamp")));
    assert!(atamp.iter().any(|l| l.starts_with("libc.so")), "{atamp:?}");
    assert!(!atamp.iter().any(|l| is_libtorch(l)), "atamp loads libtorch: {atamp:?}");
}

#[test]
fn atamp_train_runs_the_trainer_with_its_arguments() {
    let output = atamp(&["train", "--help"]);
    assert_eq!(output.status.code(), Some(0));
    let help = text(&output.stdout);
    assert!(help.contains("--epochs") && help.contains("--raw-labels"), "{help}");
    let output = atamp(&["train", "no/such/data", "--domain", "no/such/domain", "--out", "m.safetensors"]);
    assert_eq!(output.status.code(), Some(30));
    // A trainer that is not there is an internal error naming it, never a panic.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["train", "data", "--domain", "d", "--out", "m"])
        .env("ATAMP_TRAIN", "/no/such/atamp-train")
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(40));
    let err = text(&output.stderr);
    assert!(err.contains("error[atamp::train::trainer]") && err.contains("/no/such/atamp-train"), "{err}");
}
