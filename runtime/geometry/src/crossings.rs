//! How many movable bodies stand between a planar shape and each body: the fewest a route over a
//! grid of the shape's positions (at a fixed yaw, as [`crate::route`] searches) must pass
//! through to touch the body. Fixed bodies are walls; a movable body costs one when the route
//! first overlaps it. A count of 0 means the body can be reached as things stand.
//!
//! This is the quantity a NAMO task's cost turns on (each body in the way is a move), computed
//! exactly at the grid's resolution and with no sampling, so it can serve as a learnt
//! estimator's feature: all bodies' counts come from one grid of overlaps and one cheap search
//! per body.

use nalgebra::Point2;

use crate::dimension::Planar;
use crate::error::GeometryError;
use crate::pose::pose2;
use crate::region::Region2;
use crate::route::grid_corners;
use crate::world::{BodyId, Mobility, Probe, World2};

/// The question: a shape at a yaw starting from a point, the area to grid and its step.
#[derive(Clone, Debug)]
pub struct CrossingQuery<'a> {
    /// The moving shape.
    pub probe: &'a Probe<Planar>,
    /// Its yaw while moving (rad).
    pub yaw: f64,
    /// Where it starts.
    pub from: Point2<f64>,
    /// The rectangle searched (a disk is searched over its bounding square).
    pub area: &'a Region2,
    /// The grid step (m).
    pub resolution: f64,
}

/// How near counts as touching: `within` keeps bodies strictly nearer than its margin, and an
/// overlap is at distance 0.
const TOUCH: f64 = 1e-9;

/// What a cell of the grid holds: a fixed body (no route passes), or the movable bodies the
/// shape overlaps there.
enum Cell {
    Wall,
    Overlaps(Vec<BodyId>),
}

/// For every movable body of `world` that `ignore` does not name (the moving shape's own body,
/// say): the fewest movable bodies, itself not counted, that a route from `query.from` must pass
/// through to overlap it; `None` when fixed bodies leave no route at all. In id order.
pub fn crossings_to_bodies(
    world: &World2,
    query: &CrossingQuery<'_>,
    ignore: impl Fn(BodyId) -> bool,
) -> Result<Vec<(BodyId, Option<u32>)>, GeometryError> {
    let (min, max) = grid_corners(query.area, query.resolution)?;
    let columns = ((max.x - min.x) / query.resolution).ceil() as i64 + 1;
    let rows = ((max.y - min.y) / query.resolution).ceil() as i64 + 1;
    // Each body marks the cells whose probe overlaps it: only cells within its bounds (grown by
    // the probe's own) can, so the grid costs a distance query per nearby cell and body, not a
    // broad-phase query per cell.
    let mut walls = vec![false; (columns * rows) as usize];
    let mut overlaps: Vec<Vec<BodyId>> = vec![Vec::new(); (columns * rows) as usize];
    let reach = query.probe.bounds(&pose2(0.0, 0.0, query.yaw));
    let column_of = |x: f64| ((x - min.x) / query.resolution).floor() as i64;
    let row_of = |y: f64| ((y - min.y) / query.resolution).floor() as i64;
    for (id, body) in world.bodies() {
        if ignore(id) {
            continue;
        }
        let bounds = body.probe.bounds(&body.pose);
        let (c0, c1) = (column_of(bounds.mins.x - reach.maxs.x), column_of(bounds.maxs.x - reach.mins.x) + 1);
        let (r0, r1) = (row_of(bounds.mins.y - reach.maxs.y), row_of(bounds.maxs.y - reach.mins.y) + 1);
        for r in r0.max(0)..=r1.min(rows - 1) {
            for c in c0.max(0)..=c1.min(columns - 1) {
                let cell = (r * columns + c) as usize;
                if walls[cell] {
                    continue;
                }
                let at = pose2(
                    min.x + c as f64 * query.resolution,
                    min.y + r as f64 * query.resolution,
                    query.yaw,
                );
                if world.distance_to(query.probe, &at, id)? < TOUCH {
                    match body.mobility {
                        Mobility::Fixed => walls[cell] = true,
                        Mobility::Movable => overlaps[cell].push(id),
                    }
                }
            }
        }
    }
    let cells: Vec<Cell> = walls
        .into_iter()
        .zip(overlaps)
        .map(|(wall, overlaps)| if wall { Cell::Wall } else { Cell::Overlaps(overlaps) })
        .collect();
    let start = {
        let c = ((query.from.x - min.x) / query.resolution).round() as i64;
        let r = ((query.from.y - min.y) / query.resolution).round() as i64;
        (r.clamp(0, rows - 1) * columns + c.clamp(0, columns - 1)) as usize
    };
    let grid = Grid { cells: &cells, columns, rows };
    let mut out = Vec::new();
    for (id, body) in world.bodies() {
        if body.mobility == Mobility::Movable && !ignore(id) {
            out.push((id, grid.fewest_crossings(start, id)));
        }
    }
    Ok(out)
}

