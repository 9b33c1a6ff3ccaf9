//! The memo of pure builtins: answers keyed by the exact question ([`CallKey`], a canonical
//! byte encoding of the builtin, its arguments and the world), shared by every copy of a scene;
//! and the grid cells that grid searches have checked, keyed by the world and the space.

use std::collections::hash_map::RandomState;
use std::collections::HashMap;
use std::hash::BuildHasher;
use std::sync::{Arc, Mutex};

use atamp_geometry::BodyId;
use atamp_keys::KeyBytes;

use crate::value::Value;

mod shared_grid;

use self::shared_grid::SharedGrid;
pub(crate) use self::shared_grid::{CellCheck, CheckedCells};

/// A builtin call in a world, as canonical bytes: its name, every argument, every body's name,
/// class, mobility and pose (planar and spatial), every robot's arm configuration and mount, and
/// the settings that shape the answer (`builtins::key` writes them). Two calls have equal keys
/// exactly when all of that is equal bit for bit, so the memo never answers one question with
/// another's answer; [`CallKey::seed`] hashes the bytes stably into the call's planner seed.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CallKey {
    bytes: KeyBytes,
}

impl CallKey {
    /// The key whose canonical bytes are `bytes`.
    pub fn new(bytes: KeyBytes) -> CallKey {
        CallKey { bytes }
    }

    /// The canonical bytes.
    pub fn as_bytes(&self) -> &[u8] {
        self.bytes.as_bytes()
    }

    /// The seed of the call's random choices: the stable hash (FNV-1a 64) of its bytes, the same
    /// on every machine and Rust version. Equal seeds of different keys are possible (64 bits)
    /// and harmless: the seed only seeds, it never identifies.
    pub fn seed(&self) -> u64 {
        self.bytes.stable_hash()
    }
}

/// A route's waypoints at the grid's resolution and the movable bodies it crosses.
pub type Crossings = (Vec<Vec<f64>>, Vec<BodyId>);

/// What a memoised builtin answered.
#[derive(Clone, Debug)]
pub enum Answer {
    /// A builtin's value.
    Value(Value),
    /// The route an obstruction query found, its waypoints and the movable bodies it crosses;
    /// `None` when fixed bodies allow none. Shared, so that the query for every obstacle in
    /// turn copies no waypoint.
    Route(Arc<Option<Crossings>>),
    /// A body's footprint on a crossing grid: the cells where the moving shape touches it.
    Footprint(Arc<Vec<u32>>),
}

/// Answers of the builtins that are pure functions of their arguments and of the world (drives,
/// obstruction queries), keyed by the whole question. Every copy of a scene shares them: the
/// candidates of one decision ask the same questions of the same world, and a body that moves
/// changes the key. Shapes, regions and types are not in the key, because a memo is shared only
/// by copies of one scene, whose bodies keep their shapes; another scene starts with
/// [`Memo::fresh`]. Bounded: it forgets everything when full, which changes no answer, only how
/// often it is computed. The map's hasher serves lookups only; nothing iterates it.
///
/// Beside the answers it keeps grids of checked cells, so that searches over one grid in one
/// world (the obstruction routes of every route variant, of every question about one target,
/// the drives from every start) check each cell once. A cell's check is a function of the
/// world, the space and the cell alone, so sharing it changes no route. The grids also keep the
/// regions that searches which found no route flooded, so that a later search from inside one
/// to goals outside it fails at once, as its own flood would.
#[derive(Clone, Debug, Default)]
pub struct Memo<S = RandomState> {
    entries: Arc<Mutex<HashMap<CallKey, Answer, S>>>,
    grids: Arc<Mutex<HashMap<CallKey, SharedGrid, S>>>,
}

impl<S: BuildHasher + Default> Memo<S> {
    /// How many answers are kept at most.
    const CAPACITY: usize = 4096;

    /// How many grids of checked cells are kept at most: a NAMO grid is about 10,000 cells.
    const GRID_CAPACITY: usize = 32;

    /// The answer kept for `key`.
    pub fn get(&self, key: &CallKey) -> Option<Answer> {
        self.entries.lock().ok()?.get(key).cloned()
    }

    /// Keeps an answer.
    pub fn put(&self, key: CallKey, answer: Answer) {
        if let Ok(mut entries) = self.entries.lock() {
            if entries.len() >= Self::CAPACITY {
                entries.clear();
            }
            entries.insert(key, answer);
        }
    }

    /// How many answers are kept now.
    pub fn len(&self) -> usize {
        self.entries.lock().map_or(0, |entries| entries.len())
    }

    /// Whether no answer is kept.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A memo of its own, shared with nothing.
    pub fn fresh() -> Memo<S> {
        Memo { entries: Arc::default(), grids: Arc::default() }
    }

    /// The cells checked so far in the grid of `cells` cells keyed by `key`, shared (a search
    /// lays its own checks over them); `None` when none are kept.
    pub(crate) fn checked_cells(&self, key: &CallKey, cells: usize) -> Option<Arc<CheckedCells>> {
        let grids = self.grids.lock().ok()?;
        grids.get(key).filter(|grid| grid.len() == cells).map(SharedGrid::checked)
    }

