//! The tree builder: tokens from the cursor into the lossless tree, with an explicit stack of
//! open lists (so no input can overflow the call stack), lexical errors, the nesting limit and
//! the layout facts the formatter keeps (blank lines, trailing comments).

use super::cursor::{Cursor, Token, TokenKind};
use super::recovery::{ListStart, MissingParen};
use super::tree::{Item, ItemKind, Tree, MAX_NESTING};
use crate::diagnostic::{ParseError, ParseErrorKind, MAX_ERRORS};
use crate::span::Span;

/// Reads `src` into a tree, appending every lexical error to `errors`.
pub(crate) fn build(src: &str, errors: &mut Vec<ParseError>) -> Tree {
    let mut cursor = Cursor::new(src);
    let mut builder = Builder {
        errors: Capped { errors, dropped: false },
        top: Vec::new(),
        stack: Vec::new(),
        children: Vec::new(),
        layout: Layout { line: 1, at_file_start: true, ..Layout::default() },
        skip_depth: None,
        poisoned: false,
        recovery: MissingParen::default(),
    };
    while let Some(token) = cursor.next() {
        builder.token(token, &cursor, src.as_bytes());
        if let Some(depth) = builder.skip_depth.as_mut() {
            // Runs of parentheses (10 MB of `(`, say) are skipped without a token each.
            if cursor.skip_parentheses(depth) {
                builder.skip_depth = None;
            }
        }
        cursor.strings = builder.skip_depth.is_none();
    }
    builder.report_unclosed();
    Tree { items: builder.top }
}

/// Whether an atom is a number literal too large for a 64-bit float (`1e400`, or 400 digits),
/// which would silently become infinity. Only atoms that start like a number and are long or
/// have an exponent are parsed, so the scan stays one cheap pass.
fn overflows(atom: &[u8]) -> bool {
    let digits = atom.strip_prefix(b"-").unwrap_or(atom);
    let starts_like_a_number = digits.first().is_some_and(|b| b.is_ascii_digit() || *b == b'.');
    let could_overflow = digits.len() > 300 || digits.iter().any(|b| matches!(b, b'e' | b'E'));
    starts_like_a_number
        && could_overflow
        && std::str::from_utf8(atom).ok().and_then(|t| t.parse::<f64>().ok()).is_some_and(f64::is_infinite)
}

/// Where the scan is in the layout of the file.
#[derive(Default)]
struct Layout {
    /// Newlines seen since the last token, to tell trailing comments and blank lines.
    newlines: usize,
    /// Whether no token has been read yet (a blank line before the first is not kept).
    at_file_start: bool,
    /// The current line's number.
    line: usize,
    /// The current line's indentation so far.
    indent: usize,
    /// Whether a token was read on the current line.
    token_on_line: bool,
}

/// A list still being read.
struct OpenList {
    start: ListStart,
    blank_before: bool,
    /// Where its children begin in the builder's shared `children`.
    first_child: usize,
}

struct Builder<'e> {
    errors: Capped<'e>,
    top: Vec<Item>,
    stack: Vec<OpenList>,
    /// The children of every open list, innermost last: one buffer, so that a closed list's
    /// children are moved once into a vector of exactly their number.
    children: Vec<Item>,
    layout: Layout,
    /// Set while skipping the rest of a top-level form that nested too deep: the depth of
    /// parentheses still to close.
    skip_depth: Option<usize>,
    /// Set when the current top-level form holds an unterminated string, so it is left out.
    poisoned: bool,
    recovery: MissingParen,
}

