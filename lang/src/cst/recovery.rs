//! Where a missing `)` most likely is. A form left open at the end of the file (or where the next
//! `(define` begins) is reported at the first list after whose line the indentation fell back as
//! if it were closed, rather than at the innermost open list, which is often far away.

use crate::diagnostic::{ParseError, ParseErrorKind};
use crate::span::Span;

/// Where an open list began: its `(`, and the number and indentation of its line.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ListStart {
    /// Offset of the `(`.
    pub open: usize,
    /// The line it is on (1-based).
    pub line: usize,
    /// The indentation of that line, in bytes.
    pub indent: usize,
}

/// The suspect of the current top-level form: the first `(` after which a line was indented no
/// deeper than the line it opened on.
#[derive(Default)]
pub(crate) struct MissingParen {
    suspect: Option<usize>,
}

impl MissingParen {
    /// Notes the first token of a line (not a `)` or a comment), at `line` with `indent`, while
    /// `depth` lists are open and `innermost` is the innermost of them.
    pub fn line_start(&mut self, depth: usize, innermost: Option<ListStart>, line: usize, indent: usize) {
        if let Some(innermost) = innermost {
            if depth >= 2 && innermost.line < line && indent <= innermost.indent {
                self.suspect.get_or_insert(innermost.open);
            }
        }
    }

    /// Forgets the suspect: a top-level element was completed.
    pub fn form_completed(&mut self) {
        self.suspect = None;
    }

    /// The error for `depth` lists left open, the innermost at `innermost`: at the suspect when
    /// the indentation gave one away. The suspect is used up.
    pub fn unclosed(&mut self, depth: usize, innermost: Option<ListStart>) -> Option<ParseError> {
        let innermost = innermost?;
        let suspect = self.suspect.take();
        let at = suspect.unwrap_or(innermost.open);
        Some(ParseError::new(
            ParseErrorKind::UnclosedParen { depth, by_indentation: suspect.is_some() },
            Span::new(at, at + 1),
        ))
    }
}
