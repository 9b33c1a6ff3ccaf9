//! One search of one task, run from many starts: refinement replans its task from every state a
//! refined prefix reaches, and a decision solves the same task a hundred times. Heuristics that
//! are the same from every start are built on the first run and kept, so later runs pay only
//! for the search, and search exactly as a freshly built engine would.

use std::sync::Arc;

use atamp_compiler::ground::GroundTask;

use crate::engine::EngineConfig;
use crate::limits::Limits;
use crate::plan::{Outcome, Statistics};
use crate::state::{SearchTask, State};
use crate::{run_engine, SearchSpec};

/// A search spec bound to one ground task, keeping its engine between runs when it may.
pub struct PreparedSearch {
    task: Arc<GroundTask>,
    spec: SearchSpec,
    /// The engine of the last run, when every heuristic of `spec` is the same from every start.
    kept: Option<EngineConfig>,
}

impl PreparedSearch {
    /// The search `spec` on `task`; nothing is built until the first run.
    pub fn new(task: Arc<GroundTask>, spec: SearchSpec) -> PreparedSearch {
        PreparedSearch { task, spec, kept: None }
    }

    /// The task it searches.
    pub fn task(&self) -> &Arc<GroundTask> {
        &self.task
    }

    /// Runs the search from `start`, as [`crate::run_from`] does on the same task and spec.
    pub fn run_from(&mut self, start: &State, limits: &Limits) -> (Outcome, Statistics) {
        let search = SearchTask::new(&self.task);
        let facts = search.basic_facts(start);
        let mut config = match self.kept.take() {
            Some(config) => config,
            None => self.spec.build(&self.task, &facts),
        };
        let result = run_engine(&search, search.state_of(&facts), &mut config, limits);
        if self.spec.same_from_every_start() {
            self.kept = Some(config);
        }
        result
    }
}
