//! `atamp-search`: classical planning on the compiler's ground task. States are bitsets of
//! facts; derived facts are recomputed from the axioms in every state; successors come from an
//! index of operators by one of their positive preconditions. Engines (eager and lazy
//! best-first, A*, weighted A*) and heuristics are components of a registry, so a search is a
//! string such as `astar(lmcut())` or the alias `lama-first`.

pub mod config;
pub mod eager;
mod engine;
pub mod evaluator;
pub mod heuristic;
pub mod lazy;
pub mod limits;
mod open_list;
pub mod plan;
mod space;
pub mod state;
pub mod state_store;
pub mod successor;

pub use config::{describe_components, parse_search, HeuristicSpec, SearchSpec, SpecError};
pub use engine::{EngineConfig, Priority};
pub use evaluator::{CostType, Evaluator};
pub use limits::{Exceeded, Limits};
pub use plan::{Outcome, Plan, Statistics};
pub use state::{SearchTask, State};

use atamp_compiler::ground::GroundTask;

/// Runs the search `spec` describes on `task` under `limits`.
pub fn run(task: &GroundTask, spec: &SearchSpec, limits: &Limits) -> (Outcome, Statistics) {
    let search = SearchTask::new(task);
    let mut config = spec.build(task, &task.initial);
    let initial = search.initial_state();
    if config.lazy {
        lazy::lazy_search(&search, initial, &mut config, limits)
    } else {
        eager::eager_search(&search, initial, &mut config, limits)
    }
}

/// Parses `search` (a component expression or an alias) and runs it: for tests and callers
/// that hold a literal. A bad string is an error.
pub fn solve(task: &GroundTask, search: &str, limits: &Limits) -> Result<(Outcome, Statistics), SpecError> {
    Ok(run(task, &parse_search(search)?, limits))
}
