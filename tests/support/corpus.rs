//! Finding the IPC corpus, which lives outside the repository: its files are third-party data.
//!
//! One setting, `ATAMP_BENCHMARKS`, names the folder holding `ipc/` (tier 1) and `ipc-tier2/`;
//! it defaults to `../shared/benchmarks` beside the checkout, where developers and CI have it.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The corpus root: `$ATAMP_BENCHMARKS`, or `../shared/benchmarks` beside the checkout.
pub fn root() -> PathBuf {
    match std::env::var_os("ATAMP_BENCHMARKS") {
        Some(dir) => PathBuf::from(dir),
        None => checkout().join("../shared/benchmarks"),
    }
}

/// The checkout's root: the nearest folder holding `Cargo.lock` above the crate that includes
/// this file (the root crate's tests, or the benches of `lang/` and `compiler/`).
fn checkout() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.ancestors().find(|dir| dir.join("Cargo.lock").is_file()).unwrap_or(manifest).to_path_buf()
}

/// The corpus root if it exists. When it does not, a test fails under CI (where the corpus must
/// be present) and, on a user's machine, says loudly that it did not run and returns `None`.
pub fn require(test: &str) -> Option<PathBuf> {
    let root = root();
    if root.join("ipc").is_dir() {
        return Some(root);
    }
    let message = format!(
        "the IPC corpus was not found at {} (set ATAMP_BENCHMARKS to the folder holding ipc/)",
        root.display()
    );
    if std::env::var_os("CI").is_some() {
        panic!("{test}: {message}");
    }
    // Written to stderr directly rather than with `eprintln!`, which the test harness captures
    // and shows only for failing tests: a skipped corpus test must be seen.
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr().lock(), "\n!!! {test} DID NOT RUN: {message}\n");
    None
}

/// Every `.pddl` file under `dir`, sorted, searched recursively.
pub fn pddl_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(current) = pending.pop() {
        let Ok(entries) = std::fs::read_dir(&current) else { continue };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == "pddl") {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

/// The domain folders of a tier, sorted.
pub fn domain_folders(tier: &Path) -> Vec<PathBuf> {
    let mut folders: Vec<PathBuf> = std::fs::read_dir(tier)
        .into_iter()
        .flatten()
        .flatten()
        .map(|entry| entry.path())
        .filter(|path| path.is_dir())
        .collect();
    folders.sort();
    folders
}

/// The tier-1 files (`ipc/`).
pub fn tier1(root: &Path) -> Vec<PathBuf> {
    pddl_files(&root.join("ipc"))
}

/// Every corpus file, both tiers.
pub fn all(root: &Path) -> Vec<PathBuf> {
    let mut files = pddl_files(&root.join("ipc"));
    files.extend(pddl_files(&root.join("ipc-tier2")));
    files
}

/// One column of a tier's Fast Downward results (`fd-lama-first.tsv`), by (domain folder,
/// problem); empty when the file or the column is missing.
pub fn fd_column(tier: &Path, column: &str) -> std::collections::BTreeMap<(String, String), String> {
    let Ok(text) = std::fs::read_to_string(tier.join("fd-lama-first.tsv")) else { return Default::default() };
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split('\t').collect();
    let position = |name: &str| header.iter().position(|h| *h == name);
    let (Some(d), Some(p), Some(c)) = (position("domain"), position("problem"), position(column)) else {
        return Default::default();
    };
    lines
        .map(|line| line.split('\t').collect::<Vec<_>>())
        .filter(|cells| cells.len() > d.max(p).max(c))
        .map(|cells| ((cells[d].to_string(), cells[p].to_string()), cells[c].to_string()))
        .collect()
}
