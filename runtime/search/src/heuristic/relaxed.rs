//! The delete relaxation of a ground task as unary actions with conjunctive positive
//! preconditions: each (operator, add effect) pair, and each axiom, once per clause of its
//! condition in disjunctive normal form. A negative literal is either dropped or, where the
//! relaxation is built with negations, a fact of its own (Gazen & Knoblock's compilation): true
//! where its fact is false, added by the effects that delete its fact. The goal becomes one more
//! fact, reached by one action per goal clause.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use crate::state::State;

/// Conditions whose normal form would exceed this many clauses keep only the facts every model
/// needs: still a relaxation, just a weaker one.
const MAX_CLAUSES: usize = 64;

/// One relaxed action.
#[derive(Clone, Debug)]
pub struct RelaxedAction {
    /// The operator it comes from, or `None` for an axiom or the goal.
    pub operator: Option<u32>,
    /// Facts that must hold.
    pub precondition: Vec<u32>,
    /// The fact it adds.
    pub add: u32,
    /// Its cost.
    pub cost: f64,
    /// Whether its effect happens whenever its operator is applied (no effect condition).
    pub unconditional: bool,
}

/// The relaxed task.
pub struct RelaxedTask {
    /// The actions.
    pub actions: Vec<RelaxedAction>,
    /// For each fact (and the goal fact), the actions whose precondition has it.
    pub precondition_of: Vec<Vec<u32>>,
    /// The extra fact standing for the goal, after every other: the relaxation has `goal + 1`
    /// facts.
    pub goal: u32,
    /// The negated facts: each task fact whose negation some condition needs, and the relaxed
    /// fact standing for its negation (numbered after the task's facts).
    pub negated: Vec<(FactId, u32)>,
    /// The number of preconditions of each action.
    pub precondition_counts: Vec<u32>,
    /// The actions without preconditions.
    pub unconditional: Vec<u32>,
    /// Every relaxed fact but the goal, in the order an exploration queues those that hold at
    /// its start ([`start_order`]).
    pub start_order: Vec<u32>,
}

/// What a relaxed condition makes of a negative literal: the relaxed fact standing for the
/// negation of each task fact that has one (`None`: the literal is dropped).
type Negations<'a> = &'a [Option<u32>];

/// The clauses of a condition's disjunctive normal form, over positive (relaxed) facts.
fn clauses(condition: &GroundCondition, negations: Negations<'_>) -> Vec<Vec<u32>> {
    match condition {
        GroundCondition::True => vec![Vec::new()],
        GroundCondition::Literal(fact, false) => match negations.get(fact.0 as usize).copied().flatten() {
            Some(negation) => vec![vec![negation]],
            None => vec![Vec::new()],
        },
        GroundCondition::False => Vec::new(),
        GroundCondition::Literal(fact, true) => vec![vec![fact.0]],
        GroundCondition::Or(parts) => {
            let mut out: Vec<Vec<u32>> = parts.iter().flat_map(|part| clauses(part, negations)).collect();
            if out.len() > MAX_CLAUSES {
                out = vec![required(condition, negations)];
            }
            out
        }
        GroundCondition::And(parts) => {
            let mut out = vec![Vec::new()];
            for part in parts {
                let part_clauses = clauses(part, negations);
                let mut next = Vec::with_capacity(out.len() * part_clauses.len());
                for left in &out {
                    for right in &part_clauses {
                        let mut merged = left.clone();
                        merged.extend(right);
                        next.push(merged);
                    }
                }
                if next.len() > MAX_CLAUSES {
                    return vec![required(condition, negations)];
                }
                out = next;
            }
            out
        }
    }
}

/// The positive (relaxed) facts every model of a condition makes true.
fn required(condition: &GroundCondition, negations: Negations<'_>) -> Vec<u32> {
    match condition {
        GroundCondition::Literal(fact, true) => vec![fact.0],
        GroundCondition::Literal(fact, false) => {
            negations.get(fact.0 as usize).copied().flatten().into_iter().collect()
        }
        GroundCondition::And(parts) => parts.iter().flat_map(|part| required(part, negations)).collect(),
        _ => Vec::new(),
    }
}

