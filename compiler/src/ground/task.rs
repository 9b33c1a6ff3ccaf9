//! The ground task: facts, operators with preconditions, conditional effects and costs, axioms
//! and the goal, over objects only. What the classical planner searches.

use serde::{Deserialize, Serialize};

use crate::ir::{Expression, ObjectId, PredicateId, ValueType};

/// Index of a fact in [`GroundTask::facts`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct FactId(pub u32);

/// A ground atom that may change: a fluent, a derived predicate, or a geometric test.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Fact {
    /// The predicate.
    pub predicate: PredicateId,
    /// Its arguments.
    pub arguments: Vec<ObjectId>,
}

/// A condition over facts, in negation normal form, with static facts folded away.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum GroundCondition {
    /// Always true.
    True,
    /// Never true.
    False,
    /// The fact holds (`true`) or does not (`false`).
    Literal(FactId, bool),
    /// All of them.
    And(Vec<GroundCondition>),
    /// Any of them.
    Or(Vec<GroundCondition>),
}

impl GroundCondition {
    /// The literals of a conjunction of literals, or `None` for a condition with `or` in it.
    pub fn as_literals(&self) -> Option<Vec<(FactId, bool)>> {
        match self {
            GroundCondition::True => Some(Vec::new()),
            GroundCondition::Literal(fact, value) => Some(vec![(*fact, *value)]),
            GroundCondition::And(parts) => {
                let mut out = Vec::new();
                for part in parts {
                    out.extend(part.as_literals()?);
                }
                Some(out)
            }
            GroundCondition::False | GroundCondition::Or(_) => None,
        }
    }
}

/// One ground effect: when `condition` holds in the state the operator is applied in, the fact
/// becomes `value`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct GroundEffect {
    /// When it applies.
    pub condition: GroundCondition,
    /// The fact it sets.
    pub fact: FactId,
    /// Whether the fact becomes true (an add) or false (a delete).
    pub value: bool,
}

/// A ground action.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Operator {
    /// The action's index in its domain.
    pub action: u32,
    /// Its name, e.g. `drive t1 a b` (lower-cased, PDDL plan style without parentheses).
    pub name: String,
    /// The objects bound to its discrete parameters, in parameter order (continuous ones are
    /// left out).
    pub arguments: Vec<ObjectId>,
    /// Its continuous parameters: slot and type, bound by refinement.
    pub continuous: Vec<(u32, ValueType)>,
    /// The precondition.
    pub precondition: GroundCondition,
    /// The effects on facts.
    pub effects: Vec<GroundEffect>,
    /// The cost, when it is a number once static functions are known.
    pub cost: f64,
    /// A cost that refinement computes (it uses continuous values or stdlib calls), with the
    /// discrete parameters substituted; `cost` is then its optimistic value, 0.
    pub deferred_cost: Option<Expression>,
}

/// A ground rule of a derived predicate.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct GroundAxiom {
    /// The derived fact.
    pub head: FactId,
    /// When it holds.
    pub body: GroundCondition,
}

/// A whole ground task.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundTask {
    /// The facts, in the order they were reached.
    pub facts: Vec<Fact>,
    /// The facts true in the initial state.
    pub initial: Vec<FactId>,
    /// The operators, in a deterministic order (action, then binding).
    pub operators: Vec<Operator>,
    /// The rules of derived facts.
    pub axioms: Vec<GroundAxiom>,
    /// The goal.
    pub goal: GroundCondition,
    /// Whether the goal can be reached even ignoring deletes; `false` proves the task
    /// unsolvable.
    pub goal_relaxed_reachable: bool,
    /// The same task's finite-domain (SAS+) variables: which facts are mutually exclusive, as
    /// invariant synthesis on the lifted domain proved.
    pub finite_domain: crate::fdr::FiniteDomain,
}
