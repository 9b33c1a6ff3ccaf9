//! How many movable bodies stand between a planar shape and each body: the fewest a route over a
//! grid of the shape's positions (at a fixed yaw, as [`crate::route`] searches) must pass
//! through to touch the body. Fixed bodies are walls; a movable body costs one when the route
//! first overlaps it. A count of 0 means the body can be reached as things stand.
//!
//! This is the quantity a NAMO task's cost turns on (each body in the way is a move), computed
//! exactly at the grid's resolution and with no sampling, so it can serve as a learnt
//! estimator's feature: all bodies' counts come from one grid of overlaps and one cheap search
//! per body. The grid is made of each body's footprint, the cells where the shape touches it,
//! which depends on that body's pose alone: a caller that keeps footprints
//! ([`crossings_to_bodies_with`]) recomputes only those of the bodies that moved.

use std::sync::Arc;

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
    crossings_to_bodies_with(world, query, ignore, |id| footprint(world, query, id).map(Arc::new))
}

/// The cells of the query's grid, by row-major index, where the shape touches body `id`: only
/// cells within the body's bounds (grown by the shape's own) can, so a footprint costs a
/// distance query per nearby cell, not a broad-phase query per cell.
pub fn footprint(world: &World2, query: &CrossingQuery<'_>, id: BodyId) -> Result<Vec<u32>, GeometryError> {
    let lattice = Lattice::of(query)?;
    let body = world.body(id)?;
    let reach = query.probe.bounds(&pose2(0.0, 0.0, query.yaw));
    let column_of = |x: f64| ((x - lattice.min.x) / query.resolution).floor() as i64;
    let row_of = |y: f64| ((y - lattice.min.y) / query.resolution).floor() as i64;
    let bounds = body.probe.bounds(&body.pose);
    let (c0, c1) = (column_of(bounds.mins.x - reach.maxs.x), column_of(bounds.maxs.x - reach.mins.x) + 1);
    let (r0, r1) = (row_of(bounds.mins.y - reach.maxs.y), row_of(bounds.maxs.y - reach.mins.y) + 1);
    let mut cells = Vec::new();
    for r in r0.max(0)..=r1.min(lattice.rows - 1) {
        for c in c0.max(0)..=c1.min(lattice.columns - 1) {
            let at = pose2(
                lattice.min.x + c as f64 * query.resolution,
                lattice.min.y + r as f64 * query.resolution,
                query.yaw,
            );
            if world.distance_to(query.probe, &at, id)? < TOUCH {
                cells.push((r * lattice.columns + c) as u32);
            }
        }
    }
    Ok(cells)
}

/// As [`crossings_to_bodies`], with each body's [`footprint`] from `footprint_of`, which may
/// keep them: a footprint is a function of the body's shape and pose, the shape and its yaw,
/// and the grid, never of the other bodies.
pub fn crossings_to_bodies_with(
    world: &World2,
    query: &CrossingQuery<'_>,
    ignore: impl Fn(BodyId) -> bool,
    mut footprint_of: impl FnMut(BodyId) -> Result<Arc<Vec<u32>>, GeometryError>,
) -> Result<Vec<(BodyId, Option<u32>)>, GeometryError> {
    let Lattice { min, columns, rows } = Lattice::of(query)?;
    // A cell in a fixed body's footprint is a wall; else it overlaps the movable bodies whose
    // footprints hold it, in id order.
    let mut walls = vec![false; (columns * rows) as usize];
    let mut overlaps: Vec<Vec<BodyId>> = vec![Vec::new(); (columns * rows) as usize];
    for (id, body) in world.bodies() {
        if ignore(id) {
            continue;
        }
        for &cell in footprint_of(id)?.iter() {
            let cell = cell as usize;
            match body.mobility {
                Mobility::Fixed => walls[cell] = true,
                Mobility::Movable => overlaps[cell].push(id),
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

/// The query's grid: its lowest corner and size.
struct Lattice {
    min: Point2<f64>,
    columns: i64,
    rows: i64,
}

impl Lattice {
    fn of(query: &CrossingQuery<'_>) -> Result<Lattice, GeometryError> {
        let (min, max) = grid_corners(query.area, query.resolution)?;
        let columns = ((max.x - min.x) / query.resolution).ceil() as i64 + 1;
        let rows = ((max.y - min.y) / query.resolution).ceil() as i64 + 1;
        Ok(Lattice { min, columns, rows })
    }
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
        // The start is queued at its own cost: the bodies it overlaps already count.
        let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); best[start] as usize + 1];
        buckets[best[start] as usize].push(start);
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
    fn kept_footprints_of_bodies_that_did_not_move_give_the_counts_of_fresh_ones() -> Result<(), GeometryError>
    {
        let (mut world, robot) = room()?;
        let area = Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(6.0, 4.0) };
        let probe = world.body(robot)?.probe.clone();
        let query = CrossingQuery {
            probe: &probe,
            yaw: 0.0,
            from: Point2::new(1.0, 2.0),
            area: &area,
            resolution: 0.1,
        };
        // Footprints kept by body and pose, as a memo would; the plug moves out and back.
        let mut kept: std::collections::HashMap<(BodyId, [u64; 3]), Arc<Vec<u32>>> = Default::default();
        let (mut computed, plug) = (0, world.find("plug").ok_or(GeometryError::UnknownBody(0))?);
        for at in [pose2(3.0, 3.5, 0.0), pose2(5.5, 3.5, 0.0), pose2(3.0, 3.5, 0.0)] {
            world.set_pose(plug, at)?;
            let with_kept = crossings_to_bodies_with(
                &world,
                &query,
                |id| id == robot,
                |id| {
                    let pose = world.body(id)?.pose;
                    let bits = [
                        pose.translation.x.to_bits(),
                        pose.translation.y.to_bits(),
                        pose.rotation.angle().to_bits(),
                    ];
                    if let Some(cells) = kept.get(&(id, bits)) {
                        return Ok(Arc::clone(cells));
                    }
                    computed += 1;
                    let cells = Arc::new(footprint(&world, &query, id)?);
                    kept.insert((id, bits), Arc::clone(&cells));
                    Ok(cells)
                },
            )?;
            assert_eq!(with_kept, crossings_to_bodies(&world, &query, |id| id == robot)?);
        }
        // Four bodies, then the plug at its new pose; its old footprint serves its return.
        assert_eq!(computed, 5);
        Ok(())
    }

    #[test]
    fn a_body_the_start_overlaps_counts_on_every_route_but_its_own() -> Result<(), GeometryError> {
        let (mut world, robot) = room()?;
        let near = world.find("near").ok_or(GeometryError::UnknownBody(0))?;
        world.set_pose(near, pose2(1.0, 2.0, 0.0))?;
        let expected = [("plug", Some(1)), ("far", Some(2)), ("near", Some(0))];
        assert_eq!(counts(&world, robot)?, expected.map(|(n, c)| (n.to_string(), c)));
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
