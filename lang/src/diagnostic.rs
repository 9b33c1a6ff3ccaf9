//! Parse diagnostics: what went wrong (a kind carrying data), where (a span), and how it reads.
//!
//! Kinds carry data, never formatted strings; the message, the stable code and the help line
//! are computed from the data here, in one place, so that the book's list of codes, the snapshot
//! tests and the CLI all agree.

use std::fmt;

use crate::span::Span;

// Did-you-mean lives in `suggest`; the names stay reachable here for existing callers.
pub use crate::suggest::{closest, edit_distance};

/// After this many errors the parser stops reading the file (and the scan stops recording).
pub const MAX_ERRORS: usize = 100;

/// How serious a diagnostic is. Only errors change `atamp check`'s exit code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// Worth knowing; nothing is wrong.
    Advice,
    /// Probably a mistake, but the file still means something.
    Warning,
    /// The file cannot be used as written.
    Error,
}

impl From<Severity> for miette::Severity {
    fn from(severity: Severity) -> miette::Severity {
        match severity {
            Severity::Advice => miette::Severity::Advice,
            Severity::Warning => miette::Severity::Warning,
            Severity::Error => miette::Severity::Error,
        }
    }
}

/// The kinds of definition a file may hold, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DefinitionKind {
    /// `(define (domain …) …)`
    Domain,
    /// `(define (problem …) …)`
    Problem,
    /// `(define (tasks …) …)`
    Tasks,
    /// `(define (features …) …)`
    Features,
    /// `(define (scene …) …)`
    Scene,
    /// `(define (module …) …)`: the stdlib's declarations of builtins.
    Module,
}

impl DefinitionKind {
    /// Every kind, in the order the book lists them.
    pub const ALL: [DefinitionKind; 6] = [
        DefinitionKind::Domain,
        DefinitionKind::Problem,
        DefinitionKind::Tasks,
        DefinitionKind::Features,
        DefinitionKind::Scene,
        DefinitionKind::Module,
    ];

    /// The keyword after `(define (`.
    pub fn keyword(self) -> &'static str {
        match self {
            DefinitionKind::Domain => "domain",
            DefinitionKind::Problem => "problem",
            DefinitionKind::Tasks => "tasks",
            DefinitionKind::Features => "features",
            DefinitionKind::Scene => "scene",
            DefinitionKind::Module => "module",
        }
    }

    /// The kind named by `keyword`, ignoring case as PDDL does.
    pub fn from_keyword(keyword: &str) -> Option<DefinitionKind> {
        DefinitionKind::ALL.into_iter().find(|kind| kind.keyword().eq_ignore_ascii_case(keyword))
    }

    /// The kind as a noun for messages: "a featurisation".
    pub fn noun(self) -> &'static str {
        match self {
            DefinitionKind::Domain => "domain",
            DefinitionKind::Problem => "problem",
            DefinitionKind::Tasks => "task distribution",
            DefinitionKind::Features => "featurisation",
            DefinitionKind::Scene => "scene",
            DefinitionKind::Module => "module",
        }
    }

    /// The section keywords this kind of definition accepts.
    pub fn sections(self) -> &'static [&'static str] {
        match self {
            DefinitionKind::Domain => &[
                ":requirements",
                ":types",
                ":constants",
                ":predicates",
                ":functions",
                ":action",
                ":derived",
                ":import",
                ":robot",
                ":state",
                ":shape",
                ":region",
                ":workspace",
                ":test",
                ":observe",
                ":sampler",
            ],
            DefinitionKind::Problem => &[":domain", ":requirements", ":objects", ":init", ":goal", ":metric"],
            DefinitionKind::Tasks => &[":domain", ":task"],
            DefinitionKind::Features => &[":domain", ":nodes", ":edges"],
            DefinitionKind::Scene => &[":domain", ":objects", ":init", ":place"],
            DefinitionKind::Module => &[":import", ":builtin"],
        }
    }
}

impl fmt::Display for DefinitionKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.keyword())
    }
}

