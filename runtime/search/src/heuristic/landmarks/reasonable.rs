//! Reasonable orderings (Hoffmann, Porteous and Sebastia 2004, as Fast Downward's
//! `lm_reasonable_orders_hps` approximates them): landmark A is ordered reasonably before B when
//! B *interferes* with A — A cannot be made true while B holds — so that achieving B first
//! would mean achieving it again after A. Candidates are, for a goal landmark B, every other
//! landmark; for another B, the landmarks ordered before those B must hold right before, and
//! their ancestors. Only simple landmarks take part.
//!
//! B interferes with A when an atom of B and one of A are mutex (values of one variable, or facts
//! of one mutex group), or when every operator achieving A has an effect on another variable
//! that is mutex with B. A "none of those" value is achieved by the operators that delete a fact
//! of its variable and add none, so the elevator's "not boarded" (achieved only by departing,
//! which serves) is ordered before "not served".

use atamp_compiler::ground::{GroundCondition, GroundTask};

use super::transitions::Transitions;
use super::LandmarkGraph;

/// Adds the reasonable orderings of `graph`, whose landmarks are of `task` (`transitions` its
/// finite-domain view).
pub fn add_orderings(graph: &mut LandmarkGraph, task: &GroundTask, transitions: &Transitions) {
    let mutexes = Mutexes::new(task, transitions);
    let atoms: Vec<Option<u32>> = graph.landmarks.iter().map(|l| simple_atom(l, transitions)).collect();
    let achievers = Achievers::new(task, transitions);
    let shared: Vec<Option<Vec<u32>>> =
        atoms.iter().map(|a| a.map(|a| shared_effects(task, &achievers, transitions, a))).collect();
    let interferes = |a: usize, b: usize| -> bool {
        let (Some(atom_a), Some(atom_b)) = (atoms[a], atoms[b]) else { return false };
        if atom_a == atom_b {
            return false;
        }
        mutexes.mutex(atom_a, atom_b)
            || shared[a].as_ref().is_some_and(|effects| {
                effects.iter().any(|&e| e != atom_a && e != atom_b && mutexes.mutex(e, atom_b))
            })
    };
    let count = graph.landmarks.len();
    let mut added: Vec<Vec<u32>> = vec![Vec::new(); count];
    for b in 0..count {
        if atoms[b].is_none() {
            continue;
        }
        let candidates: Vec<usize> =
            if graph.landmarks[b].is_goal { (0..count).collect() } else { candidates(graph, b) };
        for a in candidates {
            if a != b && interferes(a, b) {
                added[b].push(a as u32);
            }
        }
    }
    for (b, parents) in added.into_iter().enumerate() {
        let landmark = &mut graph.landmarks[b];
        for a in parents {
            // A stronger ordering already there stays.
            let ordered = landmark.parents.contains(&a) || landmark.natural_parents.contains(&a);
            if !ordered && !landmark.reasonable_parents.contains(&a) {
                landmark.reasonable_parents.push(a);
            }
        }
    }
}

/// The landmarks ordered (greedy-necessarily or naturally) before the landmarks `b` is ordered
/// greedy-necessarily before, other than `b`, with all their ancestors; in id order.
fn candidates(graph: &LandmarkGraph, b: usize) -> Vec<usize> {
    let landmarks = &graph.landmarks;
    let before =
        |l: usize| landmarks[l].parents.iter().chain(&landmarks[l].natural_parents).map(|&p| p as usize);
    let mut found = vec![false; landmarks.len()];
    let mut stack = Vec::new();
    let simple = |l: usize| landmarks[l].facts.len() == 1 || landmarks[l].none_of_those;
    for &child in &landmarks[b].children {
        for parent in before(child as usize) {
            if parent != b && simple(parent) && !std::mem::replace(&mut found[parent], true) {
                stack.push(parent);
            }
        }
    }
    while let Some(next) = stack.pop() {
        for parent in before(next) {
            if !std::mem::replace(&mut found[parent], true) {
                stack.push(parent);
            }
        }
    }
    (0..landmarks.len()).filter(|&l| found[l]).collect()
}

