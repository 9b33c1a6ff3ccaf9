//! A plan a planner found, checked before anyone sees it: its IPC text read back and replayed on
//! the ground task and on the lifted domain, each replay's cost compared with the planner's.

use atamp_compiler::ground::GroundTask;
use atamp_compiler::ir::{Domain, Problem};

use crate::lifted::{costs_agree, validate_lifted};
use crate::plan_file::parse_plan;
use crate::replay::validate;

/// Checks the plan written as `text` with cost `cost`: `Err` says which check failed.
pub fn validate_found(
    task: &GroundTask,
    (domain, problem): (&Domain, &Problem),
    text: &str,
    cost: f64,
) -> Result<(), String> {
    let steps = parse_plan(text).map_err(|error| format!("it does not read back at line {}", error.line))?;
    match validate(task, &steps) {
        Ok(valid) if valid.cost == cost => {}
        other => return Err(format!("on the ground task: {other:?}")),
    }
    match validate_lifted(domain, problem, &steps) {
        Ok(valid) if costs_agree(valid.cost, cost) => Ok(()),
        other => Err(format!("on the lifted domain: {other:?}")),
    }
}
