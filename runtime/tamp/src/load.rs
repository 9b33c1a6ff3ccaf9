//! Compiling a domain's entry file for refinement, from text: the CLI reads files, tests and
//! benches embed them. Diagnostics are returned as text; the CLI renders its own.

use atamp_compiler::ir::Program;
use atamp_compiler::{FileId, MemorySources};

use crate::error::TampError;

/// Compiles `text` (named `path` in messages) and any more files, all as one unit.
pub fn compile_text(files: &[(&str, &str)]) -> Result<Program, TampError> {
    let mut sources = MemorySources::new();
    let roots: Vec<FileId> = files.iter().map(|(path, text)| sources.add(path, text)).collect();
    let compiled = atamp_compiler::compile(&roots, &mut sources);
    if compiled.has_errors() {
        let messages: Vec<String> = compiled
            .diagnostics
            .iter()
            .filter(|d| d.severity() == atamp_lang::Severity::Error)
            .map(|d| d.as_miette().to_string())
            .collect();
        return Err(TampError::model(
            format!("the files do not compile: {}", messages.join("; ")),
            "run `atamp check` on them for the full report",
        ));
    }
    Ok(compiled.program)
}
