//! `atamp-validate`: checks a plan against a ground task, with its own replay, independent of
//! the search code: every precondition is checked, effects (conditional ones included) applied,
//! derived facts recomputed, the goal checked and the cost recomputed.

mod plan_file;
mod replay;

pub use plan_file::{parse_plan, PlanStep, PlanSyntaxError};
pub use replay::{validate, Invalid, Valid};
