//! `atamp-compiler`: from parsed files to the typed IR (and, in later stages, the ground task).
//!
//! It is pure: it never touches the file system or prints. The CLI hands it parsed files,
//! identified by [`FileId`], and renders the diagnostics it returns.

pub mod check;
pub mod compile;
pub mod diagnostic;
pub mod fdr;
pub mod ground;
pub mod imports;
pub mod ir;
pub mod robots;
pub mod source;
pub mod stdlib;

pub use check::{check_files, Checked};
pub use compile::{compile, Compiled};
pub use diagnostic::{CompileError, CompileErrorKind, Diagnostic, FileId, NameKind};
pub use source::{MemorySources, SourceProvider};
