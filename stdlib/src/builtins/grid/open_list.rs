//! The grid search's open list: a four-way heap of states ordered by the lowest estimate, then
//! the lowest state index, holding each state at most once. A cheaper path to a queued state
//! moves its entry up instead of queueing the state again, so the heap never holds stale entries
//! and pops states in the order a heap of every push would pop its live ones. The order of
//! entries is total (no two share a state), so the heap's shape never shows in what it pops: a
//! four-way heap pops as a binary one would, through half as many levels.

use std::cmp::Ordering;

/// Where a state is not queued.
const NOT_QUEUED: u32 = u32::MAX;

/// How many children an entry of the heap has.
const ARITY: usize = 4;

/// The open list of a search over `states` states.
pub(super) struct OpenList {
    /// (estimate, state), a four-way min-heap.
    heap: Vec<(f64, usize)>,
    /// Each state's index in `heap`, or [`NOT_QUEUED`].
    position: Vec<u32>,
}

/// The order of entries: the lower estimate first, then the lower state.
fn before(a: (f64, usize), b: (f64, usize)) -> bool {
    a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)) == Ordering::Less
}

impl OpenList {
    /// An empty list for states `0..states`.
    pub(super) fn new(states: usize) -> OpenList {
        OpenList { heap: Vec::new(), position: vec![NOT_QUEUED; states] }
    }

    /// Queues `state` with `estimate`, or, when it is queued already, gives it `estimate`: the
    /// search only ever lowers a queued state's estimate (a cheaper path, the same estimate of
    /// what remains).
    pub(super) fn queue(&mut self, state: usize, estimate: f64) {
        let at = match self.position[state] {
            NOT_QUEUED => {
                self.heap.push((estimate, state));
                self.heap.len() - 1
            }
            at => at as usize,
        };
        self.sift_up(at, (estimate, state));
    }

    /// Empties the list.
    pub(super) fn clear(&mut self) {
        for (_, state) in self.heap.drain(..) {
            self.position[state] = NOT_QUEUED;
        }
    }

    /// The first state, taken off the list.
    pub(super) fn pop(&mut self) -> Option<usize> {
        let last = self.heap.pop()?;
        let Some(&(_, first)) = self.heap.first() else {
            self.position[last.1] = NOT_QUEUED;
            return Some(last.1);
        };
        self.position[first] = NOT_QUEUED;
        self.sift_down(0, last);
        Some(first)
    }

    /// Puts `entry` at `at` or above, moving the entries it goes before down into the hole.
    fn sift_up(&mut self, mut at: usize, entry: (f64, usize)) {
        while at > 0 {
            let parent = (at - 1) / ARITY;
            if !before(entry, self.heap[parent]) {
                break;
            }
            self.place(at, self.heap[parent]);
            at = parent;
        }
        self.place(at, entry);
    }

    /// Puts `entry` at `at` or below, moving up the first child while it goes before `entry`.
    fn sift_down(&mut self, mut at: usize, entry: (f64, usize)) {
        let len = self.heap.len();
        loop {
            let children = ARITY * at + 1..(ARITY * at + 1 + ARITY).min(len);
            let Some(first) = children.reduce(|a, b| if before(self.heap[b], self.heap[a]) { b } else { a })
            else {
                break;
            };
            if !before(self.heap[first], entry) {
                break;
            }
            self.place(at, self.heap[first]);
            at = first;
        }
        self.place(at, entry);
    }

    fn place(&mut self, at: usize, entry: (f64, usize)) {
        self.heap[at] = entry;
        self.position[entry.1] = at as u32;
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BinaryHeap;

    use super::*;

    /// An entry of a plain heap, popped lowest estimate first, then lowest state: the order of
    /// the open list.
    #[derive(PartialEq)]
    struct Entry(f64, usize);

    impl Eq for Entry {}

    impl Ord for Entry {
        fn cmp(&self, other: &Entry) -> Ordering {
            other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
        }
    }

    impl PartialOrd for Entry {
        fn partial_cmp(&self, other: &Entry) -> Option<Ordering> {
            Some(self.cmp(other))
        }
    }

    #[test]
    fn it_pops_the_live_entries_of_a_heap_of_every_push_in_their_order() {
        // A fixed stream of queueings, some lowering a queued state, with ties in estimate,
        // interleaved with pops; a plain heap of every push, skipping stale entries, is the
        // reference.
        let (states, mut draw) = (4096usize, 0x2545_f491_4f6c_dd1du64);
        let mut next = move || {
            draw ^= draw << 13;
            draw ^= draw >> 7;
            draw ^= draw << 17;
            draw
        };
        let (mut list, mut reference) = (OpenList::new(states), BinaryHeap::new());
        let mut best = vec![f64::INFINITY; states];
        let (mut popped, mut expected) = (Vec::new(), Vec::new());
        for _ in 0..5000 {
            if next() % 3 == 0 {
                popped.push(list.pop());
                let live = loop {
                    match reference.pop() {
                        Some(Entry(e, s)) if e > best[s] => continue,
                        // As in the search, a popped state keeps its best: only a cheaper
                        // path queues it again.
                        Some(Entry(_, s)) => break Some(s),
                        None => break None,
                    }
                };
                expected.push(live);
            } else {
                let state = (next() % states as u64) as usize;
                // Estimates on a coarse scale, so that ties are common.
                let estimate = (next() % 32) as f64;
                if estimate < best[state] {
                    best[state] = estimate;
                    list.queue(state, estimate);
                    reference.push(Entry(estimate, state));
                }
            }
        }
        assert_eq!(popped, expected);
        assert!(popped.iter().flatten().count() > 1000, "the stream pops often");
    }
}
