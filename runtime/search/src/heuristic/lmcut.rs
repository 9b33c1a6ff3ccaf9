//! LM-cut (Helmert & Domshlak 2009), admissible, with conditional effects and axioms. The
//! relaxation is the one h_max uses (a unary action per operator, effect and precondition
//! clause), with an operator's actions that share a precondition grouped into one node. Each round computes h_max with the current costs, picks for every action the
//! precondition fact of highest cost (its supporter), grows the goal zone backwards through
//! zero-cost actions, and cuts the actions that enter the zone from the facts reachable without
//! it. Costs live on operators, not on unary actions: the cut's operators form a disjunctive
//! action landmark (some operator of it must be applied with the effect's condition true), so
//! each operator in the cut pays the landmark's cost once, however many of its effects cross.
//! That is what keeps conditional effects admissible, where Fast Downward's LM-cut refuses them.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use atamp_compiler::ground::{FactId, GroundTask};

use super::relaxed::{negations_holding, RelaxedTask};
use crate::config::descriptor::Component;
use crate::config::options::{COST_TYPE, NEGATIONS};
use crate::config::HeuristicOptions;
use crate::engine::priority;
use crate::evaluator::{CostType, Evaluator};
use crate::state::State;

/// `lmcut(cost_type, negations)`.
pub const LMCUT: Component = Component::heuristic(
    "lmcut",
    "LM-cut: a cost partitioning over disjunctive action landmarks from h_max cuts (admissible \
     with cost_type=normal; conditional effects and axioms supported)",
    &[COST_TYPE, NEGATIONS],
    |arguments| {
        let cost_type = arguments.take(&COST_TYPE)?;
        let negations = arguments.take(&NEGATIONS)?;
        Ok(arguments.heuristic(LmCutOptions { cost_type, negations }))
    },
);

/// The options of `lmcut()`.
#[derive(Debug, PartialEq)]
pub struct LmCutOptions {
    /// How the landmarks' operators count.
    pub cost_type: CostType,
    /// Whether needed negative literals are reached by deletes (or dropped).
    pub negations: bool,
}

impl HeuristicOptions for LmCutOptions {
    fn build(&self, task: &GroundTask, _initial: &[FactId]) -> Box<dyn Evaluator> {
        Box::new(LmCut::with(task, self.cost_type, self.negations))
    }

    // Admissible for the costs it counts; only the task's own costs make A*'s plans optimal.
    fn admissible(&self) -> bool {
        self.cost_type == CostType::Normal
    }

    // Built from the task alone; every evaluation refills its buffers.
    fn same_from_every_start(&self) -> bool {
        true
    }
}

/// Costs below this are zero: guards against rounding in fractional costs.
const EPSILON: f64 = 1e-9;

/// Facts by cost, cheapest first and, among equal costs, the last pushed first (as Fast
/// Downward's bucket queue): which of equally costly preconditions becomes an action's
/// supporter decides the cuts, and this order gives Fast Downward's values.
#[derive(Default)]
struct CostQueue {
    heap: BinaryHeap<(Reverse<u64>, u32, u32)>,
    pushed: u32,
}

impl CostQueue {
    fn push(&mut self, key: u64, fact: u32) {
        self.pushed += 1;
        self.heap.push((Reverse(key), self.pushed, fact));
    }

    fn clear(&mut self) {
        self.heap.clear();
        self.pushed = 0;
    }

    fn pop(&mut self) -> Option<(u64, u32)> {
        self.heap.pop().map(|(Reverse(key), _, fact)| (key, fact))
    }
}

/// A relaxed operator: the unary actions of one operator that share a precondition clause and
/// conditionality, as one node with all their effects, so that h_max and the cut search visit
/// it once (Fast Downward's relaxed operators; an operator's conditional effects and other
/// precondition clauses make nodes of their own).
struct Node {
    operator: Option<u32>,
    precondition: Vec<u32>,
    effects: Vec<u32>,
    /// Whether its effects happen whenever the operator is applied.
    unconditional: bool,
}

