//! Running the `atamp` binary from end-to-end tests: scratch folders, the shipped NAMO domain,
//! and outputs as text.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A scratch folder unique to one test of `group`, emptied first.
pub fn scratch(group: &str, test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(group).join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The binary run with `arguments`, to completion.
pub fn atamp(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_atamp")).args(arguments).output().unwrap()
}

/// Bytes of an output as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The shipped NAMO domain folder.
pub fn namo() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/namo").display().to_string()
}

/// The shipped cabinet domain's folder.
pub fn cabinet() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/cabinet").display().to_string()
}

/// The shipped Fetch demonstration's domain folder.
pub fn fetch() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/fetch").display().to_string()
}

/// NAMO's fixed walled scene, `namo-wall`.
pub fn namo_wall() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/namo/wall.atamp").display().to_string()
}
