//! The pest parser generated from `grammar.pest`, and its `Rule`: the one leaf that the parser
//! driver, lowering and the conversion of pest errors all read, so that none of them imports
//! another for it.

use pest_derive::Parser;

/// The pest parser generated from `grammar.pest`.
#[derive(Parser)]
#[grammar = "grammar.pest"]
pub struct AtampParser;

/// The words that open a compound condition or effect, which no atom may start with: what the
/// grammar's `condition` and `effect` rules try before an atom.
pub const CONNECTIVES: &[&str] = &[
    "and",
    "or",
    "not",
    "imply",
    "exists",
    "forall",
    "when",
    "assign",
    "increase",
    "decrease",
    "scale-up",
    "scale-down",
];
