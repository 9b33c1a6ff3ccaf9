//! Byte spans into a source file, and the line/column arithmetic the CLI needs to print them.

use serde::Serialize;

/// A half-open byte range `start..end` into one source file.
///
/// Spans never take part in equality or hashing: two syntax trees are equal when they say the
/// same thing, wherever they were written (the convention `syn` follows). This is what lets the
/// formatter check `parse(fmt(x)) == parse(x)` directly.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Span {
    /// First byte of the range.
    pub start: usize,
    /// One past the last byte of the range.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both `self` and `other`.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// This span moved `offset` bytes to the right.
    pub fn shifted(self, offset: usize) -> Span {
        Span::new(self.start + offset, self.end + offset)
    }

    /// Number of bytes covered.
    pub fn len(self) -> usize {
        self.end - self.start
    }

    /// Whether the span covers no byte.
    pub fn is_empty(self) -> bool {
        self.start == self.end
    }
}

impl PartialEq for Span {
    fn eq(&self, _other: &Span) -> bool {
        true
    }
}

impl Eq for Span {}

impl std::hash::Hash for Span {
    fn hash<H: std::hash::Hasher>(&self, _state: &mut H) {}
}

impl From<Span> for miette::SourceSpan {
    fn from(span: Span) -> miette::SourceSpan {
        miette::SourceSpan::new(span.start.into(), span.len())
    }
}

/// A 1-based line and column; the column counts characters, not bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct LineColumn {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
}

/// Line and column of byte `offset` in `bytes`, which need not be valid UTF-8 (a diagnostic about
/// invalid UTF-8 still needs a position). Offsets past the end are clamped to the end.
pub fn line_column(bytes: &[u8], offset: usize) -> LineColumn {
    let offset = offset.min(bytes.len());
    let before = &bytes[..offset];
    let line_start = before.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    // Count characters as UTF-8 lead bytes, so a multi-byte character is one column.
    let column = before[line_start..].iter().filter(|&&b| (b & 0xC0) != 0x80).count() + 1;
    LineColumn { line, column }
}

/// The start of every line of a file, for many line/column look-ups in `O(log n)` each.
#[derive(Clone, Debug)]
pub struct LineIndex<'b> {
    bytes: &'b [u8],
    line_starts: Vec<usize>,
}

impl<'b> LineIndex<'b> {
    /// Indexes `bytes`, which need not be valid UTF-8.
    pub fn new(bytes: &'b [u8]) -> LineIndex<'b> {
        let mut line_starts = vec![0];
        line_starts.extend(bytes.iter().enumerate().filter(|(_, &b)| b == b'\n').map(|(i, _)| i + 1));
        LineIndex { bytes, line_starts }
    }

    /// Line and column of byte `offset`, as [`line_column`] computes them.
    pub fn line_column(&self, offset: usize) -> LineColumn {
        let offset = offset.min(self.bytes.len());
        let line = self.line_starts.partition_point(|&start| start <= offset);
        let line_start = self.line_starts[line - 1];
        let column = self.bytes[line_start..offset].iter().filter(|&&b| (b & 0xC0) != 0x80).count() + 1;
        LineColumn { line, column }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_lines_and_characters() {
        let text = "ab\ncé d".as_bytes();
        assert_eq!(line_column(text, 0), LineColumn { line: 1, column: 1 });
        assert_eq!(line_column(text, 3), LineColumn { line: 2, column: 1 });
        // `é` is two bytes but one column.
        assert_eq!(line_column(text, 6), LineColumn { line: 2, column: 3 });
        assert_eq!(line_column(text, 999), LineColumn { line: 2, column: 5 });
    }

    #[test]
    fn line_index_agrees_with_line_column() {
        let text = "ab\ncé d\n\nx".as_bytes();
        let index = LineIndex::new(text);
        for offset in 0..=text.len() + 2 {
            assert_eq!(index.line_column(offset), line_column(text, offset), "offset {offset}");
        }
    }

    #[test]
    fn spans_are_ignored_by_equality() {
        assert_eq!(Span::new(0, 1), Span::new(5, 9));
    }
}
