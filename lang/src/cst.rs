//! The lossless s-expression tree: every atom, string, list and comment of a file with its span.
//!
//! A single linear pass with an explicit stack builds it, so that no input — 10 MB of `(`, say —
//! can overflow the call stack or take more than linear time. The parser uses it to find the
//! top-level forms and the sections inside each `define` (where it recovers from errors), and the
//! formatter prints it back, comments and blank lines included.

use crate::diagnostic::{ParseError, ParseErrorKind};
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

/// A list still being read: where it opened and what it holds so far.
struct OpenList {
    open: usize,
    blank_before: bool,
    children: Vec<Item>,
    /// Line number and indentation of the line the list opened on.
    line: usize,
    line_indent: usize,
}

/// Reads `src` into a tree, appending every lexical error (stray or missing parentheses, NUL
/// bytes, unterminated strings, nesting past [`MAX_NESTING`]) to `errors`. A top-level form
/// with such an error is left out of the tree, since nothing reliable can be said about it.
pub fn scan(src: &str, errors: &mut Vec<ParseError>) -> Tree {
    let mut errors = Capped { errors, dropped: false };
    let errors = &mut errors;
    let bytes = src.as_bytes();
    let mut top: Vec<Item> = Vec::new();
    let mut stack: Vec<OpenList> = Vec::new();
    // Newlines seen since the last token, to tell trailing comments and blank lines.
    let mut newlines = 0usize;
    let mut at_file_start = true;
    // Set while skipping the rest of a top-level form that nested too deep or held a bad token.
    let mut skip_depth: Option<usize> = None;
    let mut poisoned = false;
    // Where the current line is: its number, indentation, and whether a token was seen on it.
    let mut line = 1usize;
    let mut line_indent = 0usize;
    let mut token_on_line = false;
    // The first `(` of the current top-level form after which the lines are indented as if it
    // were closed: the likeliest place of a missing `)`, should the form end unclosed.
    let mut suspect: Option<usize> = None;
    let mut i = 0usize;

    while i < bytes.len() {
        let b = bytes[i];
        match b {
            b'\n' => {
                newlines += 1;
                line += 1;
                line_indent = 0;
                token_on_line = false;
                i += 1;
                continue;
            }
            b' ' | b'\t' | b'\r' | 0x0C => {
                if !token_on_line {
                    line_indent += 1;
                }
                i += 1;
                continue;
            }
            0 => {
                errors.push(ParseError::new(ParseErrorKind::NulByte, Span::new(i, i + 1)));
                i += 1;
                continue;
            }
            _ => {}
        }

        if let Some(depth) = skip_depth.as_mut() {
            // Count parentheses only, ignoring strings and comments' contents, until the
            // offending top-level form closes.
            match b {
                b'(' => *depth += 1,
                b')' => {
                    *depth -= 1;
                    if *depth == 0 {
                        skip_depth = None;
                    }
                }
                b';' => {
                    while i < bytes.len() && bytes[i] != b'\n' {
                        i += 1;
                    }
                    continue;
                }
                _ => {}
            }
            i += 1;
            continue;
        }

        let first_on_line = !token_on_line;
        token_on_line = true;
        if first_on_line && b != b')' && b != b';' {
            if let Some(innermost) = stack.last() {
                if stack.len() >= 2 && innermost.line < line && line_indent <= innermost.line_indent {
                    suspect.get_or_insert(innermost.open);
                }
            }
            // A `(define` at the start of a line inside an open form: the form above lacks a
            // `)`. Report it and start afresh, so the rest of the file is still checked.
            if line_indent == 0 && b == b'(' && !stack.is_empty() && starts_define(&bytes[i + 1..]) {
                report_unclosed(&stack, suspect.take(), errors);
                stack.clear();
            }
        }
        let blank_before = newlines >= 2 && !at_file_start;
        let start = i;
        let item = match b {
            b'(' => {
                if stack.len() >= MAX_NESTING {
                    errors.push(ParseError::new(
                        ParseErrorKind::NestingTooDeep { limit: MAX_NESTING },
                        Span::new(i, i + 1),
                    ));
                    skip_depth = Some(stack.len() + 1);
                    stack.clear();
                    i += 1;
                    continue;
                }
                stack.push(OpenList { open: i, blank_before, children: Vec::new(), line, line_indent });
                i += 1;
                newlines = 0;
                at_file_start = false;
                continue;
            }
            b')' => {
                i += 1;
                match stack.pop() {
                    Some(list) => Item {
                        kind: ItemKind::List(list.children),
                        span: Span::new(list.open, i),
                        blank_before: list.blank_before,
                    },
                    None => {
                        errors
                            .push(ParseError::new(ParseErrorKind::UnexpectedCloseParen, Span::new(start, i)));
                        newlines = 0;
                        continue;
                    }
                }
            }
            b';' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                let trailing = newlines == 0 && !at_file_start;
                Item { kind: ItemKind::Comment { trailing }, span: Span::new(start, i), blank_before }
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += 1;
                }
                if i < bytes.len() && bytes[i] == b'"' {
                    i += 1;
                    Item { kind: ItemKind::Str, span: Span::new(start, i), blank_before }
                } else {
                    errors.push(ParseError::new(ParseErrorKind::UnterminatedString, Span::new(start, i)));
                    poisoned = true;
                    Item { kind: ItemKind::Str, span: Span::new(start, i), blank_before }
                }
            }
            _ => {
                while i < bytes.len() && !is_delimiter(bytes[i]) {
                    i += 1;
                }
                Item { kind: ItemKind::Atom, span: Span::new(start, i), blank_before }
            }
        };
        newlines = 0;
        at_file_start = false;
        match stack.last_mut() {
            Some(list) => list.children.push(item),
            None => {
                suspect = None;
                if poisoned {
                    poisoned = false;
                } else {
                    top.push(item);
                }
            }
        }
    }

    report_unclosed(&stack, suspect, errors);
    Tree { items: top }
}

