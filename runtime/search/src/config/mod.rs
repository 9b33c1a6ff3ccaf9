//! Search strings: parsed (`parse`), checked against the registry (`components`) and bound to a
//! [`SearchSpec`], which builds the engine for a task. Errors carry a code, the span in the
//! string, a message and a help line.

mod bind;
pub mod components;
pub mod parse;

use std::ops::Range;

use atamp_compiler::ground::GroundTask;

pub use components::describe_components;

use crate::engine::{EngineConfig, Priority};
use crate::evaluator::{CostType, Evaluator};
use crate::heuristic::{Blind, FfHeuristic, GoalCount, LandmarkCount, LmCut, RelaxedCost};

/// What is wrong with a search string.
#[derive(Clone, Debug, PartialEq)]
pub struct SpecError {
    /// A stable code, `atamp::search::*`.
    pub code: &'static str,
    /// What is wrong.
    pub message: String,
    /// Where, in bytes of the string.
    pub span: Range<usize>,
    /// How to fix it.
    pub help: String,
}

impl SpecError {
    pub(crate) fn new(code: &'static str, message: &str, span: Range<usize>, help: &str) -> SpecError {
        SpecError { code, message: message.to_string(), span, help: help.to_string() }
    }
}

/// A heuristic with its options.
#[derive(Clone, Debug, PartialEq)]
pub enum HeuristicSpec {
    /// `blind()`.
    Blind(CostType),
    /// `goalcount()`.
    GoalCount,
    /// `hmax()`.
    HMax,
    /// `hadd()`.
    HAdd(CostType),
    /// `ff()`.
    Ff(CostType),
    /// `lmcut()`.
    LmCut(CostType),
    /// `lmcount()`.
    LmCount(CostType),
}

impl HeuristicSpec {
    fn build(&self, task: &GroundTask) -> Box<dyn Evaluator> {
        match *self {
            HeuristicSpec::Blind(cost_type) => Box::new(Blind::new(task, cost_type)),
            HeuristicSpec::GoalCount => Box::new(GoalCount::new(task)),
            HeuristicSpec::HMax => Box::new(RelaxedCost::hmax(task)),
            HeuristicSpec::HAdd(cost_type) => Box::new(RelaxedCost::hadd(task, cost_type)),
            HeuristicSpec::Ff(cost_type) => Box::new(FfHeuristic::new(task, cost_type)),
            HeuristicSpec::LmCut(cost_type) => Box::new(LmCut::new(task, cost_type)),
            HeuristicSpec::LmCount(cost_type) => Box::new(LandmarkCount::new(task, cost_type)),
        }
    }
}

/// A whole search, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSpec {
    /// Lazy or eager.
    pub lazy: bool,
    /// How queues are ordered.
    pub priority: Priority,
    /// The heuristics ordering the queues.
    pub open: Vec<HeuristicSpec>,
    /// The heuristics giving preferred operators.
    pub preferred: Vec<HeuristicSpec>,
    /// Turns the preferred queues get ahead on progress.
    pub boost: u64,
    /// Whether closed states are reopened when reached more cheaply.
    pub reopen_closed: bool,
    /// How g counts costs.
    pub cost_type: CostType,
    /// The string it was read from, aliases expanded.
    pub text: String,
}

impl SearchSpec {
    /// The engine for `task`: each distinct heuristic built once, shared by the queues and the
    /// preferred operators that name it.
    pub fn build(&self, task: &GroundTask) -> EngineConfig {
        let mut distinct: Vec<HeuristicSpec> = Vec::new();
        let mut index_of = |spec: &HeuristicSpec| -> usize {
            match distinct.iter().position(|d| d == spec) {
                Some(index) => index,
                None => {
                    distinct.push(spec.clone());
                    distinct.len() - 1
                }
            }
        };
        let open: Vec<usize> = self.open.iter().map(&mut index_of).collect();
        let preferred: Vec<usize> = self.preferred.iter().map(&mut index_of).collect();
        EngineConfig {
            lazy: self.lazy,
            priority: self.priority,
            evaluators: distinct.iter().map(|spec| spec.build(task)).collect(),
            open,
            preferred,
            boost: self.boost,
            reopen_closed: self.reopen_closed,
            cost_type: self.cost_type,
        }
    }

    /// Whether the search returns optimal plans: A* on an admissible heuristic at real costs.
    pub fn is_optimal(&self) -> bool {
        let admissible = |h: &HeuristicSpec| {
            matches!(
                h,
                HeuristicSpec::Blind(CostType::Normal)
                    | HeuristicSpec::HMax
                    | HeuristicSpec::LmCut(CostType::Normal)
            )
        };
        self.priority == Priority::Weighted(1.0)
            && self.reopen_closed
            && self.cost_type == CostType::Normal
            && self.open.iter().all(admissible)
    }
}

/// Reads a search string: an alias or a component expression for an engine.
pub fn parse_search(text: &str) -> Result<SearchSpec, SpecError> {
    let trimmed = text.trim();
    if let Some(alias) = components::alias(trimmed) {
        let mut spec = bind::engine(&parse::parse(alias.expansion)?, alias.expansion)?;
        spec.text = alias.expansion.to_string();
        return Ok(spec);
    }
    let expr = parse::parse(text)?;
    let mut spec = bind::engine(&expr, text)?;
    spec.text = text.to_string();
    Ok(spec)
}