/// Everything the parser can complain about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ParseErrorKind {
    /// The file is not UTF-8.
    InvalidUtf8,
    /// A NUL byte, which no text file holds.
    NulByte,
    /// A `"` with no closing `"` on its line.
    UnterminatedString,
    /// A `)` with no `(` to close.
    UnexpectedCloseParen,
    /// The file ends with `depth` lists still open.
    UnclosedParen {
        /// How many lists are open at the end of the form.
        depth: usize,
        /// Whether the span points where the indentation suggests the `)` is missing.
        by_indentation: bool,
    },
    /// Lists nest deeper than the documented limit.
    NestingTooDeep {
        /// The limit, [`crate::cst::MAX_NESTING`].
        limit: usize,
    },
    /// A top-level element that is not a `(define …)` form.
    ExpectedDefine {
        /// What was there instead, as written (shortened).
        found: String,
    },
    /// `(define (KIND …))` with a kind atamp does not know.
    UnknownDefinitionKind {
        /// The kind as written.
        found: String,
        /// The closest known kind, if any is close.
        suggestion: Option<&'static str>,
    },
    /// A section keyword this kind of definition does not accept.
    UnknownSection {
        /// The keyword as written.
        found: String,
        /// The definition it appeared in.
        definition: DefinitionKind,
        /// The closest accepted keyword, if any is close.
        suggestion: Option<&'static str>,
    },
    /// Something that is not a `(:section …)` where a section was expected.
    ExpectedSection {
        /// The definition it appeared in.
        definition: DefinitionKind,
    },
    /// A name that does not start with a letter.
    InvalidName {
        /// The name as written.
        found: String,
    },
    /// A requirement flag atamp does not know (a warning: PDDL planners ignore those they need not).
    UnknownRequirement {
        /// The flag as written.
        found: String,
        /// The closest known flag, if any is close.
        suggestion: Option<&'static str>,
    },
    /// A key such as `:precondition` given twice in one form.
    DuplicateKey {
        /// The key as written.
        key: String,
        /// The form, e.g. `:action`.
        form: &'static str,
    },
    /// A key the form cannot do without, such as `:goal` of a task.
    MissingKey {
        /// The key, e.g. `:goal`.
        key: &'static str,
        /// The form, e.g. `:task`.
        form: &'static str,
    },
    /// A file with no definition in it.
    EmptyFile,
    /// The form does not match the grammar.
    Syntax {
        /// What the grammar would have accepted here, in words a user knows.
        expected: Vec<String>,
        /// What was there instead, in words.
        found: String,
        /// The expected shape of the innermost form around the error, when atamp knows it.
        form_shape: Option<&'static str>,
    },
    /// A number literal too large for a 64-bit float (`1e400`): it would silently become
    /// infinity.
    NumberOutOfRange {
        /// The literal as written.
        found: String,
    },
    /// So many errors that the rest of the file was not read.
    TooManyErrors {
        /// The number of errors reported.
        limit: usize,
    },
}

/// One problem found while parsing, with its place in the file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// What went wrong.
    pub kind: ParseErrorKind,
    /// Where; spans are compared by [`ParseError::span_eq`], not by `==`.
    pub span: Span,
}

impl ParseError {
    /// A diagnostic of `kind` at `span`.
    pub fn new(kind: ParseErrorKind, span: Span) -> ParseError {
        ParseError { kind, span }
    }

    /// Whether both the kind and the byte range agree.
    pub fn span_eq(&self, other: &ParseError) -> bool {
        self.kind == other.kind && self.span.start == other.span.start && self.span.end == other.span.end
    }

