//! The compiler's entry: from files a source provider holds to the typed IR and every
//! diagnostic, parse errors included.

use atamp_lang::Severity;

use crate::check::{check_files_with, Checked};
use crate::diagnostic::{Diagnostic, FileId};
use crate::imports::resolve_imports;
use crate::ir::Program;
use crate::robots::locate_urdfs;
use crate::source::SourceProvider;

/// What compiling produced.
#[derive(Debug)]
pub struct Compiled {
    /// The IR of everything that checked (empty when a file has syntax errors).
    pub program: Program,
    /// Every diagnostic, in the order found.
    pub diagnostics: Vec<Diagnostic>,
}

impl Compiled {
    /// Whether any diagnostic is an error.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(|d| d.severity() == Severity::Error)
    }
}

/// Parses `roots` and everything they import through `sources`, then checks them together.
/// Checking runs only when every file parses: definitions that did not parse would show up as
/// unknown names.
pub fn compile(roots: &[FileId], sources: &mut dyn SourceProvider) -> Compiled {
    let mut diagnostics: Vec<Diagnostic> = Vec::new();
    let mut parse_failed = false;
    // Only the syntax trees are kept: the lossless tree is the formatter's, and freeing it
    // section by section keeps it out of the peak memory of a large file.
    let mut parsed = Vec::with_capacity(roots.len());
    for root in roots {
        let result = atamp_lang::parse_syntax_bytes(sources.bytes(*root));
        parse_failed |= result.has_errors();
        diagnostics.extend(result.errors.into_iter().map(|e| Diagnostic::Parse(*root, e)));
        parsed.push((*root, result.file));
    }
    if parse_failed {
        return Compiled { program: Program::empty(), diagnostics };
    }
    let files: Vec<_> = parsed.iter().map(|(file, parsed)| (*file, parsed)).collect();
    let imports = resolve_imports(&files, sources, &mut diagnostics);
    let Checked { mut program, errors } = check_files_with(&files, Some(&imports));
    diagnostics.extend(errors.into_iter().map(Diagnostic::Compile));
    locate_urdfs(&files, &mut program, sources, &mut diagnostics);
    Compiled { program, diagnostics }
}
