//! The compiler's entry: from files a source provider holds to the typed IR and every
//! diagnostic, parse errors included.

use atamp_lang::{ParseError, Severity};

use crate::check::{check_files_with, Checked};
use crate::diagnostic::{CompileError, FileId};
use crate::imports::resolve_imports;
use crate::ir::Program;
use crate::source::SourceProvider;

/// A diagnostic of any phase, with the file it concerns.
#[derive(Clone, Debug)]
pub enum Diagnostic {
    /// A syntax error (or warning) in a file.
    Parse(FileId, ParseError),
    /// A semantic error (or warning).
    Compile(CompileError),
}

impl Diagnostic {
    /// The file it concerns.
    pub fn file(&self) -> FileId {
        match self {
            Diagnostic::Parse(file, _) => *file,
            Diagnostic::Compile(error) => error.file,
        }
    }

    /// How serious it is.
    pub fn severity(&self) -> Severity {
        match self {
            Diagnostic::Parse(_, error) => error.severity(),
            Diagnostic::Compile(error) => error.severity(),
        }
    }

    /// The diagnostic for rendering.
    pub fn as_miette(&self) -> &dyn miette::Diagnostic {
        match self {
            Diagnostic::Parse(_, error) => error,
            Diagnostic::Compile(error) => error,
        }
    }
}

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
    let parsed: Vec<_> = roots.iter().map(|r| (*r, atamp_lang::parse_bytes(sources.bytes(*r)))).collect();
    let mut diagnostics: Vec<Diagnostic> = Vec::new();
    let mut parse_failed = false;
    for (file, result) in &parsed {
        parse_failed |= result.has_errors();
        diagnostics.extend(result.errors.iter().cloned().map(|e| Diagnostic::Parse(*file, e)));
    }
    if parse_failed {
        return Compiled { program: Program::empty(), diagnostics };
    }
    let files: Vec<_> = parsed.iter().map(|(file, result)| (*file, &result.file)).collect();
    let imported = resolve_imports(&files, sources, &mut diagnostics);
    let Checked { program, errors } = check_files_with(&files, Some(&imported));
    diagnostics.extend(errors.into_iter().map(Diagnostic::Compile));
    Compiled { program, diagnostics }
}
