//! Go to definition, find references and rename, over every file of the unit and what it
//! imports. Names match as PDDL matches them, ignoring case, so a rename rewrites `Block` and
//! `block` alike.

use std::collections::HashMap;

use lsp_types::{Location, PrepareRenameResponse, TextEdit, Uri, WorkspaceEdit};

use crate::index::{Kind, Symbol};
use crate::workspace::Analysis;

/// The URI of file `file`, writing a stdlib module out first so the editor can open it.
fn uri_of(analysis: &Analysis, file: usize) -> Option<Uri> {
    let source = &analysis.files[file];
    if source.embedded {
        crate::stdlib::materialise(crate::stdlib::module_at(&source.path)?);
    }
    crate::uri::from_path(&source.path)
}

fn location(analysis: &Analysis, file: usize, span: atamp_lang::Span) -> Option<Location> {
    let source = &analysis.files[file];
    Some(Location::new(uri_of(analysis, file)?, source.lines.range(&source.text, span)))
}

/// Where the name at `offset` is declared.
pub fn definition(analysis: &Analysis, file: usize, offset: usize) -> Vec<Location> {
    let Some(symbol) = analysis.index.at(file, offset).and_then(|o| o.symbol.as_ref()) else {
        return Vec::new();
    };
    analysis
        .index
        .declarations(symbol)
        .into_iter()
        .filter_map(|declaration| location(analysis, declaration.file, declaration.span))
        .collect()
}

/// Every place the name at `offset` is written, its declarations only if `declarations`.
pub fn references(analysis: &Analysis, file: usize, offset: usize, declarations: bool) -> Vec<Location> {
    let Some(symbol) = analysis.index.at(file, offset).and_then(|o| o.symbol.as_ref()) else {
        return Vec::new();
    };
    analysis
        .index
        .references(symbol)
        .filter(|o| declarations || !o.declaration)
        .filter(|o| !analysis.files[o.file].embedded || o.declaration)
        .filter_map(|o| location(analysis, o.file, o.span))
        .collect()
}

/// Whether the symbol may be renamed: it is the user's own (not a builtin, a stdlib module or a
/// requirement flag) and declared somewhere.
fn renamable(analysis: &Analysis, symbol: &Symbol) -> bool {
    let declarations = analysis.index.declarations(symbol);
    match symbol {
        Symbol::Global(Kind::Builtin | Kind::Requirement | Kind::Module, _) => false,
        _ => !declarations.is_empty() && declarations.iter().all(|d| !analysis.files[d.file].embedded),
    }
}

/// The range a rename at `offset` would rewrite, if the name there can be renamed.
pub fn prepare_rename(analysis: &Analysis, file: usize, offset: usize) -> Option<PrepareRenameResponse> {
    let occurrence = analysis.index.at(file, offset)?;
    let symbol = occurrence.symbol.as_ref()?;
    if !renamable(analysis, symbol) {
        return None;
    }
    let source = &analysis.files[file];
    Some(PrepareRenameResponse::Range(source.lines.range(&source.text, occurrence.span)))
}

/// Why a rename cannot be made.
#[derive(Debug, PartialEq, Eq)]
pub enum RenameError {
    /// Nothing renamable is at the cursor.
    NotRenamable,
    /// The new name is not a name.
    InvalidName(String),
}

/// The edits that rename the symbol at `offset` to `new_name` everywhere it is written.
// As in `actions.rs`: `Uri`'s hash and equality are those of its unchanging text.
#[allow(clippy::mutable_key_type)]
pub fn rename(
    analysis: &Analysis,
    file: usize,
    offset: usize,
    new_name: &str,
) -> Result<WorkspaceEdit, RenameError> {
    let symbol =
        analysis.index.at(file, offset).and_then(|o| o.symbol.clone()).ok_or(RenameError::NotRenamable)?;
    if !renamable(analysis, &symbol) {
        return Err(RenameError::NotRenamable);
    }
    let written = match symbol {
        Symbol::Variable { .. } => format!("?{}", new_name.trim_start_matches('?')),
        Symbol::Global(..) => new_name.to_string(),
    };
    if !is_name(written.trim_start_matches('?')) {
        return Err(RenameError::InvalidName(new_name.to_string()));
    }
    let mut changes: HashMap<Uri, Vec<TextEdit>> = HashMap::new();
    for occurrence in analysis.index.references(&symbol) {
        if let Some(location) = location(analysis, occurrence.file, occurrence.span) {
            changes.entry(location.uri).or_default().push(TextEdit::new(location.range, written.clone()));
        }
    }
    Ok(WorkspaceEdit { changes: Some(changes), document_changes: None, change_annotations: None })
}

/// Whether `text` is a PDDL name: a letter, then letters, digits, `-` and `_`.
fn is_name(text: &str) -> bool {
    let mut characters = text.chars();
    characters.next().is_some_and(|c| c.is_ascii_alphabetic())
        && characters.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
}
