//! Turning the paths on the command line into the files to read: files as given, folders
//! searched recursively for `.atamp` and `.pddl` files, in sorted order; and, for `check`, into
//! compilation units.

use std::path::{Path, PathBuf};

use super::error::CommandError;
use super::read::InputLimit;

/// A domain's entry file: `FOLDER/FOLDER-NAME.atamp` for a folder (as `domains/namo`), or the
/// file itself. The folder's name is that of its canonical path, so `.` and `..` name the folder
/// they stand for.
pub fn entry_file(domain: &Path) -> PathBuf {
    if domain.is_dir() {
        let canonical = std::fs::canonicalize(domain).unwrap_or_else(|_| domain.to_path_buf());
        let name = canonical.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        domain.join(format!("{name}.atamp"))
    } else {
        domain.to_path_buf()
    }
}

/// Compiles a domain (its entry file, then `more` files such as a scene) as one unit, each file
/// read within `limit`, showing every diagnostic; the IR, or an error (already shown) when a file
/// cannot be read or has errors.
pub fn compile_domain(
    domain: &Path,
    more: &[PathBuf],
    limit: InputLimit,
) -> Result<atamp_compiler::ir::Program, CommandError> {
    let entry = entry_file(domain);
    let mut paths = vec![entry.clone()];
    paths.extend(more.iter().cloned());
    let mut reporter = super::output::Reporter::new(super::output::Format::Human);
    let mut sources = super::sources::FileSources::new(limit);
    let (read, compiled) = sources.compile_unit(&paths, &mut reporter);
    if read < paths.len() || reporter.errors > 0 {
        if read < paths.len() && !entry.exists() {
            eprintln!("  help: give a domain folder holding `NAME/NAME.atamp`, or the `.atamp` file itself");
        }
        return Err(CommandError::already_shown(super::exit::BAD_INPUT));
    }
    Ok(compiled.program)
}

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

/// The compilation units `paths` name: the files given by name form one unit, checked together;
/// every folder under a folder given forms a unit of the source files directly in it. So
/// `atamp check benchmarks/` checks each domain folder with its own problems, even where two
/// folders hold domains of the same name.
pub fn units(paths: &[PathBuf]) -> Vec<Vec<PathBuf>> {
    let mut named = Vec::new();
    let mut units = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut found = Vec::new();
            collect(path, &mut found);
            found.sort();
            let mut by_folder: Vec<(PathBuf, Vec<PathBuf>)> = Vec::new();
            for file in found {
                let folder = file.parent().map(Path::to_path_buf).unwrap_or_default();
                match by_folder.last_mut() {
                    Some((last, files)) if *last == folder => files.push(file),
                    _ => by_folder.push((folder, vec![file])),
                }
            }
            units.extend(by_folder.into_iter().map(|(_, files)| files));
        } else {
            named.push(path.clone());
        }
    }
    if !named.is_empty() {
        units.insert(0, named);
    }
    units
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
