//! A grid that the searches in one world and one space share: the cells checked so far, and
//! the regions that searches which found no route flooded. A cell's check depends on the
//! world, the space and the cell alone; a flood that found no route reached every cell it
//! could, so a later search that starts inside it reaches no goal outside it or its rim.

/// One cell of a grid search's checks, at its centre: blocked, or free with the movable bodies
/// the robot touches there.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum CellCheck {
    Blocked,
    Free(Vec<atamp_geometry::BodyId>),
}

use std::sync::Arc;

/// A grid's cells by index, each checked or not yet (`None`).
pub(crate) type CheckedCells = Vec<Option<CellCheck>>;

/// What the searches over one grid have learnt.
#[derive(Clone, Debug)]
pub(crate) struct SharedGrid {
    /// Shared with the searches under way, which copy nothing; keeping checks copies the cells
    /// only while one holds them.
    cells: Arc<CheckedCells>,
    /// Each cell's closed region, numbered from 1; 0 where no search that failed reached it.
    regions: Vec<u32>,
    /// How many closed regions there are.
    region_count: u32,
}

impl SharedGrid {
    /// A grid of `cells` cells that nothing has checked.
    pub(crate) fn new(cells: usize) -> SharedGrid {
        SharedGrid { cells: Arc::new(vec![None; cells]), regions: vec![0; cells], region_count: 0 }
    }

    /// How many cells it has.
    pub(crate) fn len(&self) -> usize {
        self.cells.len()
    }

    /// The cells checked so far.
    pub(crate) fn checked(&self) -> Arc<CheckedCells> {
        Arc::clone(&self.cells)
    }

    /// Keeps the checks of `checked` (cell indices into `cells`) that are not kept yet.
    pub(crate) fn keep_checked(&mut self, cells: &CheckedCells, checked: &[usize]) {
        if checked.iter().all(|&cell| self.cells[cell].is_some()) {
            return;
        }
        let kept = Arc::make_mut(&mut self.cells);
        for &cell in checked {
            if kept[cell].is_none() {
                kept[cell] = cells[cell].clone();
            }
        }
    }

    /// Keeps `region`, every cell a search that found no route reached, from its start through
    /// cells free at their centres. Regions stay disjoint and whole: one that meets a region
    /// kept already (a flood from inside it, perhaps smaller where its start was pinned) is
    /// not kept, so that every kept region holds each cell of its flood.
    pub(crate) fn keep_closed_region(&mut self, region: &[usize]) {
        if region.is_empty() || region.iter().any(|&cell| self.regions[cell] != 0) {
            return;
        }
        self.region_count += 1;
        for &cell in region {
            self.regions[cell] = self.region_count;
        }
    }

    /// Whether a search from `start` is known to reach none of `rim`: `start` lies in a closed
    /// region and no cell of `rim` does. The caller gives every goal cell with its neighbours,
    /// since a search enters a goal cell from a neighbour it reached.
    pub(crate) fn closes_off(&self, start: usize, rim: &[usize]) -> bool {
        let region = self.regions[start];
        region != 0 && rim.iter().all(|&cell| self.regions[cell] != region)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_region_closes_off_only_cells_outside_it_and_meeting_regions_are_not_kept() {
        let mut grid = SharedGrid::new(10);
        // Nothing is known of a start outside every region.
        assert!(!grid.closes_off(0, &[5]));
        grid.keep_closed_region(&[0, 1, 2]);
        assert!(grid.closes_off(1, &[5, 6]));
        assert!(!grid.closes_off(1, &[5, 2]));
        // A flood meeting the region is not kept, so the region stays whole.
        grid.keep_closed_region(&[2, 3]);
        assert!(!grid.closes_off(3, &[9]));
        assert!(grid.closes_off(0, &[3]));
        // A disjoint one is, and the first does not close off the second's cells from its own.
        grid.keep_closed_region(&[7, 8]);
        assert!(grid.closes_off(7, &[0]));
        assert!(!grid.closes_off(8, &[7]));
    }

    #[test]
    fn only_unkept_checks_are_kept() {
        let mut grid = SharedGrid::new(3);
        let mut cells = vec![Some(CellCheck::Blocked), Some(CellCheck::Free(Vec::new())), None];
        grid.keep_checked(&cells, &[0]);
        cells[0] = Some(CellCheck::Free(Vec::new()));
        grid.keep_checked(&cells, &[0, 1]);
        assert_eq!(*grid.checked(), vec![Some(CellCheck::Blocked), Some(CellCheck::Free(Vec::new())), None]);
    }
}
