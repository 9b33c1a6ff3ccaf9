//! Quick fixes: for every diagnostic whose help names an edit, the edit. A misspelt name,
//! section, definition kind or flag becomes the name it was close to; a missing requirement is
//! added to `(:requirements …)`, an unused one removed, a builtin's module added to the
//! domain's `(:import …)`, a stray `)` removed and an unterminated string closed.

use std::collections::HashMap;

use lsp_types::{CodeAction, CodeActionKind, CodeActionOrCommand, Range, TextEdit, Uri, WorkspaceEdit};

use atamp_compiler::{CompileErrorKind, Diagnostic};
use atamp_lang::ast::{Definition, DomainSection};
use atamp_lang::{ParseErrorKind, Span};

use crate::diagnostics::span_of;
use crate::workspace::{Analysis, SourceFile};

/// The quick fixes of the diagnostics of file `file` that touch `range`.
// `Uri` caches its parse inside, which clippy takes for a mutable key; its hash and equality are
// those of its text, which never changes.
#[allow(clippy::mutable_key_type)]
pub fn quick_fixes(analysis: &Analysis, file: usize, uri: &Uri, range: Range) -> Vec<CodeActionOrCommand> {
    let source = &analysis.files[file];
    let wanted = source.lines.span(&source.text, range);
    let protocol = crate::diagnostics::of_file(analysis, file, uri, None);
    let own: Vec<&Diagnostic> = analysis.diagnostics.iter().filter(|d| d.file().0 == file).collect();
    let mut actions = Vec::new();
    for (diagnostic, shown) in own.into_iter().zip(protocol) {
        let span = span_of(diagnostic);
        if span.end < wanted.start || span.start > wanted.end {
            continue;
        }
        let Some((title, edits)) = fix(source, diagnostic, span) else { continue };
        let edits: Vec<TextEdit> = edits
            .into_iter()
            .map(|(span, text)| TextEdit::new(source.lines.range(&source.text, span), text))
            .collect();
        let mut changes = HashMap::new();
        changes.insert(uri.clone(), edits);
        actions.push(CodeActionOrCommand::CodeAction(CodeAction {
            title,
            kind: Some(CodeActionKind::QUICKFIX),
            diagnostics: Some(vec![shown]),
            edit: Some(WorkspaceEdit {
                changes: Some(changes),
                document_changes: None,
                change_annotations: None,
            }),
            command: None,
            is_preferred: Some(true),
            disabled: None,
            data: None,
        }));
    }
    actions
}

/// The fix of one diagnostic: a title and the edits (spans of `source` and their new text).
fn fix(source: &SourceFile, diagnostic: &Diagnostic, span: Span) -> Option<(String, Vec<(Span, String)>)> {
    let replace = |with: &str| Some((format!("Change to `{with}`"), vec![(span, with.to_string())]));
    match diagnostic {
        Diagnostic::Parse(_, error) => match &error.kind {
            ParseErrorKind::UnknownSection { suggestion: Some(s), .. }
            | ParseErrorKind::UnknownDefinitionKind { suggestion: Some(s), .. }
            | ParseErrorKind::UnknownRequirement { suggestion: Some(s), .. } => replace(s),
            ParseErrorKind::UnexpectedCloseParen => {
                Some(("Remove this `)`".into(), vec![(span, String::new())]))
            }
            ParseErrorKind::UnterminatedString => {
                let line_end =
                    source.text[span.start..].find('\n').map_or(source.text.len(), |n| span.start + n);
                let line_end = source.text[..line_end].trim_end_matches('\r').len();
                Some(("Close the string".into(), vec![(Span::new(line_end, line_end), "\"".into())]))
            }
            _ => None,
        },
        Diagnostic::Compile(error) => match &error.kind {
            CompileErrorKind::Unknown { suggestion: Some(s), .. } => replace(s),
            CompileErrorKind::MissingRequirement { flag, .. } => {
                // The diagnostic points at the `(:requirements …)` section: add before its `)`.
                let close =
                    span.end.checked_sub(1).filter(|&c| source.text.as_bytes().get(c) == Some(&b')'))?;
                Some((
                    format!("Add `{flag}` to the requirements"),
                    vec![(Span::new(close, close), format!(" {flag}"))],
                ))
            }
            CompileErrorKind::UnusedRequirement { flag } => {
                let before = source.text[..span.start].trim_end_matches([' ', '\t']).len();
                Some((format!("Remove `{flag}`"), vec![(Span::new(before, span.end), String::new())]))
            }
            CompileErrorKind::NotImported { module, .. } => {
                let (at, text) = import_insertion(source, span, module)?;
                Some((format!("Import `{module}`"), vec![(Span::new(at, at), text)]))
            }
            _ => None,
        },
    }
}

/// Where and what to write to import `module` in the domain around `span`: into its
/// `(:import …)` if it has one, else a new section after the `(domain NAME)` header.
fn import_insertion(source: &SourceFile, span: Span, module: &str) -> Option<(usize, String)> {
    let domain = source.parsed.file.definitions.iter().find_map(|definition| match definition {
        Definition::Domain(domain) if domain.span.start <= span.start && span.end <= domain.span.end => {
            Some(domain)
        }
        _ => None,
    })?;
    let import = domain.sections.iter().find_map(|section| match section {
        DomainSection::Import(_, span) => Some(*span),
        _ => None,
    });
    match import {
        Some(section) => Some((section.end.checked_sub(1)?, format!(" {module}"))),
        None => {
            let header_end = source.text[domain.name.span.end..].find(')')? + domain.name.span.end + 1;
            Some((header_end, format!("\n  (:import {module})")))
        }
    }
}
