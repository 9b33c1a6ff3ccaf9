//! From invariants to variables: each invariant instantiated for the parameter bindings that
//! have exactly one atom true in the initial state (then, by the proof, at most one in every
//! reachable state) is a mutex group of the task's reachable facts; groups are chosen greedily,
//! largest first counting only facts not yet covered, as Fast Downward's translator chooses
//! them, and every fact left over becomes a variable of its own.

use std::collections::BTreeMap;

use super::invariant::{synthesise, Invariant};
use super::relevance::relevant_variables;
use crate::ground::{FactId, GroundCondition, GroundTask};
use crate::ir::{self, ObjectId};

/// One finite-domain variable.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct FdrVariable {
    /// Its values: at most one of these facts is true in any reachable state.
    pub facts: Vec<FactId>,
    /// Whether it has one more value, "none of those": a state may have none of its facts
    /// true. A variable of one fact always has it (the fact's being false).
    pub none_of_those: bool,
}

impl FdrVariable {
    /// How many values it has.
    pub fn size(&self) -> usize {
        self.facts.len() + usize::from(self.none_of_those)
    }
}

/// A ground task's finite-domain representation.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct FiniteDomain {
    /// The variables: the chosen groups in the order chosen, then one per fact left over.
    pub variables: Vec<FdrVariable>,
    /// The invariants synthesis proved.
    pub invariants: usize,
    /// The mutex groups they gave on this task (before the cover chose among them).
    pub groups: Vec<Vec<FactId>>,
    /// For each fact, its variable and value.
    pub value_of: Vec<(u32, u32)>,
    /// For each variable, whether the goal depends on it ([`super::relevance`]).
    pub relevant: Vec<bool>,
    /// For each fact, the rank of its value in Fast Downward's order of variables and values
    /// ([`super::order`]), `u32::MAX` where the translator would drop its variable; empty
    /// until the grounder fills it in, as it needs the objects' names.
    #[serde(default)]
    pub ranks: Vec<u32>,
}

impl FiniteDomain {
    /// How many variables the goal depends on: Fast Downward's translator keeps only these.
    pub fn relevant_count(&self) -> usize {
        self.relevant.iter().filter(|r| **r).count()
    }
}

/// `task`'s finite-domain representation, from invariants synthesised on `domain`.
pub fn finite_domain(domain: &ir::Domain, task: &GroundTask) -> FiniteDomain {
    let invariants = synthesise(domain);
    let groups = mutex_groups(&invariants, task);
    let variables = cover(&groups, task, domain);
    let mut value_of = vec![(0, 0); task.facts.len()];
    for (index, variable) in variables.iter().enumerate() {
        for (value, fact) in variable.facts.iter().enumerate() {
            value_of[fact.0 as usize] = (index as u32, value as u32);
        }
    }
    let relevant = relevant_variables(task, &value_of, variables.len());
    FiniteDomain {
        variables,
        invariants: invariants.len(),
        groups: groups.into_iter().map(|g| g.facts).collect(),
        value_of,
        relevant,
        ranks: Vec::new(),
    }
}

/// A mutex group, with whether exactly one of its facts holds in every reachable state.
struct Group {
    facts: Vec<FactId>,
    exactly_one: bool,
}

/// The instances of `invariants` with exactly one atom true initially, each with the reachable
/// facts it covers, ordered by invariant and parameters.
fn mutex_groups(invariants: &[Invariant], task: &GroundTask) -> Vec<Group> {
    let keys = |fact: FactId| {
        let fact = &task.facts[fact.0 as usize];
        invariants.iter().enumerate().filter_map(move |(index, invariant)| {
            invariant.part(fact.predicate).map(|part| (index, part.parameters::<ObjectId>(&fact.arguments)))
        })
    };
    let mut initially: BTreeMap<(usize, Vec<ObjectId>), usize> = BTreeMap::new();
    for fact in &task.initial {
        for key in keys(*fact) {
            *initially.entry(key).or_default() += 1;
        }
    }
    let mut members: BTreeMap<(usize, Vec<ObjectId>), Vec<FactId>> = BTreeMap::new();
    for fact in (0..task.facts.len() as u32).map(FactId) {
        for key in keys(fact) {
            if initially.get(&key) == Some(&1) {
                members.entry(key).or_default().push(fact);
            }
        }
    }
    let deleters = deleters(task);
    members
        .into_values()
        .map(|facts| {
            let exactly_one = keeps_one(task, &deleters, &facts);
            Group { facts, exactly_one }
        })
        .collect()
}

