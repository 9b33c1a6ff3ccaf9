//! `atamp fmt [--check] FILE…`: rewrite files in canonical layout, or report which would change.

use std::path::{Path, PathBuf};

use atamp_lang::fmt::{format, FormatError};
use atamp_lang::report::SourceFile;

use super::error::CommandError;
use super::exit;
use super::inputs;
use super::output::{Format, Reporter};
use super::read::{read_source, InputArguments};

/// Arguments of `atamp fmt`.
#[derive(clap::Args)]
pub struct FmtArguments {
    /// Files or folders to format.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Change nothing; exit 1 if a file would change.
    #[arg(long)]
    pub check: bool,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

/// Runs `atamp fmt`, returning the exit code.
pub fn run(arguments: &FmtArguments) -> Result<i32, CommandError> {
    let files = inputs::expand(&arguments.paths);
    let mut reporter = Reporter::new(Format::Human);
    let mut would_change = 0usize;
    let mut internal = false;
    for path in &files {
        let name = path.display().to_string();
        let bytes = match read_source(path, arguments.input.limit()) {
            Ok(bytes) => bytes,
            Err(error) => {
                reporter.unreadable(&name, &error);
                continue;
            }
        };
        let Ok(text) = std::str::from_utf8(&bytes) else {
            let file = SourceFile::new(&name, &bytes);
            for error in atamp_lang::parse_bytes(&bytes).errors {
                reporter.report(&error, &file);
            }
            continue;
        };
        match format(text) {
            Ok(formatted) if formatted == text => {}
            Ok(formatted) => {
                would_change += 1;
                if arguments.check {
                    println!("would reformat {name}");
                } else if let Err(error) = write_atomically(path, &formatted) {
                    eprintln!("{name}: error[atamp::io::unwritable]: cannot write: {error}");
                    internal = true;
                } else {
                    eprintln!("formatted {name}");
                }
            }
            Err(FormatError::Syntax(errors)) => {
                let file = SourceFile::new(&name, &bytes);
                for error in &errors {
                    reporter.report(error, &file);
                }
            }
            Err(FormatError::NotPreserved(why)) => {
                eprintln!(
                    "{name}: error[atamp::fmt::not_preserved]: the formatter would change what \
                     this file means ({why}); the file was left as it is\n  help: please report \
                     this as a bug with the file attached"
                );
                internal = true;
            }
        }
    }
    Ok(if internal {
        exit::INTERNAL
    } else if reporter.errors > 0 {
        exit::BAD_INPUT
    } else if arguments.check && would_change > 0 {
        exit::WOULD_REFORMAT
    } else {
        exit::SUCCESS
    })
}

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so that an
/// interrupted run never leaves a half-written file.
fn write_atomically(path: &Path, text: &str) -> std::io::Result<()> {
    let file_name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let temporary = path.with_file_name(format!(".{file_name}.atamp-fmt.tmp"));
    std::fs::write(&temporary, text)?;
    if let Ok(metadata) = std::fs::metadata(path) {
        let _ = std::fs::set_permissions(&temporary, metadata.permissions());
    }
    std::fs::rename(&temporary, path)
}
