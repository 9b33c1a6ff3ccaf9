//! The open list of the best-first engines: several queues, each ordered by its own key (one per
//! evaluator, or g + h for A*), some taking only states reached by preferred operators. Queues
//! take turns: the one with the lowest priority count gives the next entry and its count goes
//! up by one; progress boosts the preferred queues by lowering their counts (Fast Downward's
//! alternation with boosting, Richter & Helmert 2009). Within a queue, equal keys come out in
//! insertion order, so every search is deterministic.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A queue key: compared first by the first value, then by the second (tie-breaking).
pub(crate) type Key = (u64, u64);

/// One queue of the alternation.
struct Queue<T> {
    heap: BinaryHeap<Reverse<(Key, u64, T)>>,
    preferred_only: bool,
    count: i64,
}

/// Queues taking turns.
pub(crate) struct AlternationOpenList<T> {
    queues: Vec<Queue<T>>,
    inserted: u64,
    boost: i64,
}

impl<T: Ord + Copy> AlternationOpenList<T> {
    /// Queues of which `preferred_only[i]` says whether queue `i` takes only preferred entries;
    /// progress lowers a preferred queue's count by `boost`.
    pub(crate) fn new(preferred_only: &[bool], boost: u64) -> AlternationOpenList<T> {
        let queues = preferred_only
            .iter()
            .map(|&preferred_only| Queue { heap: BinaryHeap::new(), preferred_only, count: 0 })
            .collect();
        AlternationOpenList { queues, inserted: 0, boost: boost as i64 }
    }

    /// The number of queues.
    pub(crate) fn queues(&self) -> usize {
        self.queues.len()
    }

    /// Whether queue `queue` takes only preferred entries.
    pub(crate) fn is_preferred_only(&self, queue: usize) -> bool {
        self.queues[queue].preferred_only
    }

    /// Adds `item` to queue `queue` with `key`.
    pub(crate) fn push(&mut self, queue: usize, key: Key, item: T) {
        self.inserted += 1;
        self.queues[queue].heap.push(Reverse((key, self.inserted, item)));
    }

    /// The next entry: from the non-empty queue with the lowest count (the first such on ties).
    pub(crate) fn pop(&mut self) -> Option<T> {
        let mut best: Option<usize> = None;
        for (index, queue) in self.queues.iter().enumerate() {
            if !queue.heap.is_empty() && best.is_none_or(|b| queue.count < self.queues[b].count) {
                best = Some(index);
            }
        }
        let queue = &mut self.queues[best?];
        queue.count += 1;
        queue.heap.pop().map(|Reverse((_, _, item))| item)
    }

    /// Rewards progress: the preferred queues get `boost` turns ahead.
    pub(crate) fn boost_preferred(&mut self) {
        for queue in self.queues.iter_mut().filter(|q| q.preferred_only) {
            queue.count -= self.boost;
        }
    }
}
