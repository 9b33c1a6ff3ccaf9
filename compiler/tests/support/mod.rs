//! What the grounding and finite-domain tests share: sources compiled and the first problem
//! grounded, and the repository's fixtures read by path.

#![allow(dead_code)]

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{check_files, FileId};

/// `sources` parsed and checked (asserting no error), with the first problem grounded on the
/// first domain.
pub fn compile_and_ground(sources: &[&str]) -> (atamp_compiler::ir::Program, GroundTask) {
    let parsed: Vec<_> = sources.iter().map(|s| atamp_lang::parse(s)).collect();
    for p in &parsed {
        assert!(!p.has_errors(), "{:?}", p.errors);
    }
    let files: Vec<_> = parsed.iter().enumerate().map(|(i, p)| (FileId(i), &p.file)).collect();
    let checked = check_files(&files);
    assert!(!checked.has_errors(), "{:#?}", checked.errors);
    let program = checked.program;
    let task = ground(&program.domains[0], &program.problems[0]);
    (program, task)
}

/// A file of the repository, by its path from the root (`tests/fixtures/pddl/…`).
pub fn fixture(path: &str) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}
