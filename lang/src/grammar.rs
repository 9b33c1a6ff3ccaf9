//! The pest parser generated from `grammar.pest`, and its `Rule`: the one leaf that the parser
//! driver, lowering and the conversion of pest errors all read, so that none of them imports
//! another for it.

use pest_derive::Parser;

/// The pest parser generated from `grammar.pest`.
#[derive(Parser)]
#[grammar = "grammar.pest"]
pub struct AtampParser;
