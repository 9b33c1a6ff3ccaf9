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

/// Reads `src` into a tree, appending every lexical error (stray or missing parentheses, NUL
/// bytes, unterminated strings, nesting past [`MAX_NESTING`]) to `errors`. A top-level form
/// with such an error is left out of the tree, since nothing reliable can be said about it.
pub fn scan(src: &str, errors: &mut Vec<ParseError>) -> Tree {
    build::build(src, errors)
}
