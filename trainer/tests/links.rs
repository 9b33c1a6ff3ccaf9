//! `atamp-train` is the one executable that loads libtorch, with a run path to it: its dynamic
//! section names libtorch (the positive control of `tests/startup.rs`, which holds `atamp` to
//! naming none), and it starts and shows its options.

#[path = "../../tests/support/elf.rs"]
mod elf;

use std::path::Path;

#[test]
fn the_trainer_loads_libtorch_and_starts() {
    let trainer = elf::needed_libraries(Path::new(env!("CARGO_BIN_EXE_atamp-train")));
    assert!(trainer.iter().any(|l| elf::is_libtorch(l)), "{trainer:?}");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_atamp-train")).arg("--help").output();
    let output = output.expect("atamp-train runs");
    assert_eq!(output.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&output.stdout).contains("--export-graphs"));
}
