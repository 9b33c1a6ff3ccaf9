//! The heuristics of the relaxation's cost of reaching the goal, and the trivial ones: blind (0
//! on goals, the cheapest operator's cost elsewhere), goal count, h_max (Bonet & Geffner 2001,
//! admissible: the costliest precondition chain to the goal) and h_add (the sum of the
//! precondition costs, informative but not admissible).

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use super::relaxed::{Aggregation, Exploration, RelaxedTask, Ties};
use crate::config::descriptor::Component;
use crate::config::options::{COST_TYPE, FD_TIES, NEGATIONS};
use crate::config::HeuristicOptions;
use crate::evaluator::{CostType, Evaluator};
use crate::state::{holds, State};

/// `blind(cost_type)`.
pub const BLIND: Component = Component::heuristic(
    "blind",
    "0 on goal states, the cheapest operator's cost elsewhere (admissible)",
    &[COST_TYPE],
    |arguments| {
        let cost_type = arguments.take(&COST_TYPE)?;
        Ok(arguments.heuristic(BlindOptions { cost_type }))
    },
);

/// `goalcount()`.
pub const GOALCOUNT: Component =
    Component::heuristic("goalcount", "the number of goal literals that do not hold", &[], |arguments| {
        Ok(arguments.heuristic(GoalCountOptions))
    })
    .also(&["goal_count"]);

/// `hmax(negations, fd_ties)`.
pub const HMAX: Component = Component::heuristic(
    "hmax",
    "h_max: the costliest precondition chain to the goal in the delete relaxation (admissible)",
    &[NEGATIONS, FD_TIES],
    |arguments| {
        let negations = arguments.take(&NEGATIONS)?;
        let ties = Ties::of(arguments.take(&FD_TIES)?);
        Ok(arguments.heuristic(HMaxOptions { negations, ties }))
    },
);

/// `hadd(cost_type, negations, fd_ties)`.
pub const HADD: Component = Component::heuristic(
    "hadd",
    "h_add: the summed precondition costs to the goal in the delete relaxation",
    &[COST_TYPE, NEGATIONS, FD_TIES],
    |arguments| {
        let cost_type = arguments.take(&COST_TYPE)?;
        let negations = arguments.take(&NEGATIONS)?;
        let ties = Ties::of(arguments.take(&FD_TIES)?);
        Ok(arguments.heuristic(HAddOptions { cost_type, negations, ties }))
    },
)
.also(&["add"]);

/// The options of `blind()`.
#[derive(Debug, PartialEq)]
pub struct BlindOptions {
    /// How the cheapest operator's cost counts.
    pub cost_type: CostType,
}

impl HeuristicOptions for BlindOptions {
    fn build(&self, task: &GroundTask, _initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(Blind::new(task, self.cost_type))
    }

    // At other costs than the task's, the cheapest operator may cost more than any real plan.
    fn admissible(&self) -> bool {
        self.cost_type == CostType::Normal
    }

    // Built from the task alone; every evaluation refills its buffers.
    fn same_from_every_start(&self) -> bool {
        true
    }
}

/// The options of `goalcount()`: none.
#[derive(Debug, PartialEq)]
pub struct GoalCountOptions;

impl HeuristicOptions for GoalCountOptions {
    fn build(&self, task: &GroundTask, _initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(GoalCount::new(task))
    }

    // One operator may achieve several goals, and costs are ignored.
    fn admissible(&self) -> bool {
        false
    }

    // Built from the task alone; every evaluation refills its buffers.
    fn same_from_every_start(&self) -> bool {
        true
    }
}

/// The options of `hmax()` (it always counts the task's costs).
#[derive(Debug, PartialEq)]
pub struct HMaxOptions {
    /// Whether needed negative literals are reached by deletes (or dropped).
    pub negations: bool,
    /// How the exploration breaks ties.
    pub ties: Ties,
}

impl HeuristicOptions for HMaxOptions {
    fn build(&self, task: &GroundTask, _initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(
            RelaxedCost::new(task, Aggregation::Max, CostType::Normal, self.negations)
                .breaking_ties(self.ties),
        )
    }

    fn admissible(&self) -> bool {
        true
    }

    // Built from the task alone; every evaluation refills its buffers.
    fn same_from_every_start(&self) -> bool {
        true
    }
}

