//! Fact landmarks by backchaining from the goal, in the style of Richter, Helmert and Westphal
//! (2008): a fact is a landmark when every plan makes it true. The goal's facts are landmarks;
//! for a landmark not true initially, its first achievers are the relaxed actions that add it
//! from facts reachable without it ever having held, and the preconditions all first achievers
//! share are landmarks too, ordered greedy-necessarily before it. Where first achievers differ
//! but each needs a fact of the same predicate, the set of those facts (at most four) is a
//! disjunctive landmark. Works on the delete relaxation, so conditional effects and axioms are
//! achievers like any other action.

use std::collections::HashMap;

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};

use super::relaxed::RelaxedTask;
use crate::state::State;

/// A disjunctive landmark has at most this many facts (as in RHW).
const MAX_DISJUNCTION: usize = 4;

/// Generation stops growing the graph after this many relaxed action visits, so grounding-
/// heavy tasks keep their landmarks found so far instead of spending the search's time here.
const WORK_LIMIT: u64 = 60_000_000;

/// One landmark: some fact of `facts` must become true in every plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Landmark {
    /// The facts, sorted; one for a simple landmark.
    pub facts: Vec<u32>,
    /// Whether it is a goal fact (so it must hold at the end).
    pub is_goal: bool,
    /// Landmarks that must hold right before this one first becomes true.
    pub parents: Vec<u32>,
    /// Landmarks this one must hold right before.
    pub children: Vec<u32>,
    /// The operators whose relaxed actions add one of the facts.
    pub achievers: Vec<u32>,
}

