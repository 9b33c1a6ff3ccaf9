//! The lossless s-expression tree: every atom, string, list and comment of a file with its span.
//!
//! Three parts build it in one linear pass: the cursor (`cursor.rs`) turns bytes into tokens, the
//! builder (`build.rs`) turns tokens into lists with an explicit stack, so that no input — 10 MB
//! of `(`, say — can overflow the call stack or take more than linear time, and the missing-`)`
//! recovery (`recovery.rs`) watches the indentation for where a `)` went missing. The parser uses
//! the tree to find the top-level forms and the sections inside each `define` (where it recovers
//! from errors), and the formatter prints it back, comments and blank lines included.

mod build;
mod cursor;
mod recovery;
mod tree;

pub use tree::{Item, ItemKind, Tree, MAX_NESTING};

use crate::diagnostic::ParseError;
use crate::span::Span;

/// Reads `src` into a tree, appending every lexical error (stray or missing parentheses, NUL
/// bytes, unterminated strings, nesting past [`MAX_NESTING`]) to `errors`. A top-level form
/// with such an error is left out of the tree, since nothing reliable can be said about it.
pub fn scan(src: &str, errors: &mut Vec<ParseError>) -> Tree {
    build::build(src, errors)
}

/// The top-level form at `span` read again, with the spans it had: for a caller that freed parts
/// of the tree and needs them back. A form the scan accepted holds no lexical error, so reading
/// its text alone gives the same lists. `None` when `span` is not one form.
pub(crate) fn rescan_form(src: &str, span: Span) -> Option<Item> {
    let text = src.get(span.start..span.end)?;
    let mut errors = Vec::new();
    let mut items = build::build(text, &mut errors).items;
    let mut form = items.pop().filter(|_| items.is_empty())?;
    // An explicit stack rather than recursion, as everywhere the tree is walked.
    let mut pending = vec![&mut form];
    while let Some(item) = pending.pop() {
        item.span = Span::new(item.span.start + span.start, item.span.end + span.start);
        if let ItemKind::List(children) = &mut item.kind {
            pending.extend(children.iter_mut());
        }
    }
    Some(form)
}
