//! Whether a planar shape can travel between two points without touching a body: a flood fill
//! over a grid of its positions at a fixed yaw. This answers "does this obstacle block every
//! route?" (run it with and without the obstacle) deterministically and with no sampling, which
//! a probabilistic planner cannot: its failure within a budget proves nothing.
//!
//! The grid is resolution-complete: a corridor at least `resolution` wider than the shape is
//! found; narrower ones may be missed.

use std::collections::VecDeque;

use nalgebra::Point2;

use crate::dimension::Planar;
use crate::error::GeometryError;
use crate::pose::pose2;
use crate::region::Region2;
use crate::world::{Body, BodyId, Probe, World2};

/// The grid and the question: a shape at a yaw, two points, the area to search and its step.
#[derive(Clone, Debug)]
pub struct RouteQuery<'a> {
    /// The moving shape.
    pub probe: &'a Probe<Planar>,
    /// Its yaw while moving (rad).
    pub yaw: f64,
    /// Where it starts.
    pub from: Point2<f64>,
    /// Where it must get to.
    pub to: Point2<f64>,
    /// The rectangle the search stays in (only `Region2::Rect` bounds are gridded; a disk or a
    /// union is searched over its bounding rectangle).
    pub area: &'a Region2,
    /// The grid step (m).
    pub resolution: f64,
}

/// The corners of the rectangle a grid over `area` spans (a disk's bounding square, a union's
/// bounding rectangle), refusing an empty area or a step that is not positive.
pub(crate) fn grid_corners(
    area: &Region2,
    resolution: f64,
) -> Result<(Point2<f64>, Point2<f64>), GeometryError> {
    let (min, max) = area.bounding_rect().ok_or(GeometryError::EmptyRegion)?;
    if resolution <= 0.0 || max.x <= min.x || max.y <= min.y {
        return Err(GeometryError::EmptyRegion);
    }
    Ok((min, max))
}

/// Whether the shape can move from `from` to `to` through positions free of every body `keep`
/// accepts. The start and goal poses themselves must be free.
pub fn route_exists(
    world: &World2,
    query: &RouteQuery<'_>,
    keep: impl Fn(BodyId, &Body<Planar>) -> bool,
) -> Result<bool, GeometryError> {
    let (min, max) = grid_corners(query.area, query.resolution)?;
    let free_at = |p: Point2<f64>| world.is_free(query.probe, &pose2(p.x, p.y, query.yaw), &keep);
    if !free_at(query.from)? || !free_at(query.to)? {
        return Ok(false);
    }
    let columns = ((max.x - min.x) / query.resolution).ceil() as i64 + 1;
    let rows = ((max.y - min.y) / query.resolution).ceil() as i64 + 1;
    let cell_of = |p: Point2<f64>| {
        let c = ((p.x - min.x) / query.resolution).round() as i64;
        let r = ((p.y - min.y) / query.resolution).round() as i64;
        (c.clamp(0, columns - 1), r.clamp(0, rows - 1))
    };
    let centre = |(c, r): (i64, i64)| {
        Point2::new(min.x + c as f64 * query.resolution, min.y + r as f64 * query.resolution)
    };
    let index = |(c, r): (i64, i64)| (r * columns + c) as usize;
    // 0: not yet seen, 1: free and reached, 2: blocked.
    let mut state = vec![0u8; (columns * rows) as usize];
    let (start, goal) = (cell_of(query.from), cell_of(query.to));
    // The start and goal cells stand for the exact start and goal, which are free.
    let mut queue = VecDeque::from([start]);
    state[index(start)] = 1;
    while let Some((c, r)) = queue.pop_front() {
        if (c, r) == goal {
            return Ok(true);
        }
        for (dc, dr) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let next = (c + dc, r + dr);
            if next.0 < 0 || next.1 < 0 || next.0 >= columns || next.1 >= rows || state[index(next)] != 0 {
                continue;
            }
            let free = next == goal || free_at(centre(next))?;
            state[index(next)] = if free { 1 } else { 2 };
            if free {
                queue.push_back(next);
            }
        }
    }
    Ok(false)
}
