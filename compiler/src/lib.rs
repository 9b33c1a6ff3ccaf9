//! `atamp-compiler`: from parsed files to checked definitions (and, in later stages, the typed
//! IR and the ground task).
//!
//! It is pure: it never touches the file system or prints. The CLI hands it parsed files,
//! identified by [`FileId`], and renders the diagnostics it returns.

pub mod diagnostic;
pub mod link;

pub use diagnostic::{CompileError, CompileErrorKind, FileId};
pub use link::link_domains;
