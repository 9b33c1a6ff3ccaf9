//! Fact landmarks by backchaining from the goal, as the RHW factory finds them (Richter, Helmert
//! and Westphal 2008; Fast Downward's `lm_rhw`), on the task's finite-domain variables: a fact is
//! a landmark when every plan makes it true. The goal's facts are landmarks. For a landmark not
//! true at the start, its first achievers are the relaxed actions that add it from facts
//! reachable while it never holds (no action adding it, and no operator adding it
//! unconditionally, is applied); then
//! - the preconditions every first achiever shares are landmarks, ordered greedy-necessarily
//!   before it (on a two-valued variable the achievers change without requiring it, its start
//!   value is such a precondition);
//! - on its variable's domain transition graph, a value every path from the start value to it
//!   passes, once the values the relaxation cannot reach first are left out, is a landmark
//!   ordered naturally before it;
//! - where the first achievers each need a fact of one predicate that is no landmark yet, the
//!   set of those facts (at most four, none true at the start, overlapping no other such set)
//!   is a disjunctive landmark; a set that later proves to hold a simple landmark gives way to
//!   it.
//!
//! Once every landmark is known, each is also ordered naturally before every simple landmark on
//! a fact the relaxation could not reach without it, unless one operator can achieve both (FD's
//! `find_forward_orders`). These orderings, like the domain transition graph's, are not used by
//! the landmark count's progression, but they lead the reasonable orderings to their candidates.
//!
//! A landmark may be a variable's "none of those" value (a fact that must be false, a passenger
//! not yet boarded): such landmarks are found and ordered, not backchained from, and achieved by
//! the operators that delete a fact of the variable and add none. Works on the delete
//! relaxation, so conditional effects and axioms are achievers like any other action.

mod reasonable;
mod transitions;

use std::collections::{HashMap, VecDeque};

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use self::transitions::Transitions;
use super::relaxed::RelaxedTask;
use crate::state::State;

/// A disjunctive landmark has at most this many facts (as in RHW).
const MAX_DISJUNCTION: usize = 4;

/// Generation stops growing the graph after this many relaxed action visits, so grounding-
/// heavy tasks keep their landmarks found so far instead of spending the search's time here.
/// Fast Downward has no such limit; at a tenth of this one, agricola's wide-tier tasks (100,000
/// to 180,000 operators) stopped at 88 and 51 landmarks where FD finds 105 and 125. Now they find
/// 108 and 125 in one to two seconds more.
const WORK_LIMIT: u64 = 600_000_000;

/// One landmark: some fact of `facts` must become true in every plan.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Landmark {
    /// The facts, sorted; one for a simple landmark. For a "none of those" landmark, its
    /// variable's facts.
    pub facts: Vec<u32>,
    /// Whether it holds when none of `facts` does, rather than when one does.
    pub none_of_those: bool,
    /// Whether it is a goal fact (so it must hold at the end).
    pub is_goal: bool,
    /// Landmarks that must hold right before this one first becomes true.
    pub parents: Vec<u32>,
    /// Landmarks this one must hold right before.
    pub children: Vec<u32>,
    /// Landmarks that must become true before this one does (natural orderings, greedy-
    /// necessary ones not repeated).
    pub natural_parents: Vec<u32>,
    /// Landmarks that should become true before this one, or this one would have to be made
    /// true again after them (reasonable orderings, [`reasonable`]).
    pub reasonable_parents: Vec<u32>,
    /// The operators whose relaxed actions add one of the facts.
    pub achievers: Vec<u32>,
}

impl Landmark {
    /// Whether one of its facts holds in `state`.
    pub fn holds_in(&self, state: &State) -> bool {
        self.facts.iter().any(|&f| state.holds(FactId(f))) != self.none_of_those
    }
}

/// The landmarks of a task and their greedy-necessary orderings.
#[derive(Debug, Default)]
pub struct LandmarkGraph {
    /// The landmarks.
    pub landmarks: Vec<Landmark>,
    /// Whether generation stopped at its work limit.
    pub truncated: bool,
}

/// How many orderings of each kind a graph has, as Fast Downward's landmark dump counts its
/// edges.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OrderingCounts {
    /// Greedy-necessary orderings (`parents`).
    pub greedy_necessary: usize,
    /// Natural orderings (`natural_parents`).
    pub natural: usize,
    /// Reasonable orderings (`reasonable_parents`).
    pub reasonable: usize,
}

impl OrderingCounts {
    /// All of them.
    pub fn total(&self) -> usize {
        self.greedy_necessary + self.natural + self.reasonable
    }
}