    /// The stable code, `atamp::parse::…`, listed in the book with an example and a fix.
    pub fn code(&self) -> &'static str {
        match &self.kind {
            ParseErrorKind::InvalidUtf8 => "atamp::parse::invalid_utf8",
            ParseErrorKind::NulByte => "atamp::parse::nul_byte",
            ParseErrorKind::UnterminatedString => "atamp::parse::unterminated_string",
            ParseErrorKind::UnexpectedCloseParen => "atamp::parse::unexpected_close_paren",
            ParseErrorKind::UnclosedParen { .. } => "atamp::parse::unclosed_paren",
            ParseErrorKind::NestingTooDeep { .. } => "atamp::parse::nesting_too_deep",
            ParseErrorKind::ExpectedDefine { .. } => "atamp::parse::expected_define",
            ParseErrorKind::UnknownDefinitionKind { .. } => "atamp::parse::unknown_definition",
            ParseErrorKind::UnknownSection { .. } => "atamp::parse::unknown_section",
            ParseErrorKind::ExpectedSection { .. } => "atamp::parse::expected_section",
            ParseErrorKind::InvalidName { .. } => "atamp::parse::invalid_name",
            ParseErrorKind::UnknownRequirement { .. } => "atamp::parse::unknown_requirement",
            ParseErrorKind::DuplicateKey { .. } => "atamp::parse::duplicate_key",
            ParseErrorKind::MissingKey { .. } => "atamp::parse::missing_key",
            ParseErrorKind::EmptyFile => "atamp::parse::empty_file",
            ParseErrorKind::Syntax { .. } => "atamp::parse::syntax",
            ParseErrorKind::NumberOutOfRange { .. } => "atamp::parse::number_out_of_range",
            ParseErrorKind::TooManyErrors { .. } => "atamp::parse::too_many_errors",
        }
    }

    /// How serious it is.
    pub fn severity(&self) -> Severity {
        match &self.kind {
            ParseErrorKind::UnknownRequirement { .. } | ParseErrorKind::EmptyFile => Severity::Warning,
            ParseErrorKind::TooManyErrors { .. } => Severity::Advice,
            _ => Severity::Error,
        }
    }

    /// The one-line message: lowercase, no final period, names in backticks.
    pub fn message(&self) -> String {
        match &self.kind {
            ParseErrorKind::InvalidUtf8 => "the file is not valid UTF-8".into(),
            ParseErrorKind::NulByte => "NUL byte in the file".into(),
            ParseErrorKind::UnterminatedString => "unterminated string".into(),
            ParseErrorKind::UnexpectedCloseParen => "unexpected `)` with no `(` to close".into(),
            ParseErrorKind::UnclosedParen { depth: 1, .. } => "unclosed `(`".into(),
            ParseErrorKind::UnclosedParen { depth, .. } => {
                format!("unclosed `(`: the form ends with {depth} lists still open")
            }
            ParseErrorKind::NestingTooDeep { limit } => {
                format!("lists nest deeper than {limit} levels")
            }
            ParseErrorKind::ExpectedDefine { found } => {
                format!("expected `(define …)` at the top level, found {found}")
            }
            ParseErrorKind::UnknownDefinitionKind { found, .. } => {
                format!("unknown kind of definition `{found}`")
            }
            ParseErrorKind::UnknownSection { found, definition, .. } => {
                format!("unknown section `{found}` in a {}", definition.noun())
            }
            ParseErrorKind::ExpectedSection { definition } => {
                format!("expected a `(:section …)` of the {}", definition.noun())
            }
            ParseErrorKind::InvalidName { found } => {
                format!("invalid name `{found}`: a name must start with a letter")
            }
            ParseErrorKind::UnknownRequirement { found, .. } => {
                format!("unknown requirement `{found}`")
            }
            ParseErrorKind::DuplicateKey { key, form } => {
                format!("`{key}` is given twice in this `{form}`")
            }
            ParseErrorKind::MissingKey { key, form } => format!("this `{form}` has no `{key}`"),
            ParseErrorKind::EmptyFile => "the file holds no definition".into(),
            ParseErrorKind::Syntax { expected, found, .. } => {
                format!("expected {}, found {found}", list_alternatives(expected))
            }
            ParseErrorKind::NumberOutOfRange { found } => {
                format!("the number `{found}` is too large to represent")
            }
            ParseErrorKind::TooManyErrors { limit } => {
                format!("stopped after {limit} errors; the rest of the file was not read")
            }
        }
    }

    /// The help line: a concrete fix, or the expected shape of the form.
    pub fn help(&self) -> Option<String> {
        let help = match &self.kind {
            ParseErrorKind::InvalidUtf8 => {
                "save the file as UTF-8 (PDDL files are usually plain ASCII)".to_string()
            }
            ParseErrorKind::NulByte => "remove the NUL byte; is this a text file?".into(),
            ParseErrorKind::UnterminatedString => "close the string with `\"` on the same line".into(),
            ParseErrorKind::UnexpectedCloseParen => "remove this `)`".into(),
            ParseErrorKind::UnclosedParen { by_indentation: true, .. } => {
                "add the missing `)` to this list: the lines after it are indented as if it were closed"
                    .into()
            }
            ParseErrorKind::UnclosedParen { by_indentation: false, .. } => {
                "add the missing `)`; this is the innermost list still open where the form ends".into()
            }
            ParseErrorKind::NestingTooDeep { .. } => {
                "split the expression: no real domain needs this much nesting".into()
            }
            ParseErrorKind::ExpectedDefine { .. } => {
                "a file holds only `(define (domain NAME) …)`, `(define (problem NAME) …)`, \
                 `(define (tasks NAME) …)`, `(define (features NAME) …)` and `(define (scene NAME) …)` forms"
                    .into()
            }
            ParseErrorKind::UnknownDefinitionKind { suggestion: Some(s), .. } => {
                format!("did you mean `{s}`?")
            }
            ParseErrorKind::UnknownDefinitionKind { suggestion: None, .. } => {
                "the kinds are `domain`, `problem`, `tasks`, `features`, `scene` and `module`".into()
            }
            ParseErrorKind::UnknownSection { suggestion: Some(s), .. } => {
                format!("did you mean `{s}`?")
            }
            ParseErrorKind::UnknownSection { definition, suggestion: None, .. } => {
                format!("a {} accepts {}", definition.noun(), list_keywords(definition.sections()))
            }
            ParseErrorKind::ExpectedSection { definition } => {
                format!("a {} holds sections such as `({} …)`", definition.noun(), definition.sections()[0])
            }
            ParseErrorKind::InvalidName { .. } => {
                "start the name with a letter, e.g. `p1` instead of `1p`".into()
            }
            ParseErrorKind::UnknownRequirement { suggestion: Some(s), .. } => {
                format!("did you mean `{s}`?")
            }
            ParseErrorKind::UnknownRequirement { suggestion: None, .. } => {
                "remove the flag; atamp reads what a file uses, whatever it declares".into()
            }
            ParseErrorKind::DuplicateKey { key, .. } => {
                format!("merge the two `{key}` into one, with `(and …)` if needed")
            }
            ParseErrorKind::MissingKey { key, form } => {
                return crate::shapes::shape_of(form)
                    .map(|shape| format!("add `{key} …`: expected `{shape}`"));
            }
            ParseErrorKind::EmptyFile => "start with `(define (domain NAME) …)`".into(),
            ParseErrorKind::Syntax { form_shape: Some(shape), .. } => {
                format!("expected `{shape}`")
            }
            ParseErrorKind::Syntax { form_shape: None, .. } => return None,
            ParseErrorKind::NumberOutOfRange { .. } => {
                "write a number whose magnitude is below 1.7e308 (a 64-bit float's largest)".into()
            }
            ParseErrorKind::TooManyErrors { .. } => "fix these and run again".into(),
        };
        Some(help)
    }

    /// A short label for the underlined span.
    pub fn label(&self) -> &'static str {
        match &self.kind {
            ParseErrorKind::InvalidUtf8 => "first invalid byte",
            ParseErrorKind::NulByte => "NUL byte",
            ParseErrorKind::UnterminatedString => "string starts here",
            ParseErrorKind::UnexpectedCloseParen => "nothing to close",
            ParseErrorKind::UnclosedParen { .. } => "never closed",
            ParseErrorKind::NestingTooDeep { .. } => "too deep",
            ParseErrorKind::ExpectedDefine { .. } => "not a definition",
            ParseErrorKind::UnknownDefinitionKind { .. } => "unknown kind",
            ParseErrorKind::UnknownSection { .. } => "unknown section",
            ParseErrorKind::ExpectedSection { .. } => "not a section",
            ParseErrorKind::InvalidName { .. } => "invalid name",
            ParseErrorKind::UnknownRequirement { .. } => "unknown flag",
            ParseErrorKind::DuplicateKey { .. } => "given again here",
            ParseErrorKind::MissingKey { .. } => "in this form",
            ParseErrorKind::EmptyFile => "empty",
            ParseErrorKind::Syntax { .. } => "unexpected",
            ParseErrorKind::NumberOutOfRange { .. } => "too large",
            ParseErrorKind::TooManyErrors { .. } => "last error",
        }
    }
}

/// `a`, `a or b`, `a, b or c`.
fn list_alternatives(items: &[String]) -> String {
    match items {
        [] => "something else".to_string(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// `` `:a`, `:b` and `:c` ``.
fn list_keywords(keywords: &[&str]) -> String {
    let quoted: Vec<String> = keywords.iter().map(|k| format!("`{k}`")).collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message())
    }
}

impl std::error::Error for ParseError {}

impl miette::Diagnostic for ParseError {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(ParseError::code(self)))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(ParseError::severity(self).into())
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        ParseError::help(self).map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let label = miette::LabeledSpan::new_primary_with_span(Some(self.label().to_string()), self.span);
        Some(Box::new(std::iter::once(label)))
    }
}
