//! The compiler's diagnostics as the protocol's: the same code, range, message and severity
//! `atamp check` prints, the help line as related information, and a link to the code's entry
//! on the book's diagnostics page when the client gave the book's address.

use std::str::FromStr;

use lsp_types::{
    CodeDescription, Diagnostic, DiagnosticRelatedInformation, DiagnosticSeverity, Location, NumberOrString,
    Uri,
};

use atamp_lang::{Severity, Span};

use crate::workspace::Analysis;

/// The protocol diagnostics of file `file` of `analysis`, whose URI is `uri`.
pub fn of_file(analysis: &Analysis, file: usize, uri: &Uri, book: Option<&str>) -> Vec<Diagnostic> {
    let source = &analysis.files[file];
    analysis
        .diagnostics
        .iter()
        .filter(|d| d.file().0 == file)
        .map(|diagnostic| {
            let range = source.lines.range(&source.text, span_of(diagnostic));
            let miette = diagnostic.as_miette();
            let code = miette.code().map(|c| c.to_string()).unwrap_or_default();
            let mut related = Vec::new();
            if let Some(help) = miette.help() {
                related.push(DiagnosticRelatedInformation {
                    location: Location::new(uri.clone(), range),
                    message: format!("help: {help}"),
                });
            }
            Diagnostic {
                range,
                severity: Some(match diagnostic.severity() {
                    Severity::Error => DiagnosticSeverity::ERROR,
                    Severity::Warning => DiagnosticSeverity::WARNING,
                    Severity::Advice => DiagnosticSeverity::HINT,
                }),
                code_description: book.and_then(|base| link(base, &code)),
                code: Some(NumberOrString::String(code)),
                source: Some("atamp".to_string()),
                message: miette.to_string(),
                related_information: (!related.is_empty()).then_some(related),
                tags: None,
                data: None,
            }
        })
        .collect()
}

/// Where a diagnostic points.
pub fn span_of(diagnostic: &atamp_compiler::Diagnostic) -> Span {
    match diagnostic {
        atamp_compiler::Diagnostic::Parse(_, error) => error.span,
        atamp_compiler::Diagnostic::Compile(error) => error.span,
    }
}

/// The address of `code`'s entry on the book's diagnostics page under `base`: mdBook makes a
/// heading's id from its text, keeping letters, digits, `_` and `-` (so the colons go).
pub fn link(base: &str, code: &str) -> Option<CodeDescription> {
    let anchor: String = code.chars().filter(|c| c.is_alphanumeric() || *c == '_' || *c == '-').collect();
    let href = format!("{}/reference/diagnostics.html#{}", base.trim_end_matches('/'), anchor.to_lowercase());
    Uri::from_str(&href).ok().map(|href| CodeDescription { href })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_name_the_heading_mdbook_writes() {
        let link = link("https://example.org/atamp/", "atamp::resolve::unknown_predicate").map(|d| d.href);
        assert_eq!(
            link.as_ref().map(|l| l.as_str()),
            Some("https://example.org/atamp/reference/diagnostics.html#atampresolveunknown_predicate")
        );
    }
}
