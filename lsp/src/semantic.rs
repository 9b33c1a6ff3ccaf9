//! Semantic tokens: every comment, string, number and keyword of the lossless tree, and every
//! name with the kind the index resolved it to, so an editor colours a predicate as a function
//! and an object as a constant whatever the grammar guessed.

use std::collections::HashMap;

use lsp_types::{
    SemanticToken, SemanticTokenModifier, SemanticTokenType, SemanticTokens, SemanticTokensLegend,
};

use atamp_lang::cst::{Item, ItemKind};
use atamp_lang::Span;

use crate::index::{Kind, Occurrence, Symbol};
use crate::workspace::Analysis;

/// The token types, in the order their indices refer to.
const TYPES: [SemanticTokenType; 13] = [
    SemanticTokenType::KEYWORD,
    SemanticTokenType::COMMENT,
    SemanticTokenType::STRING,
    SemanticTokenType::NUMBER,
    SemanticTokenType::OPERATOR,
    SemanticTokenType::TYPE,
    SemanticTokenType::FUNCTION,
    SemanticTokenType::PROPERTY,
    SemanticTokenType::METHOD,
    SemanticTokenType::VARIABLE,
    SemanticTokenType::ENUM_MEMBER,
    SemanticTokenType::MACRO,
    SemanticTokenType::NAMESPACE,
];

/// The legend the server announces.
pub fn legend() -> SemanticTokensLegend {
    SemanticTokensLegend {
        token_types: TYPES.to_vec(),
        token_modifiers: vec![SemanticTokenModifier::DECLARATION],
    }
}

/// Words that are the language's own rather than declared names, besides the grammar's
/// connectives (`and`, `forall`, `increase`, …).
const KEYWORDS: &[&str] = &[
    "define",
    "domain",
    "problem",
    "tasks",
    "features",
    "scene",
    "module",
    "either",
    "minimize",
    "maximize",
    "subset-of",
];

/// The tokens of file `file`.
pub fn tokens(analysis: &Analysis, file: usize) -> SemanticTokens {
    let source = &analysis.files[file];
    let names: HashMap<usize, &Occurrence> =
        analysis.index.occurrences.iter().filter(|o| o.file == file).map(|o| (o.span.start, o)).collect();
    let mut found: Vec<(Span, u32, u32)> = Vec::new();
    // An explicit stack, as everywhere the tree is walked: no input nests deep enough to
    // overflow it.
    let mut pending: Vec<&Item> = source.parsed.tree.items.iter().rev().collect();
    while let Some(item) = pending.pop() {
        match &item.kind {
            ItemKind::List(children) => pending.extend(children.iter().rev()),
            ItemKind::Comment { .. } => found.push((item.span, 1, 0)),
            ItemKind::Str => found.push((item.span, 2, 0)),
            ItemKind::Atom => {
                let word = &source.text[item.span.start..item.span.end];
                if let Some(token) = classify(word, names.get(&item.span.start).copied()) {
                    found.push((item.span, token.0, token.1));
                }
            }
        }
    }
    found.sort_by_key(|(span, _, _)| span.start);
    let mut data = Vec::with_capacity(found.len());
    let (mut line, mut character) = (0u32, 0u32);
    for (span, token_type, modifiers) in found {
        let start = source.lines.position(&source.text, span.start);
        let end = source.lines.position(&source.text, span.end);
        // Tokens never span lines (comments end at the newline, strings may not hold one); a
        // list's atoms are one line each.
        let length = if end.line == start.line { end.character - start.character } else { continue };
        let delta_line = start.line - line;
        let delta_start = if delta_line == 0 { start.character - character } else { start.character };
        data.push(SemanticToken {
            delta_line,
            delta_start,
            length,
            token_type,
            token_modifiers_bitset: modifiers,
        });
        line = start.line;
        character = start.character;
    }
    SemanticTokens { result_id: None, data }
}

/// The token type and modifiers of an atom.
fn classify(word: &str, occurrence: Option<&Occurrence>) -> Option<(u32, u32)> {
    if let Some(occurrence) = occurrence {
        let declaration = u32::from(occurrence.declaration);
        let token = match &occurrence.symbol {
            Some(Symbol::Variable { .. }) | None if word.starts_with('?') => 9,
            Some(Symbol::Global(kind, _)) => match kind {
                Kind::Type => 5,
                Kind::Predicate | Kind::Sampler => 6,
                Kind::Function => 7,
                Kind::Action | Kind::Task => 8,
                Kind::Variable => 9,
                Kind::Object | Kind::Region => 10,
                Kind::Builtin => 11,
                Kind::Domain | Kind::Definition | Kind::Module => 12,
                Kind::Requirement => 0,
            },
            _ => return None,
        };
        return Some((token, declaration));
    }
    let keyword =
        KEYWORDS.iter().chain(atamp_lang::grammar::CONNECTIVES).any(|k| k.eq_ignore_ascii_case(word));
    if word.starts_with(':') || keyword {
        Some((0, 0))
    } else if word.starts_with('?') {
        Some((9, 0))
    } else if word.parse::<f64>().is_ok() {
        Some((3, 0))
    } else if matches!(word, "-" | "=" | "<" | "<=" | ">" | ">=" | "+" | "*" | "/") {
        Some((4, 0))
    } else {
        None
    }
}
