//! `atamp check FILE…`: parse every file, link problems to their domains, report everything.

use std::path::PathBuf;

use atamp_compiler::FileId;
use atamp_lang::report::SourceFile;

use super::exit;
use super::inputs;
use super::output::{Format, Reporter};

/// Arguments of `atamp check`.
#[derive(clap::Args)]
pub struct CheckArguments {
    /// Files or folders to check; a domain and its problems may be given together.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// How to show diagnostics.
    #[arg(long, value_enum, default_value_t = Format::Human)]
    pub format: Format,
}

/// Runs `atamp check`, returning the exit code.
pub fn run(arguments: &CheckArguments) -> i32 {
    let files = inputs::expand(&arguments.paths);
    let mut reporter = Reporter::new(arguments.format);
    let mut sources = Vec::new();
    for path in &files {
        let name = path.display().to_string();
        match std::fs::read(path) {
            Ok(bytes) => {
                let parsed = atamp_lang::parse_bytes(&bytes);
                sources.push((name, bytes, parsed));
            }
            Err(error) => reporter.unreadable(&name, &error),
        }
    }
    let linked: Vec<_> = sources.iter().enumerate().map(|(i, (_, _, p))| (FileId(i), &p.file)).collect();
    // A definition that did not parse would show up as a missing domain: link only clean sets.
    let any_parse_error = sources.iter().any(|(_, _, p)| p.has_errors());
    let link_errors = if any_parse_error { Vec::new() } else { atamp_compiler::link_domains(&linked) };
    for (index, (name, bytes, parsed)) in sources.iter().enumerate() {
        let file = SourceFile::new(name, bytes);
        for error in &parsed.errors {
            reporter.report(error, &file);
        }
        for error in link_errors.iter().filter(|e| e.file == FileId(index)) {
            reporter.report(error, &file);
        }
    }
    reporter.finish(files.len());
    if reporter.errors > 0 {
        exit::BAD_INPUT
    } else {
        exit::SUCCESS
    }
}