/// The error list with a cap: past [`crate::diagnostic::MAX_ERRORS`] errors it notes that more
/// were dropped, so that 10 MB of `)` costs linear time and bounded memory.
struct Capped<'e> {
    errors: &'e mut Vec<ParseError>,
    dropped: bool,
}

impl Capped<'_> {
    fn push(&mut self, error: ParseError) {
        if self.errors.len() < crate::diagnostic::MAX_ERRORS {
            self.errors.push(error);
        } else if !self.dropped {
            self.dropped = true;
            let span = error.span;
            self.errors.push(ParseError::new(
                ParseErrorKind::TooManyErrors { limit: crate::diagnostic::MAX_ERRORS },
                span,
            ));
        }
    }
}

/// Reports the lists left open in `stack`, pointing at `suspect` when the indentation gave one
/// away, else at the innermost open list.
fn report_unclosed(stack: &[OpenList], suspect: Option<usize>, errors: &mut Capped<'_>) {
    let Some(innermost) = stack.last() else { return };
    let at = suspect.unwrap_or(innermost.open);
    errors.push(ParseError::new(
        ParseErrorKind::UnclosedParen { depth: stack.len(), by_indentation: suspect.is_some() },
        Span::new(at, at + 1),
    ));
}

/// Whether `rest` starts with `define` as a whole word (after optional spaces).
fn starts_define(rest: &[u8]) -> bool {
    let trimmed: &[u8] = {
        let skip = rest.iter().take_while(|b| matches!(b, b' ' | b'\t')).count();
        &rest[skip..]
    };
    trimmed.len() >= 6
        && trimmed[..6].eq_ignore_ascii_case(b"define")
        && trimmed.get(6).is_none_or(|b| is_delimiter(*b))
}

/// Bytes that end an atom.
fn is_delimiter(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n' | 0x0C | 0 | b'(' | b')' | b';' | b'"')
}