/// Calls `visit` on the fact of every negative literal of `condition`.
fn negative_literals(condition: &GroundCondition, visit: &mut impl FnMut(FactId)) {
    match condition {
        GroundCondition::Literal(fact, false) => visit(*fact),
        GroundCondition::And(parts) | GroundCondition::Or(parts) => {
            for part in parts {
                negative_literals(part, visit);
            }
        }
        _ => {}
    }
}

/// Per task fact, the relaxed fact standing for its negation: every fact that some
/// precondition, effect condition, axiom body or the goal needs false, except derived facts
/// (no operator deletes those: they are false where their rules fail, which the relaxation
/// cannot follow). Numbered from the task's fact count, in fact order.
fn negation_facts(task: &GroundTask) -> Vec<Option<u32>> {
    let mut needed = vec![false; task.facts.len()];
    let mut mark = |fact: FactId| needed[fact.0 as usize] = true;
    for operator in &task.operators {
        negative_literals(&operator.precondition, &mut mark);
        for effect in &operator.effects {
            negative_literals(&effect.condition, &mut mark);
        }
    }
    for axiom in &task.axioms {
        negative_literals(&axiom.body, &mut mark);
    }
    negative_literals(&task.goal, &mut mark);
    for axiom in &task.axioms {
        needed[axiom.head.0 as usize] = false;
    }
    let mut next = task.facts.len() as u32;
    needed
        .into_iter()
        .map(|needed| {
            needed.then(|| {
                next += 1;
                next - 1
            })
        })
        .collect()
}

impl RelaxedTask {
    /// The relaxation of `task`, negative literals dropped; each operator costs
    /// `cost(operator)`.
    pub fn new(task: &GroundTask, cost: impl Fn(f64) -> f64) -> RelaxedTask {
        RelaxedTask::build(task, cost, &[])
    }

    /// The relaxation of `task`; with `negations`, a negative literal is a fact of its own,
    /// reached by the effects deleting its fact (an operator that needs a fact false then
    /// needs, relaxed, the operator that makes it false, as Fast Downward's relaxation over
    /// finite-domain variables does); without, it is dropped as in [`RelaxedTask::new`]. Each
    /// operator costs `cost(operator)`.
    pub fn of(task: &GroundTask, negations: bool, cost: impl Fn(f64) -> f64) -> RelaxedTask {
        if negations {
            RelaxedTask::build(task, cost, &negation_facts(task))
        } else {
            RelaxedTask::new(task, cost)
        }
    }

    fn build(task: &GroundTask, cost: impl Fn(f64) -> f64, negations: Negations<'_>) -> RelaxedTask {
        let negated: Vec<(FactId, u32)> = negations
            .iter()
            .enumerate()
            .filter_map(|(fact, negation)| negation.map(|negation| (FactId(fact as u32), negation)))
            .collect();
        let goal = (task.facts.len() + negated.len()) as u32;
        let mut actions = Vec::new();
        for (index, operator) in task.operators.iter().enumerate() {
            let pre = clauses(&operator.precondition, negations);
            for effect in &operator.effects {
                // An add reaches its fact; a delete reaches the fact's negation, if it has one.
                let add = match (effect.value, negations.get(effect.fact.0 as usize).copied().flatten()) {
                    (true, _) => effect.fact.0,
                    (false, Some(negation)) => negation,
                    (false, None) => continue,
                };
                let conditions = clauses(&effect.condition, negations);
                for p in &pre {
                    for c in &conditions {
                        let mut precondition = p.clone();
                        precondition.extend(c);
                        precondition.sort_unstable();
                        precondition.dedup();
                        actions.push(RelaxedAction {
                            unconditional: effect.condition == GroundCondition::True,
                            operator: Some(index as u32),
                            precondition,
                            add,
                            cost: cost(operator.cost),
                        });
                    }
                }
            }
        }
        for axiom in &task.axioms {
            for precondition in clauses(&axiom.body, negations) {
                actions.push(RelaxedAction {
                    operator: None,
                    precondition,
                    add: axiom.head.0,
                    cost: 0.0,
                    unconditional: false,
                });
            }
        }
        for precondition in clauses(&task.goal, negations) {
            actions.push(RelaxedAction {
                operator: None,
                precondition,
                add: goal,
                cost: 0.0,
                unconditional: false,
            });
        }
        let mut precondition_of = vec![Vec::new(); goal as usize + 1];
        for (index, action) in actions.iter().enumerate() {
            for fact in &action.precondition {
                precondition_of[*fact as usize].push(index as u32);
            }
        }
        let precondition_counts = actions.iter().map(|a| a.precondition.len() as u32).collect();
        let unconditional =
            (0..actions.len() as u32).filter(|&a| actions[a as usize].precondition.is_empty()).collect();
        let start_order = start_order(task, &negated);
        RelaxedTask {
            actions,
            precondition_of,
            goal,
            negated,
            precondition_counts,
            unconditional,
            start_order,
        }
    }
}

