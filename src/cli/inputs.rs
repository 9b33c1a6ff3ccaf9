//! Turning the paths on the command line into the list of files to read: files as given,
//! folders searched recursively for `.atamp` and `.pddl` files, in sorted order.

use std::path::{Path, PathBuf};

/// Whether `path` names a file atamp reads.
pub fn is_source(path: &Path) -> bool {
    path.extension().is_some_and(|e| e == "atamp" || e == "pddl")
}

/// The files named by `paths`; a folder contributes every source file under it, sorted, and a
/// path that does not exist is kept so that reading it reports the error.
pub fn expand(paths: &[PathBuf]) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut found = Vec::new();
            collect(path, &mut found);
            found.sort();
            files.extend(found);
        } else {
            files.push(path.clone());
        }
    }
    files
}

fn collect(dir: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(&path, found);
        } else if is_source(&path) {
            found.push(path);
        }
    }
}