/// The relaxation LM-cut works on: the delete relaxation's unary actions grouped into nodes.
struct Relaxation {
    actions: Vec<Node>,
    precondition_of: Vec<Vec<u32>>,
    precondition_counts: Vec<u32>,
    /// The nodes without preconditions.
    unconditional: Vec<u32>,
    /// The task facts whose negation has a relaxed fact, with that fact.
    negated: Vec<(FactId, u32)>,
    goal: u32,
}

impl Relaxation {
    /// Groups the unary actions of `relaxed`, which come operator by operator.
    fn new(relaxed: RelaxedTask) -> Relaxation {
        let mut actions: Vec<Node> = Vec::new();
        // The nodes of the operator being grouped: an operator has a handful of effects, so a
        // linear scan beats hashing precondition lists.
        let mut of_operator: Vec<u32> = Vec::new();
        for action in relaxed.actions {
            if action.operator.is_none() || actions.last().is_none_or(|last| last.operator != action.operator)
            {
                of_operator.clear();
            }
            let same = of_operator.iter().copied().find(|&node| {
                let node = &actions[node as usize];
                node.unconditional == action.unconditional && node.precondition == action.precondition
            });
            match same {
                Some(node) => {
                    let effects = &mut actions[node as usize].effects;
                    if !effects.contains(&action.add) {
                        effects.push(action.add);
                    }
                }
                None => {
                    of_operator.push(actions.len() as u32);
                    actions.push(Node {
                        operator: action.operator,
                        precondition: action.precondition,
                        effects: vec![action.add],
                        unconditional: action.unconditional,
                    });
                }
            }
        }
        let mut precondition_of = vec![Vec::new(); relaxed.goal as usize + 1];
        for (node, action) in actions.iter().enumerate() {
            for &fact in &action.precondition {
                precondition_of[fact as usize].push(node as u32);
            }
        }
        Relaxation {
            precondition_counts: actions.iter().map(|a| a.precondition.len() as u32).collect(),
            unconditional: (0..actions.len() as u32)
                .filter(|&a| actions[a as usize].precondition.is_empty())
                .collect(),
            precondition_of,
            actions,
            negated: relaxed.negated,
            goal: relaxed.goal,
        }
    }
}

/// The LM-cut heuristic.
pub struct LmCut {
    relaxed: Relaxation,
    /// For each fact, the actions adding it.
    achievers: Vec<Vec<u32>>,
    operator_costs: Vec<f64>,
    // Buffers of one evaluation.
    remaining_cost: Vec<f64>,
    cost: Vec<f64>,
    supporter: Vec<Option<u32>>,
    /// The h_max cost of each action's supporter (0 without preconditions).
    supporter_cost: Vec<f64>,
    /// The relaxed actions of each operator: a cut lowers the cost of all of them.
    operator_actions: Vec<Vec<u32>>,
    unsatisfied: Vec<u32>,
    in_goal_zone: Vec<bool>,
    reached: Vec<bool>,
    reduced: Vec<bool>,
    /// Operators with an unconditional effect in the goal zone: applying one always enters the
    /// zone, so the cut search follows none of their other effects (as Fast Downward's LM-cut
    /// treats an operator with any effect in the zone).
    enters_zone: Vec<bool>,
    entering: Vec<u32>,
    /// Whether each fact is on the goal zone's border, valid in round `border_round`.
    border: Vec<bool>,
    border_round: Vec<u32>,
    round: u32,
    cut: Vec<u32>,
    /// The queue and stack of the explorations, kept so a round allocates nothing.
    queue: CostQueue,
    stack: Vec<u32>,
}

impl LmCut {
    /// LM-cut for `task`, at its costs counted as `cost_type` says, with needed negative
    /// literals reached by deletes.
    pub fn new(task: &GroundTask, cost_type: CostType) -> LmCut {
        LmCut::with(task, cost_type, true)
    }

