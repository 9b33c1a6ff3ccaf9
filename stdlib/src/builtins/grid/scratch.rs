//! The grid search's working arrays, kept by each thread between searches. A search reaches a
//! few hundred of its grid's 20,000 states, so a reused scratch resets only what the last
//! search wrote instead of setting every state up afresh.

use std::cell::RefCell;

use super::open_list::OpenList;
use crate::memo::CheckedCells;

/// The arrays over a grid's states (cell and phase) of one search.
pub(super) struct Work {
    /// Each state's estimate of the rest of the way; NaN where not computed.
    pub estimates: Vec<f64>,
    /// Each state's cheapest cost found; infinite where not reached.
    pub cost: Vec<f64>,
    /// The state each was reached from; `usize::MAX` for none.
    pub parent: Vec<usize>,
    /// Every state given a cost, once each, in the order it first got one.
    pub reached: Vec<usize>,
    /// Whether a cell holds an approach.
    pub is_approach: Vec<bool>,
    pub open: OpenList,
}

impl Work {
    /// Gives `state` the cost `cost`, reached from `parent`.
    pub(super) fn reach(&mut self, state: usize, cost: f64, parent: usize) {
        if self.cost[state] == f64::INFINITY {
            self.reached.push(state);
        }
        self.cost[state] = cost;
        self.parent[state] = parent;
    }
}

/// A search's working arrays and its own cell checks.
pub(super) struct Scratch {
    pub work: Work,
    /// The cells this search checked or pinned, over the shared grid's.
    pub own: CheckedCells,
    /// The cells set in `own` (and in `is_approach`).
    pub owned: Vec<usize>,
}

impl Scratch {
    fn new(cells: usize) -> Scratch {
        let states = cells * 2;
        Scratch {
            work: Work {
                estimates: vec![f64::NAN; states],
                cost: vec![f64::INFINITY; states],
                parent: vec![usize::MAX; states],
                reached: Vec::new(),
                is_approach: vec![false; cells],
                open: OpenList::new(states),
            },
            own: vec![None; cells],
            owned: Vec::new(),
        }
    }

    /// Undoes what the last search wrote.
    fn reset(&mut self) {
        let work = &mut self.work;
        for state in work.reached.drain(..) {
            work.estimates[state] = f64::NAN;
            work.cost[state] = f64::INFINITY;
            work.parent[state] = usize::MAX;
        }
        work.open.clear();
        for cell in self.owned.drain(..) {
            self.own[cell] = None;
            work.is_approach[cell] = false;
        }
    }
}

thread_local! {
    static SCRATCH: RefCell<Option<Scratch>> = const { RefCell::new(None) };
}

/// Runs `search` with a clean scratch for a grid of `cells` cells: this thread's, reset, when
/// it has one of that size and no search of the thread holds it; else a new one.
pub(super) fn with_scratch<R>(cells: usize, search: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with(|slot| match slot.try_borrow_mut() {
        Ok(mut slot) => {
            let scratch = match slot.take() {
                Some(mut scratch) if scratch.own.len() == cells => {
                    // Reset before, not after: a search that failed part-way left its writes
                    // listed.
                    scratch.reset();
                    slot.insert(scratch)
                }
                _ => slot.insert(Scratch::new(cells)),
            };
            search(scratch)
        }
        Err(_) => search(&mut Scratch::new(cells)),
    })
}
