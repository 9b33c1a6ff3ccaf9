//! `atamp-validate`: checks a plan with replays independent of the search code, one on the
//! ground task and one on the lifted domain (independent of the grounder too): every
//! precondition is checked, effects (conditional ones included) applied, derived facts
//! recomputed, the goal checked and the cost recomputed.

mod found;
mod lifted;
mod plan_file;
mod replay;

pub use found::validate_found;
pub use lifted::{costs_agree, validate_lifted};
pub use plan_file::{parse_plan, PlanStep, PlanSyntaxError};
pub use replay::{validate, Invalid, Valid};
