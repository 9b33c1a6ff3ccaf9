//! Signature help inside a call: the signature of the predicate, function, action, task or
//! builtin at the head of the list around the cursor, with the parameter being written.

use lsp_types::{
    Documentation, MarkupContent, MarkupKind, ParameterInformation, ParameterLabel, SignatureHelp,
    SignatureInformation,
};

use crate::context;
use crate::index::Kind;
use crate::workspace::Analysis;

/// The signature help at byte `offset` of file `file`.
pub fn help(analysis: &Analysis, file: usize, offset: usize) -> Option<SignatureHelp> {
    let source = &analysis.files[file];
    let cursor = context::at(&source.text, offset);
    if cursor.in_literal {
        return None;
    }
    // The innermost list with a declared head: `(reached |` or `(std/near-pose ?o |`.
    let (frame, declaration) = cursor.frames.iter().rev().find_map(|frame| {
        let head = frame.head.as_deref()?.to_ascii_lowercase();
        if frame.before == 0 {
            return None;
        }
        let declaration = [Kind::Predicate, Kind::Function, Kind::Builtin, Kind::Action, Kind::Task]
            .into_iter()
            .find_map(|kind| analysis.index.globals.get(&(kind, head.clone())))?
            .first()?;
        Some((frame, declaration))
    })?;
    let label = declaration.signature.clone();
    let parameters = parameter_labels(&label);
    let active = (frame.before - 1).min(parameters.len().saturating_sub(1)) as u32;
    let documentation = crate::hover::documentation(declaration)
        .map(|value| Documentation::MarkupContent(MarkupContent { kind: MarkupKind::Markdown, value }));
    Some(SignatureHelp {
        signatures: vec![SignatureInformation {
            label,
            documentation,
            parameters: Some(parameters),
            active_parameter: Some(active),
        }],
        active_signature: Some(0),
        active_parameter: Some(active),
    })
}

/// The `?x - type` parts of a signature, as offsets into it (in UTF-16 units, which the
/// protocol uses for these whatever the position encoding; signatures are ASCII in practice).
fn parameter_labels(signature: &str) -> Vec<ParameterInformation> {
    let mut labels = Vec::new();
    let mut search = 0;
    while let Some(found) = signature[search..].find('?') {
        let start = search + found;
        let rest = &signature[start..];
        // A parameter runs to the next `?` or the closing `)`; a shared type (`?a ?b - t`) is
        // shown with the last of the group only, as written.
        let length = rest[1..].find(['?', ')']).map_or(rest.len(), |n| n + 1);
        let text = rest[..length].trim_end();
        let begin = signature[..start].encode_utf16().count() as u32;
        let end = begin + text.encode_utf16().count() as u32;
        labels.push(ParameterInformation {
            label: ParameterLabel::LabelOffsets([begin, end]),
            documentation: None,
        });
        search = start + length.max(1);
    }
    labels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_the_variables_of_the_signature() {
        let labels = parameter_labels("(near-pose ?o - object ?radius - real)");
        let offsets: Vec<[u32; 2]> = labels
            .iter()
            .filter_map(|p| match p.label {
                ParameterLabel::LabelOffsets(o) => Some(o),
                ParameterLabel::Simple(_) => None,
            })
            .collect();
        assert_eq!(offsets, [[11, 22], [23, 37]]);
    }
}