    /// LM-cut for `task`, at its costs counted as `cost_type` says; `negations` says whether
    /// needed negative literals are reached by deletes or dropped.
    pub fn with(task: &GroundTask, cost_type: CostType, negations: bool) -> LmCut {
        let relaxed = Relaxation::new(RelaxedTask::of(task, negations, |c| cost_type.adjust(c)));
        let mut achievers = vec![Vec::new(); relaxed.goal as usize + 1];
        for (index, action) in relaxed.actions.iter().enumerate() {
            for &add in &action.effects {
                achievers[add as usize].push(index as u32);
            }
        }
        let facts = relaxed.goal as usize + 1;
        let mut operator_actions = vec![Vec::new(); task.operators.len()];
        for (index, action) in relaxed.actions.iter().enumerate() {
            if let Some(operator) = action.operator {
                operator_actions[operator as usize].push(index as u32);
            }
        }
        LmCut {
            supporter_cost: vec![0.0; relaxed.actions.len()],
            operator_actions,
            achievers,
            operator_costs: task.operators.iter().map(|o| cost_type.adjust(o.cost)).collect(),
            remaining_cost: Vec::new(),
            cost: vec![f64::INFINITY; facts],
            supporter: vec![None; relaxed.actions.len()],
            unsatisfied: Vec::new(),
            in_goal_zone: vec![false; facts],
            reached: vec![false; facts],
            reduced: vec![false; task.operators.len()],
            enters_zone: vec![false; task.operators.len()],
            border: vec![false; facts],
            border_round: vec![0; facts],
            round: 0,
            entering: Vec::new(),
            cut: Vec::new(),
            queue: CostQueue::default(),
            stack: Vec::new(),
            relaxed,
        }
    }

    /// The current cost of relaxed action `action`: its operator's remaining cost, or 0 for an
    /// axiom or the goal.
    fn action_cost(&self, action: u32) -> f64 {
        self.relaxed.actions[action as usize].operator.map_or(0.0, |o| self.remaining_cost[o as usize])
    }

    /// h_max from `state` with the remaining costs; records each action's supporter (the
    /// precondition reached last, so of the highest cost), `None` for actions without
    /// preconditions.
    fn hmax(&mut self, state: &State) {
        self.cost.fill(f64::INFINITY);
        self.supporter.fill(None);
        self.supporter_cost.fill(0.0);
        self.unsatisfied.clear();
        self.unsatisfied.extend_from_slice(&self.relaxed.precondition_counts);
        let mut queue = std::mem::take(&mut self.queue);
        queue.clear();
        for fact in state.facts() {
            if let Some(cost) = self.cost.get_mut(fact.0 as usize) {
                *cost = 0.0;
                queue.push(0, fact.0);
            }
        }
        for negation in negations_holding(&self.relaxed.negated, state) {
            self.cost[negation as usize] = 0.0;
            queue.push(0, negation);
        }
        for index in 0..self.relaxed.unconditional.len() {
            let action = self.relaxed.unconditional[index];
            self.lower(action, self.action_cost(action), &mut queue);
        }
        while let Some((key, fact)) = queue.pop() {
            let value = self.cost[fact as usize];
            if key > priority(value) {
                continue;
            }
            for index in 0..self.relaxed.precondition_of[fact as usize].len() {
                let action = self.relaxed.precondition_of[fact as usize][index];
                let left = &mut self.unsatisfied[action as usize];
                *left -= 1;
                if *left == 0 {
                    self.supporter[action as usize] = Some(fact);
                    self.supporter_cost[action as usize] = value;
                    self.lower(action, value + self.action_cost(action), &mut queue);
                }
            }
        }
        self.queue = queue;
    }

