//! The finite-domain view the RHW factory reasons on: each fact's variable and value, each
//! variable's value in the state landmarks are searched from, and its domain transition graph
//! (which values an operator can change it from, to which). A variable's last value may be
//! "none of those" (no fact of it true). Values are named by atoms: a fact's id for a fact's
//! value, and the number of facts plus the variable's index for a "none of those" value.

use atamp_compiler::fdr::FiniteDomain;
use atamp_compiler::ground::{GroundCondition, GroundEffect, GroundTask};

/// The variables of a task with their transitions.
pub struct Transitions {
    /// For each fact, its variable and value.
    value_of: Vec<(u32, u32)>,
    /// Each variable's facts, by value; a value past them is "none of those".
    facts: Vec<Vec<u32>>,
    /// Each variable's number of values.
    sizes: Vec<u32>,
    /// Each variable's value in the start state; `None` where more than one of its facts
    /// holds (a state the invariants do not describe, such as one with facts asserted by
    /// refinement), where the graph says nothing.
    start: Vec<Option<u32>>,
    /// `successors[var][value]`: the values an operator can change `var` to from `value`.
    successors: Vec<Vec<Vec<u32>>>,
}

impl Transitions {
    /// The view of `task` from the state where `start` holds (`start[f]` for fact `f`).
    pub fn new(task: &GroundTask, start: &[bool]) -> Transitions {
        let fdr: &FiniteDomain = &task.finite_domain;
        let mut value_of = fdr.value_of.clone();
        let mut facts: Vec<Vec<u32>> =
            fdr.variables.iter().map(|v| v.facts.iter().map(|f| f.0).collect()).collect();
        let mut sizes: Vec<u32> = fdr.variables.iter().map(|v| v.size() as u32).collect();
        // A task grounded without its variables (none given): every fact is a variable of two
        // values, which is always sound.
        if value_of.len() != task.facts.len() {
            value_of = (0..task.facts.len() as u32).map(|f| (f, 0)).collect();
            facts = (0..task.facts.len() as u32).map(|f| vec![f]).collect();
            sizes = vec![2; task.facts.len()];
        }
        let start = facts
            .iter()
            .map(|group| {
                let mut holding = group.iter().enumerate().filter(|(_, f)| start[**f as usize]);
                match (holding.next(), holding.next()) {
                    (None, _) => Some(group.len() as u32),
                    (Some((value, _)), None) => Some(value as u32),
                    (Some(_), Some(_)) => None,
                }
            })
            .collect();
        let mut view = Transitions {
            successors: sizes.iter().map(|&n| vec![Vec::new(); n as usize]).collect(),
            value_of,
            facts,
            sizes,
            start,
        };
        view.add_operators(task);
        view
    }

    /// Every operator's transitions. An effect adding a fact sets its variable to the fact's
    /// value; one deleting a fact with no add on the same variable sets it to "none of
    /// those". It changes the variable from the value its precondition (else its effect
    /// condition) requires, or from any value when neither mentions the variable.
    fn add_operators(&mut self, task: &GroundTask) {
        for operator in &task.operators {
            let precondition = self.required_values(&operator.precondition);
            for effect in &operator.effects {
                let (var, value) = self.value_of[effect.fact.0 as usize];
                let post = if effect.value {
                    value
                } else if self.empties(operator.effects.iter(), var) {
                    self.sizes[var as usize] - 1
                } else {
                    continue;
                };
                let condition = self.required_values(&effect.condition);
                let find =
                    |list: &[(u32, u32)]| list.iter().find(|(v, _)| *v == var).map(|(_, value)| *value);
                let pre = match (find(&precondition), find(&condition)) {
                    (Some(pre), Some(other)) if pre != other => continue,
                    (Some(pre), _) | (None, Some(pre)) => Some(pre),
                    (None, None) => None,
                };
                let successors = &mut self.successors[var as usize];
                match pre {
                    Some(pre) => successors[pre as usize].push(post),
                    None => successors.iter_mut().for_each(|list| list.push(post)),
                }
            }
        }
        for lists in &mut self.successors {
            for (value, list) in lists.iter_mut().enumerate() {
                list.sort_unstable();
                list.dedup();
                list.retain(|&v| v as usize != value);
            }
        }
    }

