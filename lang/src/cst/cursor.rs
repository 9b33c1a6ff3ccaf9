//! The cursor: the bytes of a file as tokens (parentheses, atoms, strings, comments and the
//! spaces and newlines between them), with no knowledge of nesting or of errors.
//!
//! Each token is found by one tight loop over its bytes, so the scan costs one pass over the file
//! whatever the tree builder does with the tokens.

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TokenKind {
    /// One `\n`.
    Newline,
    /// A run of spaces, tabs, carriage returns and form feeds.
    Space,
    /// One NUL byte, which no token may hold.
    Nul,
    /// `(`
    Open,
    /// `)`
    Close,
    /// `;` up to the end of its line (the `\n` is not part of it).
    Comment,
    /// A double-quoted string; `terminated` is false when a newline or the end of the file came
    /// before the closing quote.
    Str {
        /// Whether the closing quote was found.
        terminated: bool,
    },
    /// A `"` read as a plain byte, while strings are not being recognised.
    Quote,
    /// A run of bytes up to the next delimiter: a name, a variable, a number, a keyword.
    Atom,
}

/// One token: its kind and its byte range.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Token {
    /// What it is.
    pub kind: TokenKind,
    /// Offset of its first byte.
    pub start: usize,
    /// Offset just past its last byte.
    pub end: usize,
}

/// The position in a file's bytes, yielding one token at a time.
pub(crate) struct Cursor<'s> {
    bytes: &'s [u8],
    at: usize,
    /// Whether `"` opens a string. The builder turns this off while it skips a broken form,
    /// where only parentheses and comments count.
    pub strings: bool,
}

impl<'s> Cursor<'s> {
    /// A cursor at the start of `src`.
    pub fn new(src: &'s str) -> Cursor<'s> {
        Cursor { bytes: src.as_bytes(), at: 0, strings: true }
    }

    /// Advances past the bytes that `keep` accepts.
    fn run_while(&mut self, keep: impl Fn(u8) -> bool) {
        let rest = &self.bytes[self.at..];
        self.at += rest.iter().position(|&b| !keep(b)).unwrap_or(rest.len());
    }

    /// Steps over the parentheses that follow, counting `depth` up at each `(` and down at each
    /// `)`, until another byte or until `depth` reaches zero; returns whether it did.
    pub fn skip_parentheses(&mut self, depth: &mut usize) -> bool {
        while let Some(&byte) = self.bytes.get(self.at) {
            match byte {
                b'(' => *depth += 1,
                b')' => {
                    *depth -= 1;
                    if *depth == 0 {
                        self.at += 1;
                        return true;
                    }
                }
                _ => return false,
            }
            self.at += 1;
        }
        false
    }

    /// Whether the bytes after the current position start with the word `define` (after
    /// optional spaces and tabs), as a whole word.
    pub fn define_follows(&self) -> bool {
        starts_define(self.bytes.get(self.at..).unwrap_or_default())
    }
}

impl Iterator for Cursor<'_> {
    type Item = Token;

    #[inline]
    fn next(&mut self) -> Option<Token> {
        let start = self.at;
        let first = *self.bytes.get(start)?;
        self.at += 1;
        let kind = match first {
            b'\n' => TokenKind::Newline,
            b' ' | b'\t' | b'\r' | 0x0C => {
                self.run_while(|b| matches!(b, b' ' | b'\t' | b'\r' | 0x0C));
                TokenKind::Space
            }
            0 => TokenKind::Nul,
            b'(' => TokenKind::Open,
            b')' => TokenKind::Close,
            b';' => {
                self.run_while(|b| b != b'\n');
                TokenKind::Comment
            }
            b'"' if self.strings => {
                self.run_while(|b| b != b'"' && b != b'\n');
                let terminated = self.bytes.get(self.at) == Some(&b'"');
                if terminated {
                    self.at += 1;
                }
                TokenKind::Str { terminated }
            }
            b'"' => TokenKind::Quote,
            _ => {
                self.run_while(|b| !is_delimiter(b));
                TokenKind::Atom
            }
        };
        Some(Token { kind, start, end: self.at })
    }
}

/// Whether `rest` starts with `define` as a whole word (after optional spaces).
fn starts_define(rest: &[u8]) -> bool {
    let skip = rest.iter().take_while(|b| matches!(b, b' ' | b'\t')).count();
    let trimmed = &rest[skip..];
    trimmed.len() >= 6
        && trimmed[..6].eq_ignore_ascii_case(b"define")
        && trimmed.get(6).is_none_or(|b| is_delimiter(*b))
}

/// Bytes that end an atom.
pub(crate) fn is_delimiter(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n' | 0x0C | 0 | b'(' | b')' | b';' | b'"')
}
