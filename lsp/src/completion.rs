//! Completion by context, read from the text around the cursor (see `context.rs`): section
//! keywords inside a `define`, a form's keys inside it, requirement flags, types after `-`,
//! variables after `?`, stdlib builtins after `std/`, predicates and functions (with their
//! signatures) at the head of a condition or effect, and objects of the parameter's type as
//! arguments.

use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionTextEdit, Documentation, MarkupContent, MarkupKind,
    TextEdit,
};

use atamp_lang::{DefinitionKind, Span};

use crate::context::{self, Cursor};
use crate::index::{Declaration, Kind};
use crate::workspace::Analysis;

/// The keys each form takes after its head, for forms whose keys are not sections.
const FORM_KEYS: &[(&str, &[&str])] = &[
    (":action", &[":parameters", ":precondition", ":effect", ":sample", ":motion", ":cost"]),
    (":sampler", &[":inputs", ":outputs", ":draw", ":certifies"]),
    (":task", &[":goal", ":weight"]),
    (":place", &[":state", ":draw", ":certifies", ":attempts"]),
    (":nodes", &[":include"]),
    (":builtin", &[":width", ":options", ":doc"]),
];

/// Heads of lists in conditions and effects that are not declared names, besides the grammar's
/// connectives (`and`, `forall`, `increase`, …).
const COMPARISONS: &[&str] = &["=", "<", "<=", ">", ">=", "either"];

/// atamp's value types, offered after `-` beside the declared types.
const VALUE_TYPES: &[&str] = &["number", "pose2", "pose3", "conf", "real", "region"];

/// The completions at byte `offset` of file `file`.
pub fn complete(analysis: &Analysis, file: usize, offset: usize) -> Vec<CompletionItem> {
    let source = &analysis.files[file];
    let cursor = context::at(&source.text, offset);
    if cursor.in_literal {
        return Vec::new();
    }
    let range = source.lines.range(&source.text, Span::new(cursor.prefix_start, offset));
    let mut items = candidates(analysis, source.text.as_str(), &cursor);
    items.retain(|item| item.label.to_ascii_lowercase().starts_with(&cursor.prefix.to_ascii_lowercase()));
    items.sort_by(|a, b| a.label.cmp(&b.label));
    items.dedup_by(|a, b| a.label == b.label);
    for item in &mut items {
        item.text_edit = Some(CompletionTextEdit::Edit(TextEdit::new(range, item.label.clone())));
    }
    items
}

fn candidates(analysis: &Analysis, text: &str, cursor: &Cursor) -> Vec<CompletionItem> {
    let Some(frame) = cursor.innermost() else { return Vec::new() };
    let head = frame.head.as_deref().map(str::to_ascii_lowercase);
    let at_head = frame.before == 0;
    if cursor.prefix.starts_with('?') {
        return variables(text, cursor);
    }
    if head.as_deref() == Some(":requirements") && !at_head {
        return atamp_lang::KNOWN_REQUIREMENTS
            .iter()
            .map(|flag| {
                item(
                    flag,
                    CompletionItemKind::KEYWORD,
                    crate::requirements::meaning(flag).map(str::to_string),
                    None,
                )
            })
            .collect();
    }
    if frame.previous.as_deref() == Some("-") && !at_head {
        let mut items: Vec<CompletionItem> = analysis.index.of_kind(Kind::Type).map(declared).collect();
        items.push(item("object", CompletionItemKind::CLASS, Some("The root of every type".into()), None));
        items.extend(
            VALUE_TYPES
                .iter()
                .map(|t| item(t, CompletionItemKind::CLASS, Some("atamp value type".into()), None)),
        );
        return items;
    }
    if cursor.prefix.starts_with(':') || (at_head && cursor.frames.len() == 2) {
        if at_head && cursor.frames.len() == 2 {
            let kind = definition_kind(text, cursor.frames[0].open).unwrap_or(DefinitionKind::Domain);
            return kind
                .sections()
                .iter()
                .map(|s| {
                    item(
                        s,
                        CompletionItemKind::KEYWORD,
                        atamp_lang::shapes::shape_of(s).map(str::to_string),
                        None,
                    )
                })
                .collect();
        }
        let keys = head
            .as_deref()
            .and_then(|h| FORM_KEYS.iter().find(|(form, _)| *form == h))
            .map(|(_, keys)| *keys);
        return keys
            .unwrap_or_default()
            .iter()
            .map(|k| item(k, CompletionItemKind::KEYWORD, None, None))
            .collect();
    }
    if cursor.prefix.starts_with("std/") || (at_head && cursor.prefix.starts_with("st")) {
        return analysis.index.of_kind(Kind::Builtin).map(declared).collect();
    }
    if at_head {
        let mut items: Vec<CompletionItem> = [Kind::Predicate, Kind::Function]
            .into_iter()
            .flat_map(|kind| analysis.index.of_kind(kind))
            .filter(|d| !analysis.files[d.file].embedded)
            .map(declared)
            .collect();
        let operators = atamp_lang::grammar::CONNECTIVES.iter().chain(COMPARISONS);
        items.extend(operators.map(|op| {
            item(op, CompletionItemKind::KEYWORD, atamp_lang::shapes::shape_of(op).map(str::to_string), None)
        }));
        items.extend(analysis.index.of_kind(Kind::Builtin).map(declared));
        return items;
    }
    // An argument: objects (of the parameter's type, where the head's signature says it) and the
    // variables in scope.
    let wanted = head.as_deref().and_then(|h| parameter_type(analysis, h, frame.before - 1));
    let mut items: Vec<CompletionItem> = analysis
        .index
        .of_kind(Kind::Object)
        .filter(|d| !analysis.files[d.file].embedded)
        .filter(|d| match &wanted {
            Some(type_) => d.types.iter().any(|t| analysis.index.is_subtype(t, type_)),
            None => true,
        })
        .map(declared)
        .collect();
    items.extend(variables(text, cursor));
    items
}

