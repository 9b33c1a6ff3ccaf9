//! The one error of every command and its one renderer: a stable code, a message, a help line,
//! optionally the text it is about with the offending span underlined (a `--search` string), and
//! the exit code it ends the command with. Commands return `Result<i32, CommandError>`;
//! `main` renders the error and exits with its code.

use std::fmt::Write;
use std::ops::Range;

use atamp_experiment::{ErrorKind, ExperimentError};

use super::exit;

/// The text an error is about, shown with its span underlined.
#[derive(Clone, Debug)]
pub struct Snippet {
    /// What the text is, as the `-->` line names it (`--search`).
    pub origin: String,
    /// The text, one line.
    pub text: String,
    /// The byte span the error is about.
    pub span: Range<usize>,
}

/// A failed command.
#[derive(Clone, Debug)]
pub struct CommandError {
    /// The stable code, `atamp::run::scene`.
    pub code: String,
    /// What went wrong; empty when the failure was already shown (a stage run as a process).
    pub message: String,
    /// Lines shown between the message and the help, indented.
    pub notes: Vec<String>,
    /// How to fix it.
    pub help: Option<String>,
    /// The text it is about (boxed: most errors have none, and results stay small).
    pub snippet: Option<Box<Snippet>>,
    /// The exit code.
    pub exit: i32,
}

impl CommandError {
    /// Bad input (exit 30).
    pub fn bad_input(
        code: &str,
        message: impl std::fmt::Display,
        help: impl std::fmt::Display,
    ) -> CommandError {
        CommandError::new(code, message, help, exit::BAD_INPUT)
    }

    /// An internal failure with no help to give (exit 40 or the code given).
    pub fn internal(code: &str, message: impl std::fmt::Display, exit: i32) -> CommandError {
        CommandError { help: None, ..CommandError::new(code, message, "", exit) }
    }

    /// A failure with its own exit code.
    pub fn new(
        code: &str,
        message: impl std::fmt::Display,
        help: impl std::fmt::Display,
        exit: i32,
    ) -> CommandError {
        CommandError {
            code: code.to_owned(),
            message: message.to_string(),
            notes: Vec::new(),
            help: Some(help.to_string()),
            snippet: None,
            exit,
        }
    }

    /// A failure already shown to the user (by a child process): nothing more is printed.
    pub fn already_shown(exit: i32) -> CommandError {
        CommandError {
            code: String::new(),
            message: String::new(),
            notes: Vec::new(),
            help: None,
            snippet: None,
            exit,
        }
    }

    /// The same error about `snippet`.
    pub fn about(mut self, snippet: Snippet) -> CommandError {
        self.snippet = Some(Box::new(snippet));
        self
    }

    /// The error as the user sees it on stderr (empty when already shown).
    pub fn render(&self) -> String {
        let mut out = String::new();
        if self.code.is_empty() && self.message.is_empty() {
            return out;
        }
        let _ = writeln!(out, "error[{}]: {}", self.code, self.message);
        if let Some(snippet) = &self.snippet {
            render_snippet(&mut out, snippet);
        }
        for note in &self.notes {
            let _ = writeln!(out, "  {note}");
        }
        if let Some(help) = &self.help {
            let _ = writeln!(out, "  help: {help}");
        }
        out
    }
}

/// The text with the span underlined by carets, counted in characters.
fn render_snippet(out: &mut String, snippet: &Snippet) {
    let text = &snippet.text;
    let start = snippet.span.start.min(text.len());
    let end = snippet.span.end.clamp(start, text.len());
    // Spans from the parser fall on character boundaries; count by bytes if one ever does not.
    let column = text.get(..start).map_or(start, |before| before.chars().count()) + 1;
    let width = text.get(start..end).map_or(end - start, |span| span.chars().count()).max(1);
    let _ = writeln!(out, "  --> {}:1:{column}", snippet.origin);
    let _ = writeln!(out, "   |");
    let _ = writeln!(out, " 1 | {text}");
    let _ = writeln!(out, "   | {}{}", " ".repeat(column - 1), "^".repeat(width));
}

impl From<ExperimentError> for CommandError {
    fn from(error: ExperimentError) -> CommandError {
        match error.kind {
            ErrorKind::Reported(code) => CommandError::already_shown(code),
            ErrorKind::BadInput => CommandError::bad_input(&error.code, &error.message, &error.help),
            ErrorKind::Internal => {
                CommandError::new(&error.code, &error.message, &error.help, exit::INTERNAL)
            }
        }
    }
}

/// Bad input with the full code `code` (exit 30): the one shorthand commands use.
pub fn fail(code: &str, message: impl std::fmt::Display, help: impl std::fmt::Display) -> CommandError {
    CommandError::bad_input(code, message, help)
}