/// The relaxed facts (the task's, then the negations of `negated`) in Fast Downward's order of
/// variables and values (`FiniteDomain::ranks`): the negation of a fact whose variable has no
/// other fact is that variable's second value, as the translator's `NegatedAtom`; facts of
/// variables the translator drops come after, in fact order, and negations it has no value for
/// after those. The exploration queues the facts of its start in this order and takes the last
/// queued first among equally cheap ones, as Fast Downward's bucket queue does, so that its
/// ties, and with them h_FF's relaxed plans, fall as Fast Downward's do: on sokoban p05 this
/// takes `lama-first` from 9,394 expansions to 161 (FD 160).
fn start_order(task: &GroundTask, negated: &[(FactId, u32)]) -> Vec<u32> {
    let fdr = &task.finite_domain;
    let facts = task.facts.len();
    let rank = |fact: usize| fdr.ranks.get(fact).copied().unwrap_or(u32::MAX);
    // (which group, rank within it, relaxed fact)
    let mut keyed: Vec<(u8, u64, u32)> = (0..facts)
        .map(|fact| match rank(fact) {
            u32::MAX => (1, fact as u64, fact as u32),
            r => (0, u64::from(r) * 2, fact as u32),
        })
        .collect();
    for &(fact, negation) in negated {
        let alone = fdr.value_of.get(fact.0 as usize).and_then(|(v, _)| fdr.variables.get(*v as usize));
        let key = match (rank(fact.0 as usize), alone.map(|v| v.facts.len())) {
            // One past its fact's rank, which is that variable's only fact.
            (r, Some(1)) if r != u32::MAX => (0, u64::from(r) * 2 + 1, negation),
            _ => (2, u64::from(negation), negation),
        };
        keyed.push(key);
    }
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, _, fact)| fact).collect()
}

/// The relaxed facts of `negated` (as [`RelaxedTask::negated`] lists them) that hold in
/// `state`: those whose task fact is false there. Every exploration starts from them beside
/// the state's own facts.
pub fn negations_holding<'a>(
    negated: &'a [(FactId, u32)],
    state: &'a State,
) -> impl Iterator<Item = u32> + 'a {
    negated.iter().filter(|(fact, _)| !state.holds(*fact)).map(|&(_, negation)| negation)
}

/// How an action's precondition costs combine: their sum (h_add, under h_FF) or their maximum
/// (h_max).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Aggregation {
    /// The sum of the precondition costs.
    Sum,
    /// The largest precondition cost.
    Max,
}

/// How an exploration breaks ties between equally cheap facts, which decides the best supporter
/// of a fact that two actions reach equally cheaply (the first to reach it keeps it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Ties {
    /// As Fast Downward's bucket queue: the last queued first, a state's facts queued in
    /// Fast Downward's order of variables and values ([`RelaxedTask::start_order`]).
    #[default]
    FastDownward,
    /// The lowest-numbered fact first. The TAMP planner keeps it: its committed evaluations
    /// were planned with it.
    FactNumber,
}

impl Ties {
    /// The ties `fd_ties` asks for.
    pub fn of(fd_ties: bool) -> Ties {
        if fd_ties {
            Ties::FastDownward
        } else {
            Ties::FactNumber
        }
    }
}