    /// Brings h_max up to date after the cut's operators got cheaper (Fast Downward's
    /// incremental exploration): the effects of their actions may get cheaper, and from there
    /// every action supported by a fact that got cheaper picks its costliest precondition
    /// again. Costs only fall, so propagating the decreases is exact.
    fn hmax_after_cut(&mut self, reduced: &[u32]) {
        let mut queue = std::mem::take(&mut self.queue);
        queue.clear();
        for &operator in reduced {
            for index in 0..self.operator_actions[operator as usize].len() {
                let action = self.operator_actions[operator as usize][index];
                if !self.enabled(action) {
                    continue;
                }
                let target = self.supporter_cost[action as usize] + self.action_cost(action);
                self.lower(action, target, &mut queue);
            }
        }
        while let Some((key, fact)) = queue.pop() {
            let value = self.cost[fact as usize];
            if key > priority(value) {
                continue;
            }
            for index in 0..self.relaxed.precondition_of[fact as usize].len() {
                let action = self.relaxed.precondition_of[fact as usize][index];
                if self.supporter[action as usize] != Some(fact)
                    || self.supporter_cost[action as usize] <= value
                {
                    continue;
                }
                // The supporter got cheaper: the costliest precondition may now be another.
                let (mut best, mut best_cost) = (fact, value);
                for &p in &self.relaxed.actions[action as usize].precondition {
                    if self.cost[p as usize] > best_cost {
                        (best, best_cost) = (p, self.cost[p as usize]);
                    }
                }
                self.supporter[action as usize] = Some(best);
                self.supporter_cost[action as usize] = best_cost;
                self.lower(action, best_cost + self.action_cost(action), &mut queue);
            }
        }
        self.queue = queue;
    }

    /// Lowers the cost of each effect of `action` to `target` where that is cheaper.
    fn lower(&mut self, action: u32, target: f64, queue: &mut CostQueue) {
        for index in 0..self.relaxed.actions[action as usize].effects.len() {
            let add = self.relaxed.actions[action as usize].effects[index] as usize;
            if target < self.cost[add] {
                self.cost[add] = target;
                queue.push(priority(target), add as u32);
            }
        }
    }

    /// Whether every precondition of `action` was reached by the last h_max.
    fn enabled(&self, action: u32) -> bool {
        self.unsatisfied[action as usize] == 0
    }

    /// Marks the goal zone: the goal and, backwards, the supporters of zero-cost achievers.
    fn mark_goal_zone(&mut self) {
        self.in_goal_zone.fill(false);
        for operator in self.entering.drain(..) {
            self.enters_zone[operator as usize] = false;
        }
        let mut stack = std::mem::take(&mut self.stack);
        stack.clear();
        stack.push(self.relaxed.goal);
        self.in_goal_zone[self.relaxed.goal as usize] = true;
        while let Some(fact) = stack.pop() {
            for index in 0..self.achievers[fact as usize].len() {
                let action = self.achievers[fact as usize][index];
                let relaxed = &self.relaxed.actions[action as usize];
                if let (true, Some(operator)) = (relaxed.unconditional, relaxed.operator) {
                    if !std::mem::replace(&mut self.enters_zone[operator as usize], true) {
                        self.entering.push(operator);
                    }
                }
                if !self.enabled(action) || self.action_cost(action) > EPSILON {
                    continue;
                }
                self.break_supporter_ties(action);
                if let Some(supporter) = self.supporter[action as usize] {
                    if !std::mem::replace(&mut self.in_goal_zone[supporter as usize], true) {
                        stack.push(supporter);
                    }
                }
            }
        }
        self.stack = stack;
    }

    /// Among the preconditions as costly as a zero-cost action's supporter, prefers one on the
    /// border of the goal zone (no zero-cost achiever) or already in it, as Fast Downward does:
    /// a supporter reached through zero-cost actions would pull cuts already taken into the
    /// zone again, and the next cut would be a weaker, wider landmark.
    fn break_supporter_ties(&mut self, action: u32) {
        let cost = self.supporter_cost[action as usize];
        for index in 0..self.relaxed.actions[action as usize].precondition.len() {
            let fact = self.relaxed.actions[action as usize].precondition[index];
            if self.cost[fact as usize] != cost {
                continue;
            }
            if self.in_goal_zone[fact as usize] || self.on_border(fact) {
                self.supporter[action as usize] = Some(fact);
                return;
            }
        }
    }