/// The options of `hadd()`.
#[derive(Debug, PartialEq)]
pub struct HAddOptions {
    /// How precondition costs count.
    pub cost_type: CostType,
    /// Whether needed negative literals are reached by deletes (or dropped).
    pub negations: bool,
    /// How the exploration breaks ties.
    pub ties: Ties,
}

impl HeuristicOptions for HAddOptions {
    fn build(&self, task: &GroundTask, _initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(
            RelaxedCost::new(task, Aggregation::Sum, self.cost_type, self.negations).breaking_ties(self.ties),
        )
    }

    // Summing counts shared subgoals more than once.
    fn admissible(&self) -> bool {
        false
    }

    // Built from the task alone; every evaluation refills its buffers.
    fn same_from_every_start(&self) -> bool {
        true
    }
}

/// 0 on goal states, the cheapest operator's cost elsewhere: A* with it is uniform-cost search.
pub struct Blind {
    goal: GroundCondition,
    cheapest: f64,
}

impl Blind {
    /// Blind search's heuristic for `task`.
    pub fn new(task: &GroundTask, cost_type: CostType) -> Blind {
        let cheapest = task.operators.iter().map(|o| cost_type.adjust(o.cost)).fold(f64::INFINITY, f64::min);
        Blind { goal: task.goal.clone(), cheapest: if cheapest.is_finite() { cheapest } else { 0.0 } }
    }
}

impl Evaluator for Blind {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        Some(if holds(&self.goal, state) { 0.0 } else { self.cheapest })
    }
}

/// The number of goal literals that do not hold (not admissible with costs, nor with
/// disjunctive goals; for guidance only).
pub struct GoalCount {
    literals: Vec<(FactId, bool)>,
}

impl GoalCount {
    /// The goal count of `task`; a goal with `or` counts its top-level literals only.
    pub fn new(task: &GroundTask) -> GoalCount {
        fn collect(condition: &GroundCondition, out: &mut Vec<(FactId, bool)>) {
            match condition {
                GroundCondition::Literal(fact, value) => out.push((*fact, *value)),
                GroundCondition::And(parts) => parts.iter().for_each(|p| collect(p, out)),
                _ => {}
            }
        }
        let mut literals = Vec::new();
        collect(&task.goal, &mut literals);
        GoalCount { literals }
    }
}

impl Evaluator for GoalCount {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        Some(self.literals.iter().filter(|(fact, value)| state.holds(*fact) != *value).count() as f64)
    }
}

/// The cost of the goal in the delete relaxation, combining precondition costs by `max`
/// (h_max) or by sum (h_add).
pub struct RelaxedCost {
    relaxed: RelaxedTask,
    exploration: Exploration,
    aggregation: Aggregation,
}

impl RelaxedCost {
    /// h_max for `task`, at the task's real costs: admissible. Needed negative literals are
    /// reached by deletes, as with every constructor here but [`RelaxedCost::new`]'s `false`.
    pub fn hmax(task: &GroundTask) -> RelaxedCost {
        RelaxedCost::new(task, Aggregation::Max, CostType::Normal, true)
    }

    /// h_add for `task`, counting costs as `cost_type` says.
    pub fn hadd(task: &GroundTask, cost_type: CostType) -> RelaxedCost {
        RelaxedCost::new(task, Aggregation::Sum, cost_type, true)
    }

    /// The relaxed cost combining preconditions by `aggregation`, counting costs as
    /// `cost_type` says; `negations` says whether needed negative literals are reached by
    /// deletes or dropped.
    pub fn new(
        task: &GroundTask,
        aggregation: Aggregation,
        cost_type: CostType,
        negations: bool,
    ) -> RelaxedCost {
        RelaxedCost {
            relaxed: RelaxedTask::of(task, negations, |c| cost_type.adjust(c)),
            exploration: Exploration::default(),
            aggregation,
        }
    }
}

impl RelaxedCost {
    /// The same heuristic, its exploration breaking ties as `ties` says.
    pub fn breaking_ties(mut self, ties: Ties) -> RelaxedCost {
        self.exploration = Exploration::new(ties);
        self
    }
}

impl Evaluator for RelaxedCost {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        self.exploration.run(&self.relaxed, state, self.aggregation);
        let cost = self.exploration.goal_cost();
        cost.is_finite().then_some(cost)
    }
}
