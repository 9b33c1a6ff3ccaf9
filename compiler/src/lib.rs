//! `atamp-compiler`: from parsed files to the typed IR (and, in later stages, the ground task).
//!
//! It is pure: it never touches the file system or prints. The CLI hands it parsed files,
//! identified by [`FileId`], and renders the diagnostics it returns.

pub mod check;
pub mod diagnostic;
pub mod ground;
pub mod ir;
pub mod stdlib;

pub use check::{check_files, Checked};
pub use diagnostic::{CompileError, CompileErrorKind, FileId, NameKind};