struct Grid<'a> {
    cells: &'a [Cell],
    columns: i64,
    rows: i64,
}

impl Grid<'_> {
    /// Dial's algorithm over the cells (step costs are small whole numbers): the fewest bodies
    /// other than `target` entered on the way to a cell that overlaps `target`.
    fn fewest_crossings(&self, start: usize, target: BodyId) -> Option<u32> {
        let entered = |from: &[BodyId], to: &[BodyId]| {
            to.iter().filter(|id| **id != target && !from.contains(id)).count() as u32
        };
        let Cell::Overlaps(at_start) = &self.cells[start] else { return None };
        let mut best = vec![u32::MAX; self.cells.len()];
        best[start] = entered(&[], at_start);
        let mut buckets: Vec<Vec<usize>> = vec![vec![start]];
        let mut cost = 0usize;
        while cost < buckets.len() {
            while let Some(cell) = buckets[cost].pop() {
                if best[cell] as usize != cost {
                    continue;
                }
                let Cell::Overlaps(here) = &self.cells[cell] else { continue };
                if here.contains(&target) {
                    return Some(cost as u32);
                }
                let (c, r) = (cell as i64 % self.columns, cell as i64 / self.columns);
                for (dc, dr) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
                    let (nc, nr) = (c + dc, r + dr);
                    if nc < 0 || nr < 0 || nc >= self.columns || nr >= self.rows {
                        continue;
                    }
                    let next = (nr * self.columns + nc) as usize;
                    let Cell::Overlaps(there) = &self.cells[next] else { continue };
                    let reached = cost as u32 + entered(here, there);
                    if reached < best[next] {
                        best[next] = reached;
                        if buckets.len() <= reached as usize {
                            buckets.resize(reached as usize + 1, Vec::new());
                        }
                        buckets[reached as usize].push(next);
                    }
                }
            }
            cost += 1;
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::Shape2;

    /// A 6 × 4 room: a disk at (1, 2); a wall across x = 3 with a gap at the top that the box
    /// `plug` closes; `far` beyond the wall, `near` in the open, and `shut` boxed in by `plug`
    /// and `lid` (two to pass when the gap is closed twice over).
    fn room() -> Result<(World2, BodyId), GeometryError> {
        let mut w = World2::default();
        w.add("wall", "wall", Shape2::rectangle(0.2, 3.0), pose2(3.0, 1.5, 0.0), Mobility::Fixed)?;
        w.add("plug", "block", Shape2::rectangle(0.4, 1.0), pose2(3.0, 3.5, 0.0), Mobility::Movable)?;
        w.add("far", "block", Shape2::rectangle(0.4, 0.4), pose2(5.0, 1.0, 0.0), Mobility::Movable)?;
        w.add("near", "block", Shape2::rectangle(0.4, 0.4), pose2(1.0, 0.6, 0.0), Mobility::Movable)?;
        let robot =
            w.add("robot", "robot", Shape2::Disk { radius: 0.2 }, pose2(1.0, 2.0, 0.0), Mobility::Movable)?;
        Ok((w, robot))
    }

    fn counts(world: &World2, robot: BodyId) -> Result<Vec<(String, Option<u32>)>, GeometryError> {
        let probe = &world.body(robot)?.probe;
        let area = Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(6.0, 4.0) };
        let query =
            CrossingQuery { probe, yaw: 0.0, from: Point2::new(1.0, 2.0), area: &area, resolution: 0.1 };
        crossings_to_bodies(world, &query, |id| id == robot)?
            .into_iter()
            .map(|(id, n)| Ok((world.body(id)?.name.clone(), n)))
            .collect()
    }

    #[test]
    fn bodies_behind_a_closed_gap_cost_the_plug() -> Result<(), GeometryError> {
        let (mut world, robot) = room()?;
        let found = counts(&world, robot)?;
        let expected = [("plug", Some(0)), ("far", Some(1)), ("near", Some(0))];
        assert_eq!(found, expected.map(|(n, c)| (n.to_string(), c)));
        // With the plug gone, everything is in reach.
        let plug = world.find("plug").ok_or(GeometryError::UnknownBody(0))?;
        world.set_pose(plug, pose2(5.5, 3.5, 0.0))?;
        assert!(counts(&world, robot)?.iter().all(|(_, n)| *n == Some(0)));
        Ok(())
    }

    #[test]
    fn a_body_fixed_bodies_wall_in_has_no_route() -> Result<(), GeometryError> {
        let (mut world, robot) = room()?;
        world.add("cap", "wall", Shape2::rectangle(0.2, 1.0), pose2(3.0, 3.5, 0.0), Mobility::Fixed)?;
        let found = counts(&world, robot)?;
        assert!(found.contains(&("far".to_string(), None)), "{found:?}");
        Ok(())
    }
}
