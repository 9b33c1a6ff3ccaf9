//! How diagnostics reach the user: graphical on a terminal, plain text when piped, JSON for
//! tools; and the tally that decides the exit code.

use std::io::IsTerminal;

use atamp_lang::report::{self, Record, SourceFile, Style};
use clap::ValueEnum;

use super::read::ReadError;

/// The `--format` option.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Graphical reports on a terminal, plain `FILE:LINE:COL` lines when piped.
    #[default]
    Human,
    /// Plain `FILE:LINE:COL: severity[code]: message` lines.
    Plain,
    /// One JSON document on stdout, for tools.
    Json,
}

/// Collects and shows diagnostics, counting errors and warnings.
pub struct Reporter {
    format: Format,
    style: Style,
    /// Records kept for the JSON document.
    records: Vec<Record>,
    /// Error-level diagnostics so far.
    pub errors: usize,
    /// Warnings so far.
    pub warnings: usize,
}

impl Reporter {
    /// A reporter for `format`, choosing colour and layout from the terminal.
    pub fn new(format: Format) -> Reporter {
        let terminal = std::io::stderr().is_terminal();
        let colour = terminal && std::env::var_os("NO_COLOR").is_none();
        let style = match format {
            Format::Human if colour => Style::GraphicalColour,
            Format::Human if terminal => Style::Graphical,
            _ => Style::Plain,
        };
        Reporter { format, style, records: Vec::new(), errors: 0, warnings: 0 }
    }

    /// Shows one diagnostic about `file`.
    pub fn report(&mut self, diagnostic: &dyn miette::Diagnostic, file: &SourceFile<'_>) {
        match report::severity_word(diagnostic) {
            "error" => self.errors += 1,
            "warning" => self.warnings += 1,
            _ => {}
        }
        if self.format == Format::Json {
            self.records.push(report::record(diagnostic, file));
        } else {
            eprint!("{}", report::render(diagnostic, file, self.style));
        }
    }

    /// Reports a file that could not be read.
    pub fn unreadable(&mut self, file: &str, error: &ReadError) {
        self.errors += 1;
        let message = error.message(file);
        if self.format == Format::Json {
            self.records.push(Record {
                file: file.to_string(),
                line: 1,
                column: 1,
                end_line: 1,
                end_column: 1,
                severity: "error",
                code: error.code().into(),
                message,
                help: Some(error.help()),
            });
        } else {
            eprintln!("{file}:1:1: error[{}]: {message}", error.code());
            eprintln!("  help: {}", error.help());
        }
    }

    /// Prints the closing summary (or the JSON document) for `files` files.
    pub fn finish(&self, files: usize) {
        if self.format == Format::Json {
            let document = serde_json::json!({
                "files": files,
                "errors": self.errors,
                "warnings": self.warnings,
                "diagnostics": self.records,
            });
            println!("{document}");
        } else {
            let plural = |n: usize, word: &str| format!("{n} {word}{}", if n == 1 { "" } else { "s" });
            eprintln!(
                "checked {}: {}, {}",
                plural(files, "file"),
                plural(self.errors, "error"),
                plural(self.warnings, "warning")
            );
        }
    }
}
