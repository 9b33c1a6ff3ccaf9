//! Hovers: a name's signature as `.atamp` text, what it is and where it is declared; a builtin's
//! documentation from its `:doc` in the stdlib; a requirement flag's meaning.

use lsp_types::{Hover, HoverContents, MarkupContent, MarkupKind};

use crate::index::{Declaration, Kind, Symbol};
use crate::workspace::Analysis;

/// The hover at byte `offset` of file `file`.
pub fn hover(analysis: &Analysis, file: usize, offset: usize) -> Option<Hover> {
    let occurrence = analysis.index.at(file, offset)?;
    let symbol = occurrence.symbol.as_ref()?;
    let source = &analysis.files[file];
    let range = Some(source.lines.range(&source.text, occurrence.span));
    let markdown = match symbol {
        Symbol::Global(Kind::Requirement, flag) => {
            let meaning =
                crate::requirements::meaning(flag).unwrap_or("A requirement flag atamp does not know.");
            format!("```atamp\n{flag}\n```\nrequirement: {meaning}")
        }
        _ => {
            let declarations = analysis.index.declarations(symbol);
            let first = declarations.first()?;
            describe(analysis, first, declarations.len())
        }
    };
    Some(Hover {
        contents: HoverContents::Markup(MarkupContent { kind: MarkupKind::Markdown, value: markdown }),
        range,
    })
}

/// A declaration in markdown: its signature, its kind and place, and its documentation.
pub fn describe(analysis: &Analysis, declaration: &Declaration, count: usize) -> String {
    let mut text = format!("```atamp\n{}\n```\n{}", declaration.signature, declaration.kind.word());
    let file = &analysis.files[declaration.file];
    if file.embedded {
        let module = crate::stdlib::module_at(&file.path).unwrap_or("the stdlib");
        text.push_str(&format!(" of `{module}`"));
    } else {
        let position = file.lines.position(&file.text, declaration.span.start);
        let name = file.path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        text.push_str(&format!(", declared in `{name}` at line {}", position.line + 1));
    }
    if count > 1 {
        text.push_str(&format!(" (and {} more declarations)", count - 1));
    }
    if let Some(doc) = documentation(declaration) {
        text.push_str("\n\n");
        text.push_str(&doc);
    }
    text
}

/// A builtin's `:doc` line, from the module that declares it (the docs live there and only
/// there: the stdlib's in `stdlib/std/*.atamp`).
pub fn documentation(declaration: &Declaration) -> Option<String> {
    declaration.documentation.clone().filter(|doc| !doc.is_empty())
}