/// A simple landmark's atom (see [`Transitions`]); `None` for a disjunctive one.
fn simple_atom(landmark: &super::Landmark, transitions: &Transitions) -> Option<u32> {
    if landmark.none_of_those {
        let fact = *landmark.facts.first()?;
        return transitions.none_atom(transitions.value_of(fact).0);
    }
    match landmark.facts[..] {
        [fact] => Some(fact),
        _ => None,
    }
}

/// The operators achieving each atom: for a fact, those adding it; for a variable's "none of
/// those", those deleting a fact of it and adding none. Each list in operator order.
struct Achievers {
    adders: Vec<Vec<u32>>,
    emptiers: Vec<Vec<u32>>,
}

impl Achievers {
    fn new(task: &GroundTask, transitions: &Transitions) -> Achievers {
        let mut adders = vec![Vec::new(); task.facts.len()];
        let mut emptiers = vec![Vec::new(); transitions.variables()];
        for (index, operator) in task.operators.iter().enumerate() {
            let index = index as u32;
            for effect in &operator.effects {
                let (var, _) = transitions.value_of(effect.fact.0);
                let list: &mut Vec<u32> = if effect.value {
                    &mut adders[effect.fact.0 as usize]
                } else if transitions.empties(operator.effects.iter(), var) {
                    &mut emptiers[var as usize]
                } else {
                    continue;
                };
                if list.last() != Some(&index) {
                    list.push(index);
                }
            }
        }
        Achievers { adders, emptiers }
    }

    /// The operators achieving `atom`.
    fn of(&self, atom: u32, transitions: &Transitions) -> &[u32] {
        match transitions.none_of(atom) {
            Some(var) => &self.emptiers[var as usize],
            None => &self.adders[atom as usize],
        }
    }
}

/// The atoms every operator achieving `atom` sets unconditionally on variables other than
/// `atom`'s: the facts it adds, and "none of those" where it deletes a fact and adds none of
/// the variable's. Empty for an atom nothing achieves.
fn shared_effects(
    task: &GroundTask,
    achievers: &Achievers,
    transitions: &Transitions,
    atom: u32,
) -> Vec<u32> {
    let own = transitions.variable(atom);
    let mut shared: Option<Vec<u32>> = None;
    for &operator in achievers.of(atom, transitions) {
        let operator = &task.operators[operator as usize];
        let unconditional = || operator.effects.iter().filter(|e| e.condition == GroundCondition::True);
        let mut effects: Vec<u32> = Vec::new();
        for effect in unconditional() {
            let (var, _) = transitions.value_of(effect.fact.0);
            if var == own {
                continue;
            }
            if effect.value {
                effects.push(effect.fact.0);
            } else if transitions.empties(unconditional(), var) {
                effects.extend(transitions.none_atom(var));
            }
        }
        effects.sort_unstable();
        effects.dedup();
        shared = Some(match shared {
            None => effects,
            Some(mut so_far) => {
                so_far.retain(|e| effects.binary_search(e).is_ok());
                so_far
            }
        });
        if shared.as_ref().is_some_and(Vec::is_empty) {
            break;
        }
    }
    shared.unwrap_or_default()
}

/// Which atoms exclude each other: values of one variable, and facts of one mutex group.
struct Mutexes<'v> {
    transitions: &'v Transitions,
    /// For each fact, the mutex groups holding it, sorted.
    groups: Vec<Vec<u32>>,
}

impl<'v> Mutexes<'v> {
    fn new(task: &GroundTask, transitions: &'v Transitions) -> Mutexes<'v> {
        let mut groups = vec![Vec::new(); task.facts.len()];
        for (index, group) in task.finite_domain.groups.iter().enumerate() {
            for fact in group {
                if let Some(list) = groups.get_mut(fact.0 as usize) {
                    list.push(index as u32);
                }
            }
        }
        Mutexes { transitions, groups }
    }

    /// Whether two different atoms can never hold together.
    fn mutex(&self, a: u32, b: u32) -> bool {
        if a == b {
            return false;
        }
        if self.transitions.variable(a) == self.transitions.variable(b) {
            return true;
        }
        match (self.groups.get(a as usize), self.groups.get(b as usize)) {
            (Some(ga), Some(gb))
                if self.transitions.none_of(a).is_none() && self.transitions.none_of(b).is_none() =>
            {
                ga.iter().any(|g| gb.binary_search(g).is_ok())
            }
            _ => false,
        }
    }
}
