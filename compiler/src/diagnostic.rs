//! Compiler diagnostics: a kind carrying data, the file and span it concerns, and the words.

use std::fmt;

use atamp_lang::{Severity, Span};

/// Which of the files handed to the compiler a diagnostic concerns (an index into that list).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct FileId(pub usize);

/// Everything the compiler can complain about so far.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CompileErrorKind {
    /// A problem (or task distribution, featurisation, scene) names a domain none of the given
    /// files defines. A warning: a problem file checked alone is still worth checking.
    MissingDomain {
        /// The domain's name as written.
        domain: String,
        /// The kind of definition that names it.
        definition: &'static str,
    },
}

/// One compiler diagnostic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CompileError {
    /// What went wrong.
    pub kind: CompileErrorKind,
    /// The file it concerns.
    pub file: FileId,
    /// Where in that file.
    pub span: Span,
}

impl CompileError {
    /// The stable code, `atamp::<phase>::<kind>`.
    pub fn code(&self) -> &'static str {
        match self.kind {
            CompileErrorKind::MissingDomain { .. } => "atamp::link::missing_domain",
        }
    }

    /// How serious it is.
    pub fn severity(&self) -> Severity {
        match self.kind {
            CompileErrorKind::MissingDomain { .. } => Severity::Warning,
        }
    }

    /// The help line.
    pub fn help(&self) -> String {
        match &self.kind {
            CompileErrorKind::MissingDomain { domain, .. } => {
                format!("pass the file defining `{domain}` too, e.g. `atamp check domain.pddl problem.pddl`")
            }
        }
    }
}

impl fmt::Display for CompileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            CompileErrorKind::MissingDomain { domain, definition } => write!(
                f,
                "the domain `{domain}` of this {definition} is not among the files checked; \
                 checked on its own"
            ),
        }
    }
}

impl std::error::Error for CompileError {}

impl miette::Diagnostic for CompileError {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(CompileError::code(self)))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(match CompileError::severity(self) {
            Severity::Advice => miette::Severity::Advice,
            Severity::Warning => miette::Severity::Warning,
            Severity::Error => miette::Severity::Error,
        })
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(CompileError::help(self)))
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let label = miette::LabeledSpan::new_primary_with_span(Some("domain not given".into()), self.span);
        Some(Box::new(std::iter::once(label)))
    }
}
