//! `atamp-lang`: the `.atamp` language's grammar, syntax tree, diagnostics and formatter.
//!
//! It maps `&str` to `(File, Vec<ParseError>)` and knows nothing about name resolution,
//! grounding, search or the file system.

pub mod ast;
pub mod cst;
pub mod diagnostic;
mod direct;
pub mod fmt;
pub mod fold;
pub mod grammar;
mod lower;
pub mod parser;
mod pest_error;
pub mod report;
pub mod shapes;
pub mod span;
pub mod suggest;

pub use diagnostic::{DefinitionKind, ParseError, ParseErrorKind, Severity};
pub use fold::fold;
pub use lower::KNOWN_REQUIREMENTS;
pub use parser::{parse, parse_bytes, parse_syntax_bytes, Parsed, Syntax};
pub use span::{line_column, LineColumn, LineIndex, Span};