    /// The (variable, value) pairs a condition's top-level conjunction requires.
    fn required_values(&self, condition: &GroundCondition) -> Vec<(u32, u32)> {
        let mut out = Vec::new();
        let mut stack = vec![condition];
        while let Some(next) = stack.pop() {
            match next {
                GroundCondition::Literal(fact, true) => out.push(self.value_of[fact.0 as usize]),
                GroundCondition::And(parts) => stack.extend(parts),
                _ => {}
            }
        }
        out
    }

    /// Whether `var` has the value "none of those".
    fn has_none_value(&self, var: u32) -> bool {
        self.sizes[var as usize] as usize > self.facts[var as usize].len()
    }

    /// Whether `effects` (an operator's, or some of them) make `var` "none of those": `var` has
    /// that value, and they delete a fact of it and add none.
    pub fn empties<'e>(&self, effects: impl Iterator<Item = &'e GroundEffect> + Clone, var: u32) -> bool {
        let in_var = |e: &GroundEffect| self.value_of[e.fact.0 as usize].0 == var;
        self.has_none_value(var)
            && effects.clone().any(|e| !e.value && in_var(e))
            && !effects.into_iter().any(|e| e.value && in_var(e))
    }

    /// A fact's variable and value.
    pub fn value_of(&self, fact: u32) -> (u32, u32) {
        self.value_of[fact as usize]
    }

    /// A variable's number of values.
    pub fn size(&self, var: u32) -> u32 {
        self.sizes[var as usize]
    }

    /// The fact of a variable's value; `None` for "none of those".
    pub fn fact(&self, var: u32, value: u32) -> Option<u32> {
        self.facts[var as usize].get(value as usize).copied()
    }

    /// The atom of a variable's value.
    pub fn atom(&self, var: u32, value: u32) -> u32 {
        self.fact(var, value).unwrap_or(self.value_of.len() as u32 + var)
    }

    /// The atom of `var`'s "none of those" value, if it has one.
    pub fn none_atom(&self, var: u32) -> Option<u32> {
        self.has_none_value(var).then(|| self.value_of.len() as u32 + var)
    }

    /// How many variables there are.
    pub fn variables(&self) -> usize {
        self.sizes.len()
    }

    /// An atom's variable.
    pub fn variable(&self, atom: u32) -> u32 {
        self.none_of(atom).unwrap_or_else(|| self.value_of(atom).0)
    }

    /// The variable an atom of "none of those" is the value of; `None` for a fact's atom.
    pub fn none_of(&self, atom: u32) -> Option<u32> {
        atom.checked_sub(self.value_of.len() as u32)
    }

    /// A variable's facts.
    pub fn facts_of(&self, var: u32) -> &[u32] {
        &self.facts[var as usize]
    }

    /// The atom of "not `fact`", where `fact` is a variable of its own: the value a negative
    /// precondition on it requires.
    pub fn negation(&self, fact: u32) -> Option<u32> {
        let (var, _) = self.value_of(fact);
        if self.facts[var as usize].len() == 1 {
            self.none_atom(var)
        } else {
            None
        }
    }

    /// A variable's value in the start state, if the state gives it one.
    pub fn start(&self, var: u32) -> Option<u32> {
        self.start[var as usize]
    }

    /// Whether the domain transition graph of `var` has a path from its start value to
    /// `target` that passes through no value of `excluded`.
    pub fn connected(&self, var: u32, target: u32, excluded: &[u32]) -> bool {
        let Some(start) = self.start(var) else { return true };
        if excluded.contains(&start) {
            return false;
        }
        let mut seen = vec![false; self.size(var) as usize];
        for &value in excluded {
            seen[value as usize] = true;
        }
        seen[start as usize] = true;
        let mut queue = std::collections::VecDeque::from([start]);
        while let Some(value) = queue.pop_front() {
            if value == target {
                return true;
            }
            for &next in &self.successors[var as usize][value as usize] {
                if !std::mem::replace(&mut seen[next as usize], true) {
                    queue.push_back(next);
                }
            }
        }
        false
    }
}
