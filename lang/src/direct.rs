//! Lowering straight from the lossless tree, without pest, for the sections that make up nearly
//! all real PDDL: requirements, types, constants, predicates, functions, actions (parameters,
//! precondition, effect), and a problem's domain, objects, initial state and goal.
//!
//! pest rebuilds every token of a form as pairs and tries each alternative of each rule, which
//! made it most of the cost of `atamp check` (and most of its memory, a domain's pairs held at
//! once). The tree already holds the tokens, so most sections can be lowered by looking at them.
//! Every function here returns `None` as soon as a section holds anything it does not cover, or
//! anything the grammar might read otherwise (a token that is not whole, a duplicate key); the
//! parser then parses that section with pest as before. So the grammar stays the one definition
//! of the language, and every tree and every diagnostic is the one it gives.

mod condition;
mod sections;
mod tokens;
mod typed;

pub(crate) use sections::{domain_section, problem_section};
pub(crate) use tokens::{is_name, is_qualified_name};