impl LandmarkGraph {
    /// Its orderings, counted by kind.
    pub fn ordering_counts(&self) -> OrderingCounts {
        let count = |edges: fn(&Landmark) -> usize| self.landmarks.iter().map(edges).sum();
        OrderingCounts {
            greedy_necessary: count(|l| l.parents.len()),
            natural: count(|l| l.natural_parents.len()),
            reasonable: count(|l| l.reasonable_parents.len()),
        }
    }
}

/// How one landmark is ordered before another.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Order {
    /// It must hold right before the other first becomes true.
    GreedyNecessary,
    /// It must become true before the other does.
    Natural,
}

/// Backchaining state.
struct Builder<'t> {
    task: &'t GroundTask,
    relaxed: RelaxedTask,
    transitions: Transitions,
    /// For each fact, the relaxed actions adding it.
    achievers: Vec<Vec<u32>>,
    initial: Vec<bool>,
    /// The landmarks, their `facts` atoms (see [`Transitions`]) until [`Builder::finish`].
    landmarks: Vec<Landmark>,
    /// Landmarks that gave way to a simple one; dropped at the end.
    removed: Vec<bool>,
    simple: HashMap<u32, u32>,
    /// For each fact of a disjunctive landmark, that landmark.
    disjunctive: HashMap<u32, u32>,
    open: VecDeque<u32>,
    /// For each landmark backchained, the facts the relaxation reached without it: those it
    /// did not reach are candidates for natural orderings after it ([`Builder::forward_orders`]).
    reached_without: Vec<Option<Vec<bool>>>,
    work: u64,
    truncated: bool,
}

impl LandmarkGraph {
    /// The landmarks of `task` searched from the state where the facts `initial` hold.
    pub fn generate(task: &GroundTask, initial: &[FactId]) -> LandmarkGraph {
        let relaxed = RelaxedTask::new(task, |c| c);
        let facts = task.facts.len();
        let mut achievers = vec![Vec::new(); facts + 1];
        for (index, action) in relaxed.actions.iter().enumerate() {
            achievers[action.add as usize].push(index as u32);
        }
        let mut initial_facts = vec![false; facts];
        for fact in initial {
            initial_facts[fact.0 as usize] = true;
        }
        let mut builder = Builder {
            task,
            transitions: Transitions::new(task, &initial_facts),
            relaxed,
            achievers,
            initial: initial_facts,
            landmarks: Vec::new(),
            removed: Vec::new(),
            simple: HashMap::new(),
            disjunctive: HashMap::new(),
            open: VecDeque::new(),
            reached_without: Vec::new(),
            work: 0,
            truncated: false,
        };
        for fact in goal_facts(&task.goal) {
            if !builder.simple.contains_key(&fact) {
                let id = builder.add(vec![fact]);
                builder.landmarks[id as usize].is_goal = true;
            }
        }
        // Breadth-first, so that a truncated graph keeps the landmarks nearest the goal.
        while let Some(id) = builder.open.pop_front() {
            if builder.work > WORK_LIMIT {
                builder.truncated = true;
                break;
            }
            if !builder.removed[id as usize] {
                builder.backchain(id);
            }
        }
        builder.forward_orders();
        builder.finish()
    }
}

/// Whether two sorted lists have an element in common.
fn shares(left: &[u32], right: &[u32]) -> bool {
    let (mut i, mut j) = (0, 0);
    while i < left.len() && j < right.len() {
        match left[i].cmp(&right[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => return true,
        }
    }
    false
}

/// The facts a condition's top-level conjunction requires false.
fn negative_literals(condition: &GroundCondition) -> impl Iterator<Item = u32> + '_ {
    let parts: &[GroundCondition] = match condition {
        GroundCondition::And(parts) => parts,
        other => std::slice::from_ref(other),
    };
    parts.iter().filter_map(|part| match part {
        GroundCondition::Literal(fact, false) => Some(fact.0),
        _ => None,
    })
}

/// The positive facts of a goal's top-level conjunction.
fn goal_facts(goal: &GroundCondition) -> Vec<u32> {
    match goal {
        GroundCondition::Literal(fact, true) => vec![fact.0],
        GroundCondition::And(parts) => parts.iter().flat_map(goal_facts).collect(),
        _ => Vec::new(),
    }
}

