//! The subcommands and what they share: finding input files, showing diagnostics, and the one
//! error every command returns.

pub mod check;
pub mod datagen;
pub mod error;
pub mod eval;
pub mod exit;
pub mod fmt;
pub mod inputs;
pub mod lsp;
pub mod output;
pub mod page;
pub mod plan;
pub mod prepare;
pub mod read;
pub mod run;
pub mod sampling;
pub mod scene;
pub mod sources;
pub mod task;
pub mod train;
pub mod validate;
pub mod validate_plans;
pub mod values;
