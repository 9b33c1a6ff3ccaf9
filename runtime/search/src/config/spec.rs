//! What a bound search string is: a [`SearchSpec`] (the engine's shape) over [`HeuristicSpec`]s
//! (each a heuristic's bound options), and how a spec builds the engine for a task.

use std::any::Any;
use std::fmt;
use std::sync::Arc;

use atamp_compiler::ground::{FactId, GroundTask};

use crate::engine::{EngineConfig, Priority};
use crate::evaluator::{CostType, Evaluator};

/// Equality between values of any type, so that two heuristics' options compare even when
/// their types differ (they are then unequal).
pub trait AnyEq: Any {
    /// The value as `Any`, to compare with.
    fn as_any(&self) -> &dyn Any;
    /// Whether `other` is a value of this type equal to this one.
    fn eq_any(&self, other: &dyn Any) -> bool;
}

impl<T: Any + PartialEq> AnyEq for T {
    fn as_any(&self) -> &dyn Any {
        self
    }

    fn eq_any(&self, other: &dyn Any) -> bool {
        other.downcast_ref::<T>().is_some_and(|other| self == other)
    }
}

/// A heuristic's options, bound: each heuristic's file implements it for its options type, next
/// to its descriptor, so building and admissibility live with the heuristic.
pub trait HeuristicOptions: AnyEq + fmt::Debug + Send + Sync {
    /// The evaluator for `task`, searching from the state where the facts `initial` hold (the
    /// landmarks depend on it).
    fn build(&self, task: &GroundTask, initial: &[FactId]) -> Box<dyn Evaluator>;

    /// Whether the heuristic never overestimates with these options, so that A* with it
    /// returns optimal plans.
    fn admissible(&self) -> bool;

    /// Whether an evaluator built with these options is the same from every start and keeps
    /// nothing from one search to the next (its buffers are refilled for every state), so that
    /// one built evaluator may serve every search of its task. Heuristics built for their start
    /// or told how states are reached (the landmark count) are not.
    fn same_from_every_start(&self) -> bool {
        false
    }
}

/// A heuristic with its options: the component's name and its bound options.
#[derive(Clone, Debug)]
pub struct HeuristicSpec {
    name: &'static str,
    options: Arc<dyn HeuristicOptions>,
}

impl HeuristicSpec {
    /// The heuristic `name` (a component's canonical name) with `options`.
    pub fn new(name: &'static str, options: impl HeuristicOptions) -> HeuristicSpec {
        HeuristicSpec { name, options: Arc::new(options) }
    }

    /// The component's name.
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Whether the heuristic never overestimates, as its descriptor says.
    pub fn is_admissible(&self) -> bool {
        self.options.admissible()
    }

    /// Whether one evaluator of it may serve every search of a task, whatever the start.
    pub fn same_from_every_start(&self) -> bool {
        self.options.same_from_every_start()
    }

    /// The evaluator for `task`, searching from the facts `initial`.
    pub fn build(&self, task: &GroundTask, initial: &[FactId]) -> Box<dyn Evaluator> {
        self.options.build(task, initial)
    }
}

impl PartialEq for HeuristicSpec {
    fn eq(&self, other: &HeuristicSpec) -> bool {
        self.name == other.name && (*self.options).eq_any((*other.options).as_any())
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
    /// The engine for `task`, searching from the facts `initial`: each distinct heuristic built
    /// once, shared by the queues and the preferred operators that name it.
    pub fn build(&self, task: &GroundTask, initial: &[FactId]) -> EngineConfig {
        let mut distinct: Vec<&HeuristicSpec> = Vec::new();
        let open: Vec<usize> = self.open.iter().map(|spec| index_in(&mut distinct, spec)).collect();
        let preferred: Vec<usize> = self.preferred.iter().map(|spec| index_in(&mut distinct, spec)).collect();
        EngineConfig {
            lazy: self.lazy,
            priority: self.priority,
            evaluators: distinct.iter().map(|spec| spec.build(task, initial)).collect(),
            open,
            preferred,
            boost: self.boost,
            reopen_closed: self.reopen_closed,
            cost_type: self.cost_type,
        }
    }

    /// Whether an engine built by [`SearchSpec::build`] may run again from another start of the
    /// same task and search exactly as a fresh one: every heuristic it names is the same from
    /// every start.
    pub fn same_from_every_start(&self) -> bool {
        self.open.iter().chain(&self.preferred).all(HeuristicSpec::same_from_every_start)
    }

    /// Whether the search returns optimal plans: A* (weight 1, reopening, real costs) on
    /// heuristics whose descriptors say they are admissible.
    pub fn is_optimal(&self) -> bool {
        self.priority == Priority::Weighted(1.0)
            && self.reopen_closed
            && self.cost_type == CostType::Normal
            && self.open.iter().all(HeuristicSpec::is_admissible)
    }
}

/// The index of `spec` in `distinct`, pushed there if new.
fn index_in<'s>(distinct: &mut Vec<&'s HeuristicSpec>, spec: &'s HeuristicSpec) -> usize {
    match distinct.iter().position(|d| *d == spec) {
        Some(index) => index,
        None => {
            distinct.push(spec);
            distinct.len() - 1
        }
    }
}
