//! Where the checker's phases put their diagnostics: one file's reporter, and the typo
//! suggestion every "unknown name" message offers. A leaf, so that every phase (and the
//! importer, which checks imported modules) can report without importing the checker's entry.

use atamp_lang::Span;

use crate::diagnostic::{CompileError, CompileErrorKind, FileId};

/// Collects diagnostics for one file.
pub struct Reporter<'e> {
    file: FileId,
    errors: &'e mut Vec<CompileError>,
}

impl<'e> Reporter<'e> {
    /// A reporter for `file` that appends to `errors`.
    pub fn new(file: FileId, errors: &'e mut Vec<CompileError>) -> Reporter<'e> {
        Reporter { file, errors }
    }

    /// Reports an error-level (or, by kind, warning-level) diagnostic at `span`.
    pub fn error(&mut self, kind: CompileErrorKind, span: Span) {
        self.errors.push(CompileError::new(kind, self.file, span));
    }
}

/// The closest of `candidates` to `word`, if it is a plausible typo.
pub fn suggest<'a>(word: &str, candidates: impl Iterator<Item = &'a str>) -> Option<String> {
    let candidates: Vec<&str> = candidates.collect();
    atamp_lang::diagnostic::closest(word, &candidates).map(str::to_string)
}
