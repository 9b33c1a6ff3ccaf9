//! The subcommands and what they share: finding input files and showing diagnostics.

pub mod check;
pub mod datagen;
pub mod estimator;
pub mod eval;
pub mod exit;
pub mod experiment;
pub mod fmt;
pub mod inputs;
pub mod output;
pub mod plan;
pub mod prepare;
pub mod report;
pub mod run;
pub mod search_error;
pub mod sources;
pub mod task;
pub mod train;
pub mod trials;
pub mod validate;
