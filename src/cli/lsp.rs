//! `atamp lsp`: the language server, over standard input and output, for editors.

use super::error::CommandError;
use super::exit;

/// Arguments of `atamp lsp`.
#[derive(clap::Args)]
pub struct LspArguments {
    /// Speak over standard input and output (the only transport, and the default; accepted
    /// because many editors pass it).
    #[arg(long)]
    pub stdio: bool,
}

/// Runs the server until the editor shuts it down, returning the exit code.
pub fn run(_arguments: &LspArguments) -> Result<i32, CommandError> {
    match atamp_lsp::serve_stdio() {
        Ok(()) => Ok(exit::SUCCESS),
        Err(error) => Err(CommandError::internal(
            "atamp::lsp::protocol",
            format!("the editor connection failed: {error}"),
            exit::INTERNAL,
        )),
    }
}
