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
mod prepared;
mod space;
pub mod state;
pub mod state_store;
pub mod successor;

pub use config::{describe_components, parse_search, HeuristicSpec, SearchSpec, SpecError};
pub use engine::{EngineConfig, Priority};
pub use evaluator::{CostType, Evaluator};
pub use limits::{Exceeded, Limits};
pub use plan::{Outcome, Plan, Statistics};
pub use prepared::PreparedSearch;
pub use state::{SearchTask, State};

use atamp_compiler::ground::{FactId, GroundTask};

/// Runs the search `spec` describes on `task` from its initial state under `limits`.
pub fn run(task: &GroundTask, spec: &SearchSpec, limits: &Limits) -> (Outcome, Statistics) {
    search_from(&SearchTask::new(task), &task.initial, spec, limits)
}

/// Runs the search `spec` describes on `task` from `start` instead of the task's initial
/// state, under `limits`: the same search as on a copy of the task whose initial facts are
/// `start`'s basic (not derived) facts, without the copy. `start`'s derived facts are
/// recomputed, so they need not be up to date.
pub fn run_from(
    task: &GroundTask,
    start: &State,
    spec: &SearchSpec,
    limits: &Limits,
) -> (Outcome, Statistics) {
    let search = SearchTask::new(task);
    let facts = search.basic_facts(start);
    search_from(&search, &facts, spec, limits)
}

/// The search from the state where exactly `facts` (and what they derive) hold. The
/// heuristics are built for that state too: the landmarks depend on where the search starts.
fn search_from(
    search: &SearchTask<'_>,
    facts: &[FactId],
    spec: &SearchSpec,
    limits: &Limits,
) -> (Outcome, Statistics) {
    let mut config = spec.build(search.task, facts);
    run_engine(search, search.state_of(facts), &mut config, limits)
}

/// Runs the engine `config` from `initial`: lazy or eager, as it says.
fn run_engine(
    search: &SearchTask<'_>,
    initial: State,
    config: &mut EngineConfig,
    limits: &Limits,
) -> (Outcome, Statistics) {
    if config.lazy {
        lazy::lazy_search(search, initial, config, limits)
    } else {
        eager::eager_search(search, initial, config, limits)
    }
}

/// Parses `search` (a component expression or an alias) and runs it: for tests and callers
/// that hold a literal. A bad string is an error.
pub fn solve(task: &GroundTask, search: &str, limits: &Limits) -> Result<(Outcome, Statistics), SpecError> {
    Ok(run(task, &parse_search(search)?, limits))
}
