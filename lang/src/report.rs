//! Rendering diagnostics for people and tools: graphical (miette, with or without colour), plain
//! one-line-per-diagnostic text for pipes and logs, and JSON records.
//!
//! Rendering is pure: it takes the file's name and text from its caller and returns strings, so
//! the CLI stays the only place that reads files and prints. It works on any
//! [`miette::Diagnostic`], so the compiler's diagnostics render the same way as the parser's.

use std::borrow::Cow;
use std::fmt::Write as _;

use miette::{
    Diagnostic, GraphicalReportHandler, GraphicalTheme, MietteError, MietteSpanContents, SourceCode,
    SpanContents,
};
use serde::Serialize;

use crate::span::{LineIndex, Span};

/// A file to report on: its name, bytes, text (invalid UTF-8 replaced, which keeps every offset
/// before the first invalid byte, where an invalid-UTF-8 diagnostic points) and line index.
/// Built once per file, so reporting many diagnostics stays linear in the file's size.
pub struct SourceFile<'a> {
    name: &'a str,
    text: Cow<'a, str>,
    index: LineIndex<'a>,
}

impl<'a> SourceFile<'a> {
    /// The file `name` whose contents are `bytes`.
    pub fn new(name: &'a str, bytes: &'a [u8]) -> SourceFile<'a> {
        SourceFile { name, text: String::from_utf8_lossy(bytes), index: LineIndex::new(bytes) }
    }
}

impl SourceCode for SourceFile<'_> {
    fn read_span<'b>(
        &'b self,
        span: &miette::SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'b> + 'b>, MietteError> {
        let contents = self.text.as_ref().read_span(span, context_lines_before, context_lines_after)?;
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.to_string(),
            contents.data(),
            *contents.span(),
            contents.line(),
            contents.column(),
            contents.line_count(),
        )))
    }
}

/// How diagnostics are shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// miette's graphical report, coloured (for a terminal).
    GraphicalColour,
    /// miette's graphical report without colour (for snapshot tests and `NO_COLOR`).
    Graphical,
    /// `FILE:LINE:COL: severity[code]: message` and an indented help line.
    Plain,
}

/// One diagnostic as a JSON record for tools.
#[derive(Clone, Debug, Serialize)]
pub struct Record {
    /// The file's path as given.
    pub file: String,
    /// 1-based line of the start of the span.
    pub line: usize,
    /// 1-based column (in characters) of the start of the span.
    pub column: usize,
    /// 1-based line of the end of the span.
    pub end_line: usize,
    /// 1-based column of the end of the span.
    pub end_column: usize,
    /// `error`, `warning` or `advice`.
    pub severity: &'static str,
    /// The stable code, `atamp::…`.
    pub code: String,
    /// The one-line message.
    pub message: String,
    /// The help line, if any.
    pub help: Option<String>,
}

/// The primary span of a diagnostic, or the start of the file when it has none.
fn primary_span(diagnostic: &dyn Diagnostic) -> Span {
    diagnostic
        .labels()
        .and_then(|mut labels| labels.next())
        .map_or(Span::new(0, 0), |label| Span::new(label.offset(), label.offset() + label.len()))
}

/// `error`, `warning` or `advice`.
pub fn severity_word(diagnostic: &dyn Diagnostic) -> &'static str {
    match diagnostic.severity().unwrap_or(miette::Severity::Error) {
        miette::Severity::Error => "error",
        miette::Severity::Warning => "warning",
        miette::Severity::Advice => "advice",
    }
}

/// The JSON record of a diagnostic in `file`.
pub fn record(diagnostic: &dyn Diagnostic, file: &SourceFile<'_>) -> Record {
    let span = primary_span(diagnostic);
    let start = file.index.line_column(span.start);
    let end = file.index.line_column(span.end);
    Record {
        file: file.name.to_string(),
        line: start.line,
        column: start.column,
        end_line: end.line,
        end_column: end.column,
        severity: severity_word(diagnostic),
        code: diagnostic.code().map(|c| c.to_string()).unwrap_or_default(),
        message: diagnostic.to_string(),
        help: diagnostic.help().map(|h| h.to_string()),
    }
}

/// Renders a diagnostic in `file` in `style`.
pub fn render(diagnostic: &dyn Diagnostic, file: &SourceFile<'_>, style: Style) -> String {
    match style {
        Style::Plain => render_plain(diagnostic, file),
        Style::Graphical | Style::GraphicalColour => {
            let theme = if style == Style::GraphicalColour {
                GraphicalTheme::unicode()
            } else {
                GraphicalTheme::unicode_nocolor()
            };
            let handler = GraphicalReportHandler::new_themed(theme).with_width(100);
            let wrapped = WithSource { inner: diagnostic, source: file };
            let mut out = String::new();
            if handler.render_report(&mut out, &wrapped).is_err() {
                return render_plain(diagnostic, file);
            }
            out
        }
    }
}

/// `FILE:LINE:COL: severity[code]: message`, then `  help: …`.
fn render_plain(diagnostic: &dyn Diagnostic, file: &SourceFile<'_>) -> String {
    let r = record(diagnostic, file);
    let mut out = format!("{}:{}:{}: {}[{}]: {}\n", r.file, r.line, r.column, r.severity, r.code, r.message);
    if let Some(help) = r.help {
        let _ = writeln!(out, "  help: {help}");
    }
    out
}

/// A diagnostic with its file attached, for miette's graphical handler. Source text is attached
/// here, at the rendering boundary, never inside the parser or compiler.
struct WithSource<'d> {
    inner: &'d dyn Diagnostic,
    source: &'d SourceFile<'d>,
}

impl std::fmt::Debug for WithSource<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Debug::fmt(self.inner, f)
    }
}

impl std::fmt::Display for WithSource<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self.inner, f)
    }
}

impl std::error::Error for WithSource<'_> {}

impl Diagnostic for WithSource<'_> {
    fn code<'a>(&'a self) -> Option<Box<dyn std::fmt::Display + 'a>> {
        self.inner.code()
    }
    fn severity(&self) -> Option<miette::Severity> {
        self.inner.severity()
    }
    fn help<'a>(&'a self) -> Option<Box<dyn std::fmt::Display + 'a>> {
        self.inner.help()
    }
    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        self.inner.labels()
    }
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(self.source)
    }
}