/// The folded type of parameter `position` of the predicate, function, action, task or builtin
/// `head`.
fn parameter_type(analysis: &Analysis, head: &str, position: usize) -> Option<String> {
    [Kind::Predicate, Kind::Function, Kind::Action, Kind::Task, Kind::Builtin]
        .into_iter()
        .find_map(|kind| analysis.index.globals.get(&(kind, head.to_string())))
        .and_then(|declarations| declarations.first())
        .and_then(|d| d.parameter_types.get(position).cloned().flatten())
        .filter(|type_| {
            analysis.index.globals.contains_key(&(Kind::Type, type_.clone())) || type_ == "object"
        })
}

/// The variables written in the top-level section around the cursor (its parameters and the
/// variables its quantifiers bind).
fn variables(text: &str, cursor: &Cursor) -> Vec<CompletionItem> {
    let Some(section) = cursor.frames.get(1).or(cursor.frames.first()) else { return Vec::new() };
    let end = form_end(text, section.open);
    let mut seen = Vec::new();
    let body = &text[section.open..end];
    for (index, _) in body.match_indices('?') {
        let start = section.open + index;
        if start == cursor.prefix_start {
            continue;
        }
        let word: String =
            text[start..].chars().take_while(|c| !c.is_whitespace() && !"();\"".contains(*c)).collect();
        if word.len() > 1 && !seen.contains(&word) {
            seen.push(word);
        }
    }
    seen.into_iter().map(|v| item(&v, CompletionItemKind::VARIABLE, None, None)).collect()
}

/// Where the list opened at `open` closes (its end if it never does).
fn form_end(text: &str, open: usize) -> usize {
    let mut depth = 0usize;
    for (index, byte) in text.bytes().enumerate().skip(open) {
        match byte {
            b'(' => depth += 1,
            b')' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    return index + 1;
                }
            }
            _ => {}
        }
    }
    text.len()
}

/// The kind of the `(define (KIND NAME) …)` opened at `open`.
fn definition_kind(text: &str, open: usize) -> Option<DefinitionKind> {
    let after = text.get(open..)?.trim_start_matches('(').trim_start();
    let after = after.strip_prefix("define")?.trim_start().strip_prefix('(')?.trim_start();
    let keyword: String = after.chars().take_while(|c| c.is_alphanumeric()).collect();
    DefinitionKind::from_keyword(&keyword)
}

fn declared(declaration: &Declaration) -> CompletionItem {
    let kind = match declaration.kind {
        Kind::Type => CompletionItemKind::CLASS,
        Kind::Predicate | Kind::Sampler | Kind::Builtin => CompletionItemKind::FUNCTION,
        Kind::Function => CompletionItemKind::FIELD,
        Kind::Action | Kind::Task => CompletionItemKind::METHOD,
        Kind::Object => CompletionItemKind::CONSTANT,
        Kind::Region => CompletionItemKind::VALUE,
        Kind::Variable => CompletionItemKind::VARIABLE,
        Kind::Domain | Kind::Definition | Kind::Module => CompletionItemKind::MODULE,
        Kind::Requirement => CompletionItemKind::KEYWORD,
    };
    let documentation = crate::hover::documentation(declaration);
    item(&declaration.name, kind, Some(declaration.signature.clone()), documentation)
}

fn item(
    label: &str,
    kind: CompletionItemKind,
    detail: Option<String>,
    documentation: Option<String>,
) -> CompletionItem {
    CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail,
        documentation: documentation
            .map(|value| Documentation::MarkupContent(MarkupContent { kind: MarkupKind::Markdown, value })),
        ..CompletionItem::default()
    }
}
