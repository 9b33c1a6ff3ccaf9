//! States of a ground task, and what can be asked of one: does a condition hold, what does an
//! operator change, which derived facts follow.

use atamp_compiler::ground::{FactId, GroundCondition, GroundTask, Operator};

/// A state: one bit per fact.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct State {
    bits: Vec<u64>,
}

impl State {
    /// The state where no fact holds.
    pub fn empty(facts: usize) -> State {
        // At least one word, so that every state of a task has the same number of words.
        State { bits: vec![0; facts.div_ceil(64).max(1)] }
    }

    /// Whether `fact` holds.
    pub fn holds(&self, fact: FactId) -> bool {
        let index = fact.0 as usize;
        self.bits.get(index / 64).is_some_and(|word| word >> (index % 64) & 1 == 1)
    }

    /// A state from its words, as [`State::words`] gives them.
    pub fn from_words(words: &[u64]) -> State {
        State { bits: words.to_vec() }
    }

    /// The bits, 64 facts a word, fact 0 in the lowest bit of the first word.
    pub fn words(&self) -> &[u64] {
        &self.bits
    }

    /// The facts that hold, in increasing order.
    pub fn facts(&self) -> impl Iterator<Item = FactId> + '_ {
        self.bits.iter().enumerate().flat_map(|(index, &word)| {
            let mut rest = word;
            std::iter::from_fn(move || {
                (rest != 0).then(|| {
                    let bit = rest.trailing_zeros();
                    rest &= rest - 1;
                    FactId(index as u32 * 64 + bit)
                })
            })
        })
    }

    /// Makes `fact` hold or not.
    pub fn set(&mut self, fact: FactId, value: bool) {
        let index = fact.0 as usize;
        if let Some(word) = self.bits.get_mut(index / 64) {
            if value {
                *word |= 1 << (index % 64);
            } else {
                *word &= !(1 << (index % 64));
            }
        }
    }
}

/// A ground task prepared for search: which facts are derived, and the initial state.
pub struct SearchTask<'t> {
    /// The ground task.
    pub task: &'t GroundTask,
    /// Whether each fact is the head of some axiom.
    pub derived: Vec<bool>,
}

impl<'t> SearchTask<'t> {
    /// Prepares `task`.
    pub fn new(task: &'t GroundTask) -> SearchTask<'t> {
        let mut derived = vec![false; task.facts.len()];
        for axiom in &task.axioms {
            derived[axiom.head.0 as usize] = true;
        }
        SearchTask { task, derived }
    }

    /// The initial state, derived facts included.
    pub fn initial_state(&self) -> State {
        self.state_of(&self.task.initial)
    }

    /// The state where exactly `facts` and the facts they derive hold.
    pub fn state_of(&self, facts: &[FactId]) -> State {
        let mut state = State::empty(self.task.facts.len());
        for fact in facts {
            state.set(*fact, true);
        }
        self.derive(&mut state);
        state
    }

    /// The facts of `state` that are not derived, in increasing order: what the state is
    /// made of, the derived facts following from them.
    pub fn basic_facts(&self, state: &State) -> Vec<FactId> {
        state.facts().filter(|fact| !self.derived.get(fact.0 as usize).copied().unwrap_or(false)).collect()
    }

    /// Recomputes the derived facts of `state`: all false, then every axiom whose body holds
    /// sets its head, until nothing changes. This is the least fixpoint, exact for axioms that
    /// do not depend on negated derived facts (stratified evaluation comes with the landmark
    /// slice).
    pub fn derive(&self, state: &mut State) {
        if self.task.axioms.is_empty() {
            return;
        }
        for (index, derived) in self.derived.iter().enumerate() {
            if *derived {
                state.set(FactId(index as u32), false);
            }
        }
        loop {
            let mut changed = false;
            for axiom in &self.task.axioms {
                if !state.holds(axiom.head) && holds(&axiom.body, state) {
                    state.set(axiom.head, true);
                    changed = true;
                }
            }
            if !changed {
                return;
            }
        }
    }

    /// Whether `operator` is applicable in `state`.
    pub fn applicable(&self, operator: &Operator, state: &State) -> bool {
        holds(&operator.precondition, state)
    }

    /// The state `operator` leads to from `state`: every effect whose condition holds in
    /// `state` applies, deletes before adds (so an add wins), then derived facts follow.
    pub fn apply(&self, operator: &Operator, state: &State) -> State {
        let mut next = state.clone();
        for effect in operator.effects.iter().filter(|e| !e.value && holds(&e.condition, state)) {
            next.set(effect.fact, false);
        }
        for effect in operator.effects.iter().filter(|e| e.value && holds(&e.condition, state)) {
            next.set(effect.fact, true);
        }
        self.derive(&mut next);
        next
    }

    /// Whether `state` satisfies the goal.
    pub fn is_goal(&self, state: &State) -> bool {
        holds(&self.task.goal, state)
    }
}

/// Whether a ground condition holds in `state`.
pub fn holds(condition: &GroundCondition, state: &State) -> bool {
    match condition {
        GroundCondition::True => true,
        GroundCondition::False => false,
        GroundCondition::Literal(fact, value) => state.holds(*fact) == *value,
        GroundCondition::And(parts) => parts.iter().all(|p| holds(p, state)),
        GroundCondition::Or(parts) => parts.iter().any(|p| holds(p, state)),
    }
}
