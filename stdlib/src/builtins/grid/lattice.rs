//! The grid's cells: indices row by row over the area, their centres and their neighbours.

use nalgebra::Vector2;

use super::Grid;
use crate::builtins::drive::Conf;

/// The grid's cells by index, row by row, and their neighbours.
#[derive(Clone, Copy)]
pub(super) struct Lattice {
    grid: Grid,
    columns: i64,
    rows: i64,
}

impl Lattice {
    pub(super) fn of(grid: Grid) -> Lattice {
        let columns = ((grid.max.x - grid.min.x) / grid.step).ceil() as i64 + 1;
        let rows = ((grid.max.y - grid.min.y) / grid.step).ceil() as i64 + 1;
        Lattice { grid, columns, rows }
    }

    pub(super) fn count(&self) -> usize {
        (self.columns * self.rows) as usize
    }

    pub(super) fn cell_of(&self, q: &[f64]) -> usize {
        let c = ((q[0] - self.grid.min.x) / self.grid.step).round() as i64;
        let r = ((q[1] - self.grid.min.y) / self.grid.step).round() as i64;
        (r.clamp(0, self.rows - 1) * self.columns + c.clamp(0, self.columns - 1)) as usize
    }

    pub(super) fn point(&self, cell: usize) -> Vector2<f64> {
        let (c, r) = (cell as i64 % self.columns, cell as i64 / self.columns);
        Vector2::new(self.grid.min.x + c as f64 * self.grid.step, self.grid.min.y + r as f64 * self.grid.step)
    }

    /// The cells around `cell` and the step to each; `None` beyond the grid.
    pub(super) fn neighbours(&self, cell: usize) -> [Option<(usize, f64)>; 8] {
        let (c, r) = (cell as i64 % self.columns, cell as i64 / self.columns);
        [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)].map(|(dc, dr): (i64, i64)| {
            let (nc, nr) = (c + dc, r + dr);
            let inside = nc >= 0 && nr >= 0 && nc < self.columns && nr < self.rows;
            let length = if dc != 0 && dr != 0 { std::f64::consts::SQRT_2 } else { 1.0 };
            inside.then_some(((nr * self.columns + nc) as usize, length * self.grid.step))
        })
    }

    /// The cells of `approaches` and their neighbours: a search that ends at an approach
    /// reaches one of them.
    pub(super) fn rim(&self, approaches: &[Conf]) -> Vec<usize> {
        let mut rim = Vec::with_capacity(approaches.len() * 9);
        for approach in approaches {
            let cell = self.cell_of(approach);
            rim.push(cell);
            rim.extend(self.neighbours(cell).into_iter().flatten().map(|(neighbour, _)| neighbour));
        }
        rim
    }
}