/// The costs of reaching every fact from a state in the relaxation, and the action that
/// reached each one most cheaply; its buffers are reused from one state to the next.
#[derive(Default)]
pub struct Exploration {
    /// The cost of each fact (and, last, of the goal); infinite when unreachable.
    pub cost: Vec<f64>,
    /// The best supporter of each fact, if it was reached by an action.
    pub supporter: Vec<Option<u32>>,
    /// Each action's counters, together so that touching an action touches one cache line.
    counters: Vec<Counter>,
    run: u32,
    queue: BinaryHeap<Entry>,
    /// How many facts the current run has queued.
    queued: u32,
    ties: Ties,
}

/// What a run keeps per action. `stamp` is the run in which the counters were last reset:
/// they are reset when the action is first touched in a run, so a run costs what it touches,
/// not the task's size.
#[derive(Clone, Copy, Default)]
struct Counter {
    stamp: u32,
    remaining: u32,
    accumulated: f64,
}

/// A queue entry: a fact's cost, its place among equally cheap ones (the greater first), and the
/// fact; ordered cheapest first.
#[derive(PartialEq)]
struct Entry(f64, u32, u32);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Entry) -> Ordering {
        other.0.total_cmp(&self.0).then_with(|| self.1.cmp(&other.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Entry) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Exploration {
    /// An exploration that breaks ties as `ties` says.
    pub fn new(ties: Ties) -> Exploration {
        Exploration { ties, ..Exploration::default() }
    }

    /// Explores `task` from `state` with generalised Dijkstra, until the goal fact is settled or
    /// nothing more is reachable.
    pub fn run(&mut self, task: &RelaxedTask, state: &State, aggregation: Aggregation) {
        let facts = task.goal as usize;
        self.cost.clear();
        self.cost.resize(facts + 1, f64::INFINITY);
        self.supporter.clear();
        self.supporter.resize(facts + 1, None);
        if self.counters.len() != task.actions.len() || self.run == u32::MAX {
            self.counters = vec![Counter::default(); task.actions.len()];
            self.run = 0;
        }
        self.run += 1;
        self.queue.clear();
        self.queued = 0;
        let task_facts = task.goal as usize - task.negated.len();
        for &fact in &task.start_order {
            let holds = match (fact as usize).checked_sub(task_facts) {
                None => state.holds(FactId(fact)),
                Some(negation) => !state.holds(task.negated[negation].0),
            };
            if holds {
                self.cost[fact as usize] = 0.0;
                self.push(0.0, fact);
            }
        }
        for &index in &task.unconditional {
            let action = &task.actions[index as usize];
            if action.cost < self.cost[action.add as usize] {
                self.cost[action.add as usize] = action.cost;
                self.supporter[action.add as usize] = Some(index);
                self.push(action.cost, action.add);
            }
        }
        while let Some(Entry(c, _, fact)) = self.queue.pop() {
            if c > self.cost[fact as usize] {
                continue;
            }
            if fact == task.goal {
                break;
            }
            for &a in &task.precondition_of[fact as usize] {
                let a = a as usize;
                let counter = &mut self.counters[a];
                if counter.stamp != self.run {
                    *counter =
                        Counter { stamp: self.run, remaining: task.precondition_counts[a], accumulated: 0.0 };
                }
                counter.remaining -= 1;
                counter.accumulated = match aggregation {
                    Aggregation::Sum => counter.accumulated + c,
                    Aggregation::Max => counter.accumulated.max(c),
                };
                if counter.remaining == 0 {
                    let accumulated = counter.accumulated;
                    let action = &task.actions[a];
                    let reached = accumulated + action.cost;
                    if reached < self.cost[action.add as usize] {
                        self.cost[action.add as usize] = reached;
                        self.supporter[action.add as usize] = Some(a as u32);
                        self.push(reached, action.add);
                    }
                }
            }
        }
    }

    fn push(&mut self, cost: f64, fact: u32) {
        let place = match self.ties {
            Ties::FastDownward => self.queued,
            Ties::FactNumber => u32::MAX - fact,
        };
        self.queue.push(Entry(cost, place, fact));
        self.queued += 1;
    }

    /// The cost of the goal found by the last run.
    pub fn goal_cost(&self) -> f64 {
        self.cost.last().copied().unwrap_or(f64::INFINITY)
    }
}
