//! Byte offsets to LSP positions and back, in the encoding the client and server agreed on:
//! UTF-16 code units (the protocol's default) or UTF-8 bytes (when the client offers it).

use lsp_types::{Position, PositionEncodingKind, Range};

use atamp_lang::Span;

/// How a position's `character` counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// UTF-16 code units: what every client understands.
    Utf16,
    /// UTF-8 bytes: byte offsets within the line, no conversion.
    Utf8,
}

impl Encoding {
    /// The encoding to use given the client's offer: UTF-8 when it lists it, else UTF-16.
    pub fn negotiate(offered: Option<&[PositionEncodingKind]>) -> Encoding {
        match offered {
            Some(kinds) if kinds.contains(&PositionEncodingKind::UTF8) => Encoding::Utf8,
            _ => Encoding::Utf16,
        }
    }

    /// The protocol's name for it.
    pub fn kind(self) -> PositionEncodingKind {
        match self {
            Encoding::Utf16 => PositionEncodingKind::UTF16,
            Encoding::Utf8 => PositionEncodingKind::UTF8,
        }
    }
}

/// The line starts of one text, for converting in both directions.
#[derive(Clone, Debug)]
pub struct LineMap {
    line_starts: Vec<usize>,
    encoding: Encoding,
}

impl LineMap {
    /// Indexes `text`.
    pub fn new(text: &str, encoding: Encoding) -> LineMap {
        let mut line_starts = vec![0];
        line_starts.extend(text.bytes().enumerate().filter(|(_, b)| *b == b'\n').map(|(i, _)| i + 1));
        LineMap { line_starts, encoding }
    }

    /// The position of byte `offset` (clamped to the text, and back to a character boundary).
    pub fn position(&self, text: &str, offset: usize) -> Position {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.line_starts.partition_point(|&start| start <= offset) - 1;
        let start = self.line_starts[line];
        let character = match self.encoding {
            Encoding::Utf8 => offset - start,
            Encoding::Utf16 => text[start..offset].chars().map(char::len_utf16).sum(),
        };
        Position::new(line as u32, character as u32)
    }

    /// The range of `span`.
    pub fn range(&self, text: &str, span: Span) -> Range {
        Range::new(self.position(text, span.start), self.position(text, span.end))
    }

    /// The byte offset of `position`: a line past the end is the end of the text, a character
    /// past the end of its line is the line's end, and one inside a character its start.
    pub fn offset(&self, text: &str, position: Position) -> usize {
        let Some(&start) = self.line_starts.get(position.line as usize) else { return text.len() };
        let end = self.line_starts.get(position.line as usize + 1).map_or(text.len(), |next| next - 1);
        let line = &text[start..end.max(start)];
        let wanted = position.character as usize;
        let mut counted = 0;
        for (index, character) in line.char_indices() {
            if counted >= wanted {
                return start + index;
            }
            counted += match self.encoding {
                Encoding::Utf8 => character.len_utf8(),
                Encoding::Utf16 => character.len_utf16(),
            };
            if counted > wanted {
                return start + index;
            }
        }
        start + line.len()
    }

    /// The span a range covers.
    pub fn span(&self, text: &str, range: Range) -> Span {
        let start = self.offset(text, range.start);
        Span::new(start, self.offset(text, range.end).max(start))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf16_counts_code_units_and_utf8_bytes() {
        // `é` is two UTF-8 bytes and one UTF-16 unit; `𝔸` four bytes and two units.
        let text = "aé𝔸b\nx";
        let b = text.find('b').unwrap_or_default();
        let utf16 = LineMap::new(text, Encoding::Utf16);
        assert_eq!(utf16.position(text, b), Position::new(0, 4));
        assert_eq!(utf16.offset(text, Position::new(0, 4)), b);
        let utf8 = LineMap::new(text, Encoding::Utf8);
        assert_eq!(utf8.position(text, b), Position::new(0, 7));
        assert_eq!(utf8.offset(text, Position::new(0, 7)), b);
        assert_eq!(utf16.offset(text, Position::new(1, 1)), text.len());
    }

    #[test]
    fn positions_past_the_end_clamp() {
        let text = "ab\ncd";
        let map = LineMap::new(text, Encoding::Utf16);
        assert_eq!(map.offset(text, Position::new(0, 99)), 2);
        assert_eq!(map.offset(text, Position::new(9, 0)), text.len());
        assert_eq!(map.position(text, 99), Position::new(1, 2));
    }

    #[test]
    fn round_trips_every_boundary() {
        let text = "(define (domain é)\n  ; 𝔸 comment\n  (:types a))\n";
        for encoding in [Encoding::Utf8, Encoding::Utf16] {
            let map = LineMap::new(text, encoding);
            for (offset, _) in text.char_indices() {
                assert_eq!(map.offset(text, map.position(text, offset)), offset, "{encoding:?} {offset}");
            }
        }
    }
}