impl Landmark {
    /// Whether one of its facts holds in `state`.
    pub fn holds_in(&self, state: &State) -> bool {
        self.facts.iter().any(|&f| state.holds(FactId(f)))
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

/// Backchaining state.
struct Builder<'t> {
    task: &'t GroundTask,
    relaxed: RelaxedTask,
    achievers: Vec<Vec<u32>>,
    initial: Vec<bool>,
    graph: LandmarkGraph,
    index: HashMap<Vec<u32>, u32>,
    simple: Vec<bool>,
    work: u64,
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
            relaxed,
            achievers,
            initial: initial_facts,
            graph: LandmarkGraph::default(),
            index: HashMap::new(),
            simple: vec![false; facts],
            work: 0,
        };
        let mut queue = Vec::new();
        for fact in goal_facts(&task.goal) {
            let (id, new) = builder.add(vec![fact]);
            builder.graph.landmarks[id as usize].is_goal = true;
            if new {
                queue.push(id);
            }
        }
        // Breadth-first, so that a truncated graph keeps the landmarks nearest the goal.
        let mut next = 0;
        while next < queue.len() {
            if builder.work > WORK_LIMIT {
                builder.graph.truncated = true;
                break;
            }
            let id = queue[next];
            next += 1;
            queue.extend(builder.backchain(id));
        }
        builder.finish()
    }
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
    /// The landmark of `facts`, created if new.
    fn add(&mut self, facts: Vec<u32>) -> (u32, bool) {
        if let Some(&id) = self.index.get(&facts) {
            return (id, false);
        }
        let id = self.graph.landmarks.len() as u32;
        if let [fact] = facts[..] {
            self.simple[fact as usize] = true;
        }
        self.index.insert(facts.clone(), id);
        self.graph.landmarks.push(Landmark {
            facts,
            is_goal: false,
            parents: Vec::new(),
            children: Vec::new(),
            achievers: Vec::new(),
        });
        (id, true)
    }

    /// Orders `before` greedy-necessarily before `after`.
    fn order(&mut self, before: u32, after: u32) {
        if before == after || self.graph.landmarks[after as usize].parents.contains(&before) {
            return;
        }
        self.graph.landmarks[after as usize].parents.push(before);
        self.graph.landmarks[before as usize].children.push(after);
    }

    /// The facts reachable in the relaxation from the initial state without any action that
    /// adds a fact of `excluded`.
    fn reachable_without(&mut self, excluded: &[u32]) -> Vec<bool> {
        let relaxed = &self.relaxed;
        let mut reached = self.initial.clone();
        reached.push(false);
        let mut unsatisfied = relaxed.precondition_counts.clone();
        let mut stack: Vec<u32> =
            (0..self.initial.len() as u32).filter(|&f| self.initial[f as usize]).collect();
        let fire = |action: u32, reached: &mut Vec<bool>, stack: &mut Vec<u32>| {
            let add = relaxed.actions[action as usize].add;
            if !excluded.contains(&add) && !std::mem::replace(&mut reached[add as usize], true) {
                stack.push(add);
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

    /// Finds the landmarks that must come right before landmark `id`; returns the new ones.
    fn backchain(&mut self, id: u32) -> Vec<u32> {
        let facts = self.graph.landmarks[id as usize].facts.clone();
        if facts.iter().any(|&f| self.initial.get(f as usize).copied().unwrap_or(false)) {
            return Vec::new();
        }
        let reached = self.reachable_without(&facts);
        let first_achievers: Vec<u32> = facts
            .iter()
            .flat_map(|&f| self.achievers[f as usize].iter().copied())
            .filter(|&a| self.relaxed.actions[a as usize].precondition.iter().all(|&p| reached[p as usize]))
            .collect();
        if first_achievers.is_empty() {
            return Vec::new();
        }
        let mut found = Vec::new();
        // Preconditions every first achiever shares.
        let mut shared = self.relaxed.actions[first_achievers[0] as usize].precondition.clone();
        for &action in &first_achievers[1..] {
            let precondition = &self.relaxed.actions[action as usize].precondition;
            shared.retain(|p| precondition.contains(p));
        }
        for fact in shared {
            if facts.contains(&fact) || fact >= self.initial.len() as u32 {
                continue;
            }
            let (lm, new) = self.add(vec![fact]);
            self.order(lm, id);
            if new {
                found.push(lm);
            }
        }
        // Per predicate, the facts of that predicate the first achievers need, when each needs one.
        let mut by_predicate: HashMap<u32, (Vec<u32>, usize)> = HashMap::new();
        for &action in &first_achievers {
            let mut seen: Vec<u32> = Vec::new();
            for &p in &self.relaxed.actions[action as usize].precondition {
                let predicate = self.task.facts[p as usize].predicate.0;
                let entry = by_predicate.entry(predicate).or_default();
                if !entry.0.contains(&p) {
                    entry.0.push(p);
                }
                if !seen.contains(&predicate) {
                    seen.push(predicate);
                    entry.1 += 1;
                }
            }
        }
        let mut candidates: Vec<(u32, Vec<u32>)> = by_predicate
            .into_iter()
            .filter(|(_, (facts, achievers))| *achievers == first_achievers.len() && facts.len() > 1)
            .map(|(predicate, (mut facts, _))| {
                facts.sort_unstable();
                (predicate, facts)
            })
            .collect();
        candidates.sort();
        for (_, disjunction) in candidates {
            if disjunction.len() > MAX_DISJUNCTION
                || disjunction.iter().any(|&f| self.initial[f as usize] || self.simple[f as usize])
            {
                continue;
            }
            let (lm, new) = self.add(disjunction);
            self.order(lm, id);
            if new {
                found.push(lm);
            }
        }
        found
    }

    /// The graph with each landmark's achieving operators.
    fn finish(mut self) -> LandmarkGraph {
        for landmark in &mut self.graph.landmarks {
            let mut operators: Vec<u32> = landmark
                .facts
                .iter()
                .flat_map(|&f| self.achievers[f as usize].iter())
                .filter_map(|&a| self.relaxed.actions[a as usize].operator)
                .collect();
            operators.sort_unstable();
            operators.dedup();
            landmark.achievers = operators;
        }
        self.graph
    }
}