    /// Keeps the checks of `checked` (cell indices into `cells`) in the grid keyed by `key`.
    pub(crate) fn keep_checked_cells(&self, key: CallKey, cells: &CheckedCells, checked: &[usize]) {
        self.with_grid(key, cells.len(), |grid| grid.keep_checked(cells, checked));
    }

    /// Keeps `region`, the cells of a grid of `cells` cells that a search which found no route
    /// flooded (see [`SharedGrid::keep_closed_region`]).
    pub(crate) fn keep_closed_region(&self, key: CallKey, cells: usize, region: &[usize]) {
        self.with_grid(key, cells, |grid| grid.keep_closed_region(region));
    }

    /// Whether a search from cell `start` of the grid keyed by `key` is known to reach no cell
    /// of `rim` (see [`SharedGrid::closes_off`]); false when nothing is known.
    pub(crate) fn closes_off(&self, key: &CallKey, cells: usize, start: usize, rim: &[usize]) -> bool {
        let Ok(grids) = self.grids.lock() else { return false };
        grids.get(key).is_some_and(|grid| grid.len() == cells && grid.closes_off(start, rim))
    }

    /// Runs `change` on the grid of `cells` cells keyed by `key`, made when there is none (the
    /// grids forgotten when full); not when a grid of another size has the key.
    fn with_grid(&self, key: CallKey, cells: usize, change: impl FnOnce(&mut SharedGrid)) {
        let Ok(mut grids) = self.grids.lock() else { return };
        if !grids.contains_key(&key) && grids.len() >= Self::GRID_CAPACITY {
            grids.clear();
        }
        let grid = grids.entry(key).or_insert_with(|| SharedGrid::new(cells));
        if grid.len() == cells {
            change(grid);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::hash::{BuildHasherDefault, Hasher};

    use atamp_keys::KeyWriter;

    use super::*;

    /// A hasher under which every key collides, so only exact equality tells keys apart.
    #[derive(Default)]
    struct Colliding;

    impl Hasher for Colliding {
        fn finish(&self) -> u64 {
            7
        }

        fn write(&mut self, _: &[u8]) {}
    }

    fn key(name: &str, x: f64) -> CallKey {
        let mut bytes = KeyBytes::new();
        bytes.write_str(name);
        bytes.write_f64(x);
        CallKey::new(bytes)
    }

    #[test]
    fn keys_whose_hashes_collide_keep_their_own_answers() {
        let memo = Memo::<BuildHasherDefault<Colliding>>::fresh();
        let (a, b) = (key("std/base-to", 1.0), key("std/base-to", 1.0 + f64::EPSILON));
        memo.put(a.clone(), Answer::Value(Value::Real(1.0)));
        memo.put(b.clone(), Answer::Value(Value::Real(2.0)));
        assert_eq!(memo.len(), 2);
        assert!(matches!(memo.get(&a), Some(Answer::Value(Value::Real(x))) if x == 1.0));
        assert!(matches!(memo.get(&b), Some(Answer::Value(Value::Real(x))) if x == 2.0));
        assert!(memo.get(&key("std/base-visit", 1.0)).is_none());
    }

    #[test]
    fn copies_share_answers_and_a_fresh_memo_does_not() {
        let memo = Memo::<RandomState>::fresh();
        let copy = memo.clone();
        copy.put(key("std/base-to", 1.0), Answer::Footprint(Arc::new(vec![3])));
        assert!(matches!(memo.get(&key("std/base-to", 1.0)), Some(Answer::Footprint(c)) if *c == [3]));
        assert!(Memo::<RandomState>::fresh().is_empty());
    }

    #[test]
    fn checked_cells_are_shared_by_copies_and_only_the_checked_ones_are_kept() {
        let memo = Memo::<RandomState>::fresh();
        let grid = key("obstruction cells", 0.0);
        assert_eq!(memo.checked_cells(&grid, 3), None);
        let cells = vec![Some(CellCheck::Blocked), Some(CellCheck::Free(vec![BodyId(2)])), None];
        // Cell 1 stands for an exact pose, not its centre: the search leaves it out.
        memo.clone().keep_checked_cells(grid.clone(), &cells, &[0]);
        assert_eq!(
            memo.checked_cells(&grid, 3).as_deref(),
            Some(&vec![Some(CellCheck::Blocked), None, None])
        );
        // A grid of another size under the key is not this one.
        assert_eq!(memo.checked_cells(&grid, 4), None);
        assert!(memo.is_empty());
    }

    #[test]
    fn a_key_seeds_with_the_stable_hash_of_its_bytes() {
        let key = key("std/base-to", 1.5);
        assert_eq!(key.seed(), atamp_keys::stable_hash(key.as_bytes()));
        // Length 11, the name, then 1.5's bits: the same constant as atamp-keys's own test.
        assert_eq!(key.seed(), 11_313_101_994_357_881_036);
    }
}
