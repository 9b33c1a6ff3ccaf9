//! Search strings: parsed (`parse`), checked against the registry of component descriptors
//! (`components`, each descriptor in its component's file) and bound to a [`SearchSpec`],
//! which builds the engine for a task. Errors carry a code, the span in the string, a message
//! and a help line.

mod bind;
pub mod components;
pub mod descriptor;
mod error;
pub mod options;
pub mod parse;
mod spec;

pub use components::describe_components;
pub use error::SpecError;
pub use spec::{AnyEq, HeuristicOptions, HeuristicSpec, SearchSpec};

/// Reads a search string: an alias or a component expression for an engine.
pub fn parse_search(text: &str) -> Result<SearchSpec, SpecError> {
    let trimmed = text.trim();
    if let Some(alias) = components::alias(trimmed) {
        return bind::engine(&parse::parse(alias.expansion)?, alias.expansion);
    }
    bind::engine(&parse::parse(text)?, text)
}
