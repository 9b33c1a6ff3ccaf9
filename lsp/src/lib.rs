//! `atamp-lsp`: the language server behind `atamp lsp`, for `.atamp` and PDDL files.
//!
//! It speaks the Language Server Protocol over stdio (`lsp-server`, `lsp-types`, as
//! rust-analyzer does) and answers from the compiler itself: the diagnostics `atamp check`
//! prints, hovers, definitions, references, rename, completion, signature help, formatting by
//! `atamp fmt`, document symbols, semantic tokens and quick fixes. Each open document's
//! compilation unit — its folder, as `atamp check FOLDER` takes it — is parsed, checked and
//! indexed again after every change (`workspace.rs`); every answer reads the index
//! (`index.rs`) or, where a file is half-typed, the text around the cursor (`context.rs`).

mod actions;
mod completion;
mod context;
mod diagnostics;
pub mod encoding;
mod hover;
mod index;
mod navigate;
mod requirements;
mod semantic;
mod server;
mod signature;
mod stdlib;
mod symbols;
pub mod uri;
mod workspace;

pub use server::{serve, Error};

/// Serves one editor over standard input and output until it shuts the server down.
pub fn serve_stdio() -> Result<(), Error> {
    let (connection, threads) = lsp_server::Connection::stdio();
    serve(connection)?;
    threads.join()?;
    Ok(())
}