    /// Whether every achiever of `fact` costs more than 0 now; remembered for the round.
    fn on_border(&mut self, fact: u32) -> bool {
        let index = fact as usize;
        if self.border_round[index] != self.round {
            self.border_round[index] = self.round;
            self.border[index] = self.achievers[index].iter().all(|&a| self.action_cost(a) > EPSILON);
        }
        self.border[index]
    }

    /// The cut: actions whose supporter is reachable from `state` without entering the goal
    /// zone and whose effect lies in it.
    fn find_cut(&mut self, state: &State) {
        self.cut.clear();
        self.reached.fill(false);
        let mut stack = std::mem::take(&mut self.stack);
        stack.clear();
        let facts = self.reached.len();
        let negations = negations_holding(&self.relaxed.negated, state);
        for fact in state.facts().map(|fact| fact.0).filter(|&f| (f as usize) < facts).chain(negations) {
            if !self.in_goal_zone[fact as usize] {
                self.reached[fact as usize] = true;
                stack.push(fact);
            }
        }
        for index in 0..self.relaxed.unconditional.len() {
            let action = self.relaxed.unconditional[index];
            self.cross(action, &mut stack);
        }
        while let Some(fact) = stack.pop() {
            for index in 0..self.relaxed.precondition_of[fact as usize].len() {
                let action = self.relaxed.precondition_of[fact as usize][index];
                if self.enabled(action) && self.supporter[action as usize] == Some(fact) {
                    self.cross(action, &mut stack);
                }
            }
        }
        self.stack = stack;
    }

    /// Follows `action` in the cut search: into the cut if one of its effects is in the goal
    /// zone, else to its effects.
    fn cross(&mut self, action: u32, stack: &mut Vec<u32>) {
        let relaxed = &self.relaxed.actions[action as usize];
        if relaxed.effects.iter().any(|&add| self.in_goal_zone[add as usize]) {
            self.cut.push(action);
            return;
        }
        if relaxed.operator.is_some_and(|o| self.enters_zone[o as usize]) {
            // Applying this operator enters the zone anyway: its other effects come after.
            return;
        }
        for &add in &relaxed.effects {
            if !std::mem::replace(&mut self.reached[add as usize], true) {
                stack.push(add);
            }
        }
    }
}

impl Evaluator for LmCut {
    fn evaluate(&mut self, state: &State, _node: usize, _preferred: Option<&mut Vec<u32>>) -> Option<f64> {
        self.remaining_cost.clear();
        self.remaining_cost.extend_from_slice(&self.operator_costs);
        let mut value = 0.0;
        self.hmax(state);
        let mut reduced: Vec<u32> = Vec::new();
        loop {
            let goal = self.cost[self.relaxed.goal as usize];
            if goal.is_infinite() {
                return None;
            }
            if goal <= EPSILON {
                return Some(value);
            }
            self.round = self.round.wrapping_add(1);
            if self.round == 0 {
                self.border_round.fill(0);
                self.round = 1;
            }
            self.mark_goal_zone();
            self.find_cut(state);
            let landmark_cost = self.cut.iter().map(|&a| self.action_cost(a)).fold(f64::INFINITY, f64::min);
            if !landmark_cost.is_finite() || landmark_cost <= EPSILON {
                // Cannot happen for a goal of positive cost (every cut action costs more than 0);
                // the h_max value is still admissible.
                return Some(value.max(goal));
            }
            value += landmark_cost;
            reduced.clear();
            for index in 0..self.cut.len() {
                let Some(operator) = self.relaxed.actions[self.cut[index] as usize].operator else {
                    continue;
                };
                if !std::mem::replace(&mut self.reduced[operator as usize], true) {
                    self.remaining_cost[operator as usize] -= landmark_cost;
                    reduced.push(operator);
                }
            }
            for &operator in &reduced {
                self.reduced[operator as usize] = false;
            }
            self.hmax_after_cut(&reduced);
        }
    }
}
