//! The error of a bad search string: a stable code, the span in the string, a message and a
//! help line. A leaf module, so that descriptors and the binder can both return it.

use std::ops::Range;

/// What is wrong with a search string.
#[derive(Clone, Debug, PartialEq)]
pub struct SpecError {
    /// A stable code, `atamp::search::*`.
    pub code: &'static str,
    /// What is wrong.
    pub message: String,
    /// Where, in bytes of the string.
    pub span: Range<usize>,
    /// How to fix it.
    pub help: String,
}

impl SpecError {
    pub(crate) fn new(code: &'static str, message: &str, span: Range<usize>, help: &str) -> SpecError {
        SpecError { code, message: message.to_string(), span, help: help.to_string() }
    }
}
