//! Helpers shared by the integration tests.

pub mod cli;
pub mod corpus;
pub mod lsp;