impl Builder<'_> {
    #[inline]
    fn token(&mut self, token: Token, cursor: &Cursor<'_>, src: &[u8]) {
        if self.layout_or_nul(token) || self.skipped(token) {
            return;
        }
        let first_on_line = !self.layout.token_on_line;
        self.layout.token_on_line = true;
        if first_on_line && !matches!(token.kind, TokenKind::Close | TokenKind::Comment) {
            self.line_start(token, cursor);
        }
        let blank_before = self.layout.newlines >= 2 && !self.layout.at_file_start;
        let item = match token.kind {
            TokenKind::Open => return self.open(token, blank_before),
            TokenKind::Close => match self.close(token) {
                Some(item) => item,
                None => return,
            },
            TokenKind::Comment => {
                let trailing = self.layout.newlines == 0 && !self.layout.at_file_start;
                Item { kind: ItemKind::Comment { trailing }, span: span(token), blank_before }
            }
            TokenKind::Str { terminated } => {
                if !terminated {
                    self.errors.push(ParseError::new(ParseErrorKind::UnterminatedString, span(token)));
                    self.poisoned = true;
                }
                Item { kind: ItemKind::Str, span: span(token), blank_before }
            }
            _ => {
                if overflows(&src[token.start..token.end]) {
                    let found = String::from_utf8_lossy(&src[token.start..token.end]).into_owned();
                    self.errors
                        .push(ParseError::new(ParseErrorKind::NumberOutOfRange { found }, span(token)));
                }
                Item { kind: ItemKind::Atom, span: span(token), blank_before }
            }
        };
        self.layout.newlines = 0;
        self.layout.at_file_start = false;
        self.add(item);
    }

    /// Newlines and spaces move the layout; a NUL byte is an error wherever it is. True when
    /// `token` was one of them.
    #[inline]
    fn layout_or_nul(&mut self, token: Token) -> bool {
        match token.kind {
            TokenKind::Newline => {
                let layout = &mut self.layout;
                layout.newlines += 1;
                layout.line += 1;
                layout.indent = 0;
                layout.token_on_line = false;
            }
            TokenKind::Space => {
                if !self.layout.token_on_line {
                    self.layout.indent += token.end - token.start;
                }
            }
            TokenKind::Nul => self.errors.push(ParseError::new(ParseErrorKind::NulByte, span(token))),
            _ => return false,
        }
        true
    }

    /// While a form that nested too deep is skipped, only parentheses count, until it closes.
    /// True when `token` was skipped.
    #[inline]
    fn skipped(&mut self, token: Token) -> bool {
        let Some(depth) = self.skip_depth.as_mut() else { return false };
        match token.kind {
            TokenKind::Open => *depth += 1,
            TokenKind::Close => {
                *depth -= 1;
                if *depth == 0 {
                    self.skip_depth = None;
                }
            }
            _ => {}
        }
        true
    }

    /// The first token of a line: a clue to a missing `)`, or a `(define` that shows the form
    /// above lacks one. Then the form above is reported and the scan starts afresh, so the rest
    /// of the file is still checked.
    fn line_start(&mut self, token: Token, cursor: &Cursor<'_>) {
        let (line, indent) = (self.layout.line, self.layout.indent);
        self.recovery.line_start(self.stack.len(), self.innermost(), line, indent);
        if indent == 0 && token.kind == TokenKind::Open && !self.stack.is_empty() && cursor.define_follows() {
            self.report_unclosed();
            self.clear_stack();
        }
    }

    fn open(&mut self, token: Token, blank_before: bool) {
        if self.stack.len() >= MAX_NESTING {
            self.errors
                .push(ParseError::new(ParseErrorKind::NestingTooDeep { limit: MAX_NESTING }, span(token)));
            self.skip_depth = Some(self.stack.len() + 1);
            self.clear_stack();
            return;
        }
        let start = ListStart { open: token.start, line: self.layout.line, indent: self.layout.indent };
        self.stack.push(OpenList { start, blank_before, first_child: self.children.len() });
        self.layout.newlines = 0;
        self.layout.at_file_start = false;
    }

    /// The list a `)` closes, or `None` (and an error) when none is open.
    fn close(&mut self, token: Token) -> Option<Item> {
        let Some(list) = self.stack.pop() else {
            self.errors.push(ParseError::new(ParseErrorKind::UnexpectedCloseParen, span(token)));
            self.layout.newlines = 0;
            return None;
        };
        let children: Vec<Item> = self.children.drain(list.first_child..).collect();
        Some(Item {
            kind: ItemKind::List(children),
            span: Span::new(list.start.open, token.end),
            blank_before: list.blank_before,
        })
    }

    /// Adds a finished element to the innermost open list, or to the top level.
    fn add(&mut self, item: Item) {
        if !self.stack.is_empty() {
            self.children.push(item);
            return;
        }
        self.recovery.form_completed();
        if self.poisoned {
            self.poisoned = false;
        } else {
            self.top.push(item);
        }
    }

    fn innermost(&self) -> Option<ListStart> {
        self.stack.last().map(|list| list.start)
    }

    fn clear_stack(&mut self) {
        self.stack.clear();
        self.children.clear();
    }

    fn report_unclosed(&mut self) {
        if let Some(error) = self.recovery.unclosed(self.stack.len(), self.innermost()) {
            self.errors.push(error);
        }
    }
}

fn span(token: Token) -> Span {
    Span::new(token.start, token.end)
}

/// The error list with a cap: past [`MAX_ERRORS`] errors it notes that more were dropped, so
/// that 10 MB of `)` costs linear time and bounded memory.
struct Capped<'e> {
    errors: &'e mut Vec<ParseError>,
    dropped: bool,
}

impl Capped<'_> {
    fn push(&mut self, error: ParseError) {
        if self.errors.len() < MAX_ERRORS {
            self.errors.push(error);
        } else if !self.dropped {
            self.dropped = true;
            let span = error.span;
            self.errors.push(ParseError::new(ParseErrorKind::TooManyErrors { limit: MAX_ERRORS }, span));
        }
    }
}