impl Builder<'_> {
    /// A new landmark of `facts`, queued for backchaining.
    fn add(&mut self, facts: Vec<u32>) -> u32 {
        let id = self.landmarks.len() as u32;
        match facts[..] {
            [fact] => {
                self.simple.insert(fact, id);
            }
            _ => {
                for &fact in &facts {
                    self.disjunctive.insert(fact, id);
                }
            }
        }
        self.landmarks.push(Landmark { facts, ..Landmark::default() });
        self.removed.push(false);
        self.reached_without.push(None);
        self.open.push_back(id);
        id
    }

    /// Orders `before` before `after`.
    fn order(&mut self, before: u32, after: u32, order: Order) {
        if before == after {
            return;
        }
        let landmark = &mut self.landmarks[after as usize];
        if landmark.parents.contains(&before) {
            return;
        }
        if order == Order::Natural {
            if !landmark.natural_parents.contains(&before) {
                landmark.natural_parents.push(before);
            }
            return;
        }
        // A greedy-necessary ordering is the stronger: it replaces a natural one.
        landmark.natural_parents.retain(|&p| p != before);
        landmark.parents.push(before);
        self.landmarks[before as usize].children.push(after);
    }

    /// `fact` is a landmark ordered before `after`: the simple landmark of it, made if new; a
    /// disjunctive landmark holding it gives way, and its orderings with it.
    fn found_simple(&mut self, fact: u32, after: u32, order: Order) {
        if let Some(&id) = self.simple.get(&fact) {
            self.order(id, after, order);
            return;
        }
        if let Some(&old) = self.disjunctive.get(&fact) {
            self.remove(old);
        }
        let id = self.add(vec![fact]);
        self.order(id, after, order);
    }

    /// `facts` (sorted) is a disjunctive landmark ordered before `after`, unless it holds at
    /// the start, holds a simple landmark, or overlaps another disjunctive landmark.
    fn found_disjunctive(&mut self, facts: Vec<u32>, after: u32, order: Order) {
        if facts.iter().any(|&f| self.initial[f as usize] || self.simple.contains_key(&f)) {
            return;
        }
        match facts.iter().find_map(|f| self.disjunctive.get(f).copied()) {
            Some(id) if self.landmarks[id as usize].facts == facts => self.order(id, after, order),
            Some(_) => {}
            None => {
                let id = self.add(facts);
                self.order(id, after, order);
            }
        }
    }

    /// Drops landmark `id` and its orderings.
    fn remove(&mut self, id: u32) {
        self.removed[id as usize] = true;
        let landmark = std::mem::take(&mut self.landmarks[id as usize]);
        for fact in &landmark.facts {
            self.disjunctive.remove(fact);
        }
        for other in &mut self.landmarks {
            other.children.retain(|&c| c != id);
            other.parents.retain(|&p| p != id);
            other.natural_parents.retain(|&p| p != id);
        }
    }

    /// The facts reachable in the relaxation from the start without making a fact of
    /// `excluded` true: no action adding one fires, nor any action of an operator that adds
    /// one unconditionally.
    fn reachable_without(&mut self, excluded: &[u32]) -> Vec<bool> {
        let relaxed = &self.relaxed;
        let mut excluded_operators: Vec<u32> = excluded
            .iter()
            .flat_map(|&f| &self.achievers[f as usize])
            .map(|&a| &relaxed.actions[a as usize])
            .filter(|a| a.unconditional)
            .filter_map(|a| a.operator)
            .collect();
        excluded_operators.sort_unstable();
        excluded_operators.dedup();
        let mut reached = self.initial.clone();
        reached.push(false);
        let mut unsatisfied = relaxed.precondition_counts.clone();
        let mut stack: Vec<u32> =
            (0..self.initial.len() as u32).filter(|&f| self.initial[f as usize]).collect();
        let fire = |action: u32, reached: &mut Vec<bool>, stack: &mut Vec<u32>| {
            let action = &relaxed.actions[action as usize];
            let of_excluded = action.operator.is_some_and(|o| excluded_operators.binary_search(&o).is_ok());
            if !of_excluded
                && !excluded.contains(&action.add)
                && !std::mem::replace(&mut reached[action.add as usize], true)
            {
                stack.push(action.add);
            }
        };
        for &action in &relaxed.unconditional {
            fire(action, &mut reached, &mut stack);
        }
        let mut work = 0u64;
        while let Some(fact) = stack.pop() {
            let consumers = &relaxed.precondition_of[fact as usize];
            work += consumers.len() as u64;
            for &action in consumers {
                unsatisfied[action as usize] -= 1;
                if unsatisfied[action as usize] == 0 {
                    fire(action, &mut reached, &mut stack);
                }
            }
        }
        self.work += work;
        reached
    }

    /// The preconditions relaxed action `action` needs to make a fact of `facts` true first, as
    /// atoms: its own, "none of those" for each variable of one fact its operator requires
    /// false, and on a two-valued variable it changes without requiring a value, the start value
    /// where the landmark needs the other.
    fn greedy_preconditions(&self, action: u32, facts: &[u32]) -> Vec<u32> {
        let relaxed = &self.relaxed.actions[action as usize];
        let mut out = relaxed.precondition.clone();
        let Some(operator) = relaxed.operator else { return out };
        let view = &self.transitions;
        let operator = &self.task.operators[operator as usize];
        out.extend(negative_literals(&operator.precondition).filter_map(|f| view.negation(f)));
        let required: Vec<u32> = out.iter().map(|&p| view.variable(p)).collect();
        for effect in &operator.effects {
            let (var, _) = view.value_of(effect.fact.0);
            if view.size(var) != 2 || required.contains(&var) {
                continue;
            }
            let Some(start) = view.start(var) else { continue };
            let needs_other = facts.iter().any(|&f| view.value_of(f) == (var, 1 - start));
            let atom = view.atom(var, start);
            if needs_other && !out.contains(&atom) {
                out.push(atom);
            }
        }
        out
    }

    /// Whether an atom holds at the start.
    fn initially(&self, atom: u32) -> bool {
        match self.transitions.none_of(atom) {
            Some(var) => self.transitions.start(var).map(|v| self.transitions.atom(var, v)) == Some(atom),
            None => self.initial[atom as usize],
        }
    }

    /// Finds the landmarks that must come before landmark `id`.
    fn backchain(&mut self, id: u32) {
        let facts = self.landmarks[id as usize].facts.clone();
        if facts.iter().any(|&f| self.initially(f) || self.transitions.none_of(f).is_some()) {
            return;
        }
        let reached = self.reachable_without(&facts);
        self.reached_without[id as usize] = Some(reached.clone());
        let first_achievers: Vec<u32> = facts
            .iter()
            .flat_map(|&f| self.achievers[f as usize].iter().copied())
            .filter(|&a| self.relaxed.actions[a as usize].precondition.iter().all(|&p| reached[p as usize]))
            .collect();
        if first_achievers.is_empty() {
            return;
        }
        let preconditions: Vec<Vec<u32>> =
            first_achievers.iter().map(|&a| self.greedy_preconditions(a, &facts)).collect();
        let mut shared = preconditions[0].clone();
        for precondition in &preconditions[1..] {
            shared.retain(|p| precondition.contains(p));
        }
        for atom in shared {
            if !facts.contains(&atom) {
                self.found_simple(atom, id, Order::GreedyNecessary);
            }
        }
        if let [fact] = facts[..] {
            self.lookahead(fact, id, &reached);
        }
        self.disjunctions(id, &preconditions);
    }

    /// Natural orderings from the relaxation, as Fast Downward's `find_forward_orders`: a
    /// landmark is ordered before every simple landmark whose fact the relaxation cannot reach
    /// without it, unless one operator can achieve both (then they may become true together).
    /// Run once every landmark is known, since only simple landmarks take these orderings.
    fn forward_orders(&mut self) {
        let adders: Vec<Vec<u32>> = (0..self.initial.len() as u32).map(|f| self.adding(f)).collect();
        // Simple landmarks on facts: a "none of those" value has no fact the relaxation reaches.
        let facts_count = self.initial.len() as u32;
        let mut simple: Vec<(u32, u32)> = self
            .simple
            .iter()
            .filter(|(&fact, _)| fact < facts_count)
            .map(|(&fact, &id)| (fact, id))
            .collect();
        simple.sort_unstable();
        for before in 0..self.landmarks.len() as u32 {
            if self.removed[before as usize] {
                continue;
            }
            let Some(reached) = self.reached_without[before as usize].take() else { continue };
            let facts = self.landmarks[before as usize].facts.clone();
            for &(fact, after) in &simple {
                if reached[fact as usize] || facts.contains(&fact) || self.removed[after as usize] {
                    continue;
                }
                let together = facts.iter().any(|&f| {
                    adders.get(f as usize).is_some_and(|mine| shares(mine, &adders[fact as usize]))
                });
                if !together {
                    self.order(before, after, Order::Natural);
                }
            }
        }
    }

    /// The values of landmark `id`'s variable (its one fact `fact`) that every path to it in
    /// the domain transition graph passes, leaving out the values the relaxation cannot reach
    /// before it: landmarks ordered naturally before it.
    fn lookahead(&mut self, fact: u32, id: u32, reached: &[bool]) {
        let (var, target) = self.transitions.value_of(fact);
        if self.transitions.start(var).is_none() {
            return;
        }
        let size = self.transitions.size(var);
        // "None of those" has no fact to say whether it is reached: counted reached, which
        // only ever finds fewer landmarks.
        let unreached: Vec<u32> = (0..size)
            .filter(|&v| v != target)
            .filter(|&v| self.transitions.fact(var, v).is_some_and(|f| !reached[f as usize]))
            .collect();
        for value in (0..size).filter(|v| *v != target && !unreached.contains(v)) {
            let mut excluded = unreached.clone();
            excluded.push(value);
            if !self.transitions.connected(var, target, &excluded) {
                let crucial = self.transitions.atom(var, value);
                self.found_simple(crucial, id, Order::Natural);
            }
        }
    }

    /// The disjunctive landmarks before landmark `id` whose first achievers need the
    /// `preconditions` (one list per achiever): per predicate, the facts of it that are no
    /// simple landmark, where every achiever needs one.
    fn disjunctions(&mut self, id: u32, preconditions: &[Vec<u32>]) {
        let mut by_predicate: Vec<(u32, Vec<u32>, usize)> = Vec::new();
        for precondition in preconditions {
            let mut seen: Vec<u32> = Vec::new();
            for &p in precondition {
                if self.simple.contains_key(&p) || self.transitions.none_of(p).is_some() {
                    continue;
                }
                let predicate = self.task.facts[p as usize].predicate.0;
                let index = match by_predicate.iter().position(|(q, ..)| *q == predicate) {
                    Some(index) => index,
                    None => {
                        by_predicate.push((predicate, Vec::new(), 0));
                        by_predicate.len() - 1
                    }
                };
                let entry = &mut by_predicate[index];
                if !entry.1.contains(&p) {
                    entry.1.push(p);
                }
                if !seen.contains(&predicate) {
                    seen.push(predicate);
                    entry.2 += 1;
                }
            }
        }
        by_predicate.sort_unstable_by_key(|(predicate, ..)| *predicate);
        for (_, mut facts, users) in by_predicate {
            if users == preconditions.len() && facts.len() > 1 && facts.len() <= MAX_DISJUNCTION {
                facts.sort_unstable();
                self.found_disjunctive(facts, id, Order::GreedyNecessary);
            }
        }
    }

    /// The operators whose relaxed actions add `fact`, sorted, each once.
    fn adding(&self, fact: u32) -> Vec<u32> {
        let mut operators: Vec<u32> = self.achievers[fact as usize]
            .iter()
            .filter_map(|&a| self.relaxed.actions[a as usize].operator)
            .collect();
        operators.sort_unstable();
        operators.dedup();
        operators
    }

    /// The operators that make `var` "none of those": they delete a fact of it and add none.
    fn deleters(&self, var: u32) -> Vec<u32> {
        (0..self.task.operators.len() as u32)
            .filter(|&o| self.transitions.empties(self.task.operators[o as usize].effects.iter(), var))
            .collect()
    }

    /// The graph without the landmarks that gave way, with each landmark's achieving
    /// operators.
    fn finish(mut self) -> LandmarkGraph {
        let mut renumbered = vec![u32::MAX; self.landmarks.len()];
        let mut next = 0;
        for (old, removed) in self.removed.iter().enumerate() {
            if !removed {
                renumbered[old] = next;
                next += 1;
            }
        }
        let renumber = |list: Vec<u32>| -> Vec<u32> {
            list.into_iter().map(|l| renumbered[l as usize]).filter(|&l| l != u32::MAX).collect()
        };
        let mut landmarks = Vec::with_capacity(next as usize);
        let built = std::mem::take(&mut self.landmarks);
        for (landmark, removed) in built.into_iter().zip(&self.removed) {
            if *removed {
                continue;
            }
            let none_of = landmark.facts.first().and_then(|&a| self.transitions.none_of(a));
            let (facts, mut operators) = match none_of {
                Some(var) => (self.transitions.facts_of(var).to_vec(), self.deleters(var)),
                None => {
                    let operators = landmark.facts.iter().flat_map(|&f| self.adding(f)).collect();
                    (landmark.facts, operators)
                }
            };
            operators.sort_unstable();
            operators.dedup();
            landmarks.push(Landmark {
                facts,
                none_of_those: none_of.is_some(),
                parents: renumber(landmark.parents),
                children: renumber(landmark.children),
                natural_parents: renumber(landmark.natural_parents),
                reasonable_parents: Vec::new(),
                achievers: operators,
                is_goal: landmark.is_goal,
            });
        }
        let mut graph = LandmarkGraph { landmarks, truncated: self.truncated };
        reasonable::add_orderings(&mut graph, self.task, &self.transitions);
        graph
    }
}