/// For each fact, the operators with an effect that deletes it.
fn deleters(task: &GroundTask) -> Vec<Vec<u32>> {
    let mut out = vec![Vec::new(); task.facts.len()];
    for (index, operator) in task.operators.iter().enumerate() {
        for effect in operator.effects.iter().filter(|e| !e.value) {
            let list: &mut Vec<u32> = &mut out[effect.fact.0 as usize];
            if list.last() != Some(&(index as u32)) {
                list.push(index as u32);
            }
        }
    }
    out
}

/// Whether a group that starts with one fact true keeps one: every operator that deletes a
/// fact of it does so unconditionally and unconditionally adds another.
fn keeps_one(task: &GroundTask, deleters: &[Vec<u32>], facts: &[FactId]) -> bool {
    facts.iter().flat_map(|f| &deleters[f.0 as usize]).all(|operator| {
        let effects = &task.operators[*operator as usize].effects;
        let in_group = |fact: FactId| facts.binary_search(&fact).is_ok();
        let mut adds = false;
        for effect in effects.iter().filter(|e| in_group(e.fact)) {
            if effect.condition != GroundCondition::True {
                return false;
            }
            adds |= effect.value;
        }
        adds
    })
}

/// The greedy cover, as Fast Downward's translator chooses (`choose_groups`): repeatedly the
/// group with the most facts not yet covered, reduced to those; then a variable for each fact
/// still uncovered. Ties are broken as FD breaks them, since they decide which facts share a
/// variable and so which values a domain transition graph passes: groups are sorted (each by
/// atom, then as lists), filled into buckets by size in that order, and taken last first; a
/// group that has shrunk goes to the back of its new bucket. Atoms compare by predicate name,
/// then by their objects in declaration order (FD compares object names). On freecell this
/// gives each card the variable "what lies on it" (clear, a card, in a cell, home) rather than
/// "where it lies", as FD does, and with it FD's landmark count (60 and 82 on the wide tier's
/// w02 and w03, where the first group won before with 44 and 60).
fn cover(groups: &[Group], task: &GroundTask, domain: &ir::Domain) -> Vec<FdrVariable> {
    let key = |f: &FactId| {
        let fact = &task.facts[f.0 as usize];
        (domain.predicates[fact.predicate.0 as usize].name.as_str(), fact.arguments.as_slice())
    };
    // Each group's facts in atom order, with whether exactly one of them always holds.
    let mut sorted: Vec<(Vec<FactId>, bool)> = groups
        .iter()
        .map(|g| {
            let mut facts = g.facts.clone();
            facts.sort_by_key(&key);
            (facts, g.exactly_one)
        })
        .collect();
    sorted.sort_by(|a, b| a.0.iter().map(&key).cmp(b.0.iter().map(&key)));
    let mut covered = vec![false; task.facts.len()];
    let max = sorted.iter().map(|g| g.0.len()).max().unwrap_or(0);
    let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); max + 1];
    for (index, group) in sorted.iter().enumerate() {
        buckets[group.0.len()].push(index);
    }
    let mut size = max;
    let mut variables = Vec::new();
    while size > 1 {
        let Some(index) = buckets[size].pop() else {
            size -= 1;
            continue;
        };
        let (facts, exactly_one) = &sorted[index];
        let mut uncovered: Vec<FactId> = facts.iter().copied().filter(|f| !covered[f.0 as usize]).collect();
        if uncovered.len() != size {
            buckets[uncovered.len()].push(index);
            continue;
        }
        for fact in &uncovered {
            covered[fact.0 as usize] = true;
        }
        let whole = uncovered.len() == facts.len();
        let none_of_those = !(whole && *exactly_one) || uncovered.len() == 1;
        // Values in fact order, as before: the order of values decides nothing.
        uncovered.sort_unstable();
        variables.push(FdrVariable { facts: uncovered, none_of_those });
    }
    let left = (0..task.facts.len() as u32).map(FactId).filter(|f| !covered[f.0 as usize]);
    variables.extend(left.map(|fact| FdrVariable { facts: vec![fact], none_of_those: true }));
    variables
}
