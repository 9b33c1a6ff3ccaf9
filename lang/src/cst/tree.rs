//! The tree's types: elements (atoms, strings, lists, comments) with their spans and layout.

use crate::span::Span;

/// Lists may nest at most this deep. Real PDDL rarely passes 20 levels; the limit keeps the
/// recursive-descent parser well inside its stack on every thread.
pub const MAX_NESTING: usize = 128;

/// One element of a list, or of the file's top level.
#[derive(Clone, Debug)]
pub struct Item {
    /// What the element is.
    pub kind: ItemKind,
    /// Where it is, parentheses and quotes included.
    pub span: Span,
    /// Whether at least one blank line separates it from the token before it.
    pub blank_before: bool,
}

/// The kinds of element.
#[derive(Clone, Debug)]
pub enum ItemKind {
    /// A bare token: a name, a variable, a number, a keyword.
    Atom,
    /// A double-quoted string literal.
    Str,
    /// A parenthesised list of elements.
    List(Vec<Item>),
    /// A `;` comment up to the end of its line; `trailing` when it shares its line with the
    /// token before it.
    Comment {
        /// Whether the comment follows another token on the same line.
        trailing: bool,
    },
}

impl Item {
    /// The element's children, when it is a list.
    pub fn children(&self) -> Option<&[Item]> {
        match &self.kind {
            ItemKind::List(children) => Some(children),
            _ => None,
        }
    }

    /// Whether the element is a comment.
    pub fn is_comment(&self) -> bool {
        matches!(self.kind, ItemKind::Comment { .. })
    }
}

/// The whole file: its top-level elements.
#[derive(Clone, Debug, Default)]
pub struct Tree {
    /// Top-level elements in source order.
    pub items: Vec<Item>,
}
