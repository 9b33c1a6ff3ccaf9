//! Every state a search has reached, stored once: the words of all states in one flat vector
//! (a fixed number per state), found again through a table from a state's hash to the first
//! state with that hash and a chain through the others. Half the memory of a map from cloned
//! states to ids, and no allocation per state.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::state::State;

/// A hasher for keys that are already well-mixed 64-bit hashes: it passes them through.
#[derive(Default)]
struct PassThrough(u64);

impl Hasher for PassThrough {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for byte in bytes {
            self.0 = (self.0 << 8) | u64::from(*byte);
        }
    }

    fn write_u64(&mut self, value: u64) {
        self.0 = value;
    }
}

/// A state's identity in a [`StateStore`].
pub type StateId = u32;

/// No next state in a hash chain.
const END: u32 = u32::MAX;

/// The states reached so far.
pub struct StateStore {
    words_per_state: usize,
    words: Vec<u64>,
    first_with_hash: HashMap<u64, StateId, BuildHasherDefault<PassThrough>>,
    next_with_hash: Vec<StateId>,
}

/// A 64-bit hash of a state's words (multiply-xorshift, as in FxHash, with a final mix so the
/// low bits the table uses depend on every word).
fn hash_words(words: &[u64]) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for word in words {
        hash = (hash.rotate_left(5) ^ word).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
    hash ^= hash >> 33;
    hash = hash.wrapping_mul(0xff51_afd7_ed55_8ccd);
    hash ^ (hash >> 33)
}

impl StateStore {
    /// An empty store for states over `facts` facts.
    pub fn new(facts: usize) -> StateStore {
        StateStore {
            words_per_state: facts.div_ceil(64).max(1),
            words: Vec::new(),
            first_with_hash: HashMap::default(),
            next_with_hash: Vec::new(),
        }
    }

    /// The number of states stored.
    pub fn len(&self) -> usize {
        self.next_with_hash.len()
    }

    /// Whether no state is stored.
    pub fn is_empty(&self) -> bool {
        self.next_with_hash.is_empty()
    }

    /// The words of state `id`.
    pub fn words(&self, id: StateId) -> &[u64] {
        let start = id as usize * self.words_per_state;
        &self.words[start..start + self.words_per_state]
    }

    /// State `id`.
    pub fn get(&self, id: StateId) -> State {
        State::from_words(self.words(id))
    }

    /// The id of `state` if it is stored.
    pub fn find(&self, state: &State) -> Option<StateId> {
        let words = state.words();
        let mut id = *self.first_with_hash.get(&hash_words(words))?;
        while id != END {
            if self.words(id) == words {
                return Some(id);
            }
            id = self.next_with_hash[id as usize];
        }
        None
    }

    /// Stores `state` unless it is stored; returns its id and whether it is new.
    pub fn insert(&mut self, state: &State) -> (StateId, bool) {
        if let Some(id) = self.find(state) {
            return (id, false);
        }
        let id = self.len() as StateId;
        let hash = hash_words(state.words());
        let previous = self.first_with_hash.insert(hash, id).unwrap_or(END);
        self.next_with_hash.push(previous);
        self.words.extend_from_slice(state.words());
        (id, true)
    }
}
