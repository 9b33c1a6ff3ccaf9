//! PDDL's case-insensitive names: the one function that folds case, and the folded key that every
//! [`Name`](crate::ast::Name) and [`Variable`](crate::ast::Variable) computes once, when lowering
//! builds it, so that the compiler (and later a language server) compares names by key instead
//! of lower-casing text at each use.

use std::borrow::Cow;

/// `text` with its ASCII letters in lower case: two names are the same name exactly when their
/// folded texts are equal, as PDDL compares them. Borrows `text` when it holds no upper-case
/// letter, which is nearly every name of real files, so folding them costs no allocation.
///
/// This is the only place in `atamp-lang` and `atamp-compiler` that lower-cases text; a test in
/// `compiler/tests/folding.rs` holds both crates to that.
pub fn fold(text: &str) -> Cow<'_, str> {
    if text.bytes().any(|byte| byte.is_ascii_uppercase()) {
        Cow::Owned(text.to_ascii_lowercase())
    } else {
        Cow::Borrowed(text)
    }
}

/// The folded form of a name's text, kept beside the text itself.
///
/// It is a plain folded string, not an interned id: an interner would have to live somewhere
/// (a global one is shared mutable state whose ids depend on parse order across threads; one
/// per parse makes names of different files incomparable), and an id would make the tree depend
/// on it to be read. A string needs neither and keeps the tree `Send`, `Clone` and comparable.
///
/// It is stored only where it differs from the text, behind a thin pointer: a name already in
/// lower case (nearly all, in PDDL) costs one null word and no allocation, which keeps the
/// syntax tree of a large domain within a few percent of its size without keys.
// `Box<String>` rather than `Box<str>` because its pointer is thin (one word, not two).
#[allow(clippy::box_collection)]
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Folded(Option<Box<String>>);

impl Folded {
    /// The folded form of `text`.
    pub(crate) fn of(text: &str) -> Folded {
        match fold(text) {
            Cow::Borrowed(_) => Folded(None),
            Cow::Owned(folded) => Folded(Some(Box::new(folded))),
        }
    }

    /// The key of the name whose text is `text`, the text this was made `of`.
    pub(crate) fn key<'a>(&'a self, text: &'a str) -> &'a str {
        self.0.as_deref().map_or(text, String::as_str)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fold_lowers_ascii_letters_and_borrows_lower_case_text() {
        assert_eq!(fold("Move-TO"), "move-to");
        assert!(matches!(fold("move-to"), Cow::Borrowed("move-to")));
        assert_eq!(fold("Ünïcode-X"), "Ünïcode-x");
    }

    #[test]
    fn the_key_is_the_folded_text_stored_only_when_it_differs() {
        assert_eq!(Folded::of("MOVE").key("MOVE"), "move");
        assert_eq!(Folded::of("move"), Folded(None));
        assert_eq!(Folded::of("move").key("move"), "move");
    }
}
