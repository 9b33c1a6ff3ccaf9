//! Grid routes for a robot's base: A* over the grid of positions that
//! `atamp_geometry::route::route_exists` floods, at the robot's starting heading, with every cell
//! checked by the same motion checks as a drive. A sampling planner's failure within its budget
//! proves nothing; a grid search that finds no route proves that none exists at the grid's
//! resolution. So drives fall back to it when RRT-Connect fails, and the obstruction query uses
//! it to find the route that crosses the fewest movable bodies.
//!
//! A route may go through movable bodies the space lets it pass through (a space that ignores
//! them): entering a cell where the robot touches a body it did not touch in the cell before
//! costs [`CROSSING`] metres, so the cheapest route crosses the fewest bodies, then is shortest.
//! A route variant other than 0 weighs each body's crossing a little differently (at most
//! [`TIE_WEIGHT`] more), so that among routes crossing equally many bodies it picks a set of
//! bodies by their weights instead of the shortest route.
//!
//! A search may share its cell checks through the scene's memo ([`SharedCells`]): the searches
//! of every variant of one question, and of every question in one world and space, then check
//! each cell once. A search there that finds no route keeps the region it flooded, and a later
//! one from inside that region to goals beyond its rim fails without searching: drives that
//! RRT-Connect failed, from one start to each of the blocks walled off from it, flood the
//! start's region once, not once a block.

mod lattice;
mod open_list;
mod scratch;

use std::sync::Arc;

use atamp_geometry::BodyId;
use atamp_motion::space::{edge_is_valid, ConfigurationSpace};
use atamp_motion::Se2Space;
use nalgebra::{Point2, Vector2};

use self::lattice::Lattice;
use self::scratch::{with_scratch, Work};
use super::drive::Conf;
use super::key::call_key_unposed;
use crate::error::BuiltinError;
use crate::memo::{CallKey, CellCheck, CheckedCells, Memo};
use crate::scene::Scene;
use crate::value::Value;

/// The metres a route pays for each movable body it enters: more than any route in a room is
/// long, so that fewer crossings always win.
const CROSSING: f64 = 1.0e4;

/// The most a route variant adds to one crossing's cost, as a share of [`CROSSING`]: small
/// enough that crossing one body more always costs more than any weighing of one fewer, for
/// up to 15 bodies crossed.
const TIE_WEIGHT: f64 = 1.0 / 16.0;

/// What entering `body` costs a route of variant `variant`: [`CROSSING`], times a weight in
/// [1, 1 + [`TIE_WEIGHT`]) drawn from the variant and the body for variants other than 0.
fn crossing_cost(variant: u64, body: BodyId) -> f64 {
    if variant == 0 {
        return CROSSING;
    }
    let draw = atamp_keys::derive_seed(variant, body.0 as u64);
    let unit = (draw >> 11) as f64 / (1u64 << 53) as f64;
    CROSSING * (1.0 + TIE_WEIGHT * unit)
}

/// The grid: a rectangle and its step (m).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid {
    pub min: Point2<f64>,
    pub max: Point2<f64>,
    pub step: f64,
}

/// A route found on the grid.
#[derive(Clone, Debug)]
pub(crate) struct GridRoute {
    /// The start, the centre of every cell passed, the approach, more cells, and `then` if any:
    /// the route at the grid's resolution, before smoothing.
    pub waypoints: Vec<Conf>,
    /// Where in `waypoints` the approach is.
    pub approach_at: usize,
    /// Which approach it is.
    pub approach: usize,
    /// The movable bodies the robot touches along it, in the order it meets them.
    pub crossed: Vec<BodyId>,
}

/// Where a search finds the cells other searches checked, and keeps its own: a memo and the
/// key of the grid, which must name everything a cell's check depends on (the world, the
/// robot, the space's obstacles, the heading and the grid).
pub(crate) struct SharedCells<'m> {
    memo: &'m Memo,
    key: CallKey,
}

impl<'m> SharedCells<'m> {
    /// The shared grid of `robot`'s base at heading `yaw` in `scene`'s world, in the space
    /// `space` names (with the bodies in `bodies`, such as an obstacle added or ignored): the
    /// key holds the world but the robot's own pose, which no cell's check depends on, and the
    /// settings, which fix the grid.
    pub(crate) fn of(
        scene: &'m Scene,
        space: &str,
        robot: &str,
        yaw: f64,
        bodies: &[&str],
    ) -> SharedCells<'m> {
        let mut question = vec![Value::Object(robot.to_string()), Value::Real(yaw)];
        question.extend(bodies.iter().map(|body| Value::Object(body.to_string())));
        let key = call_key_unposed(scene, &format!("grid cells: {space}"), &question, Some(robot));
        SharedCells { memo: &scene.memo, key }
    }
}

/// The grid's cells and their checks, filled as the search reaches them: the shared grid's,
/// under the search's own.
struct Cells<'s, 'w> {
    space: &'s Se2Space<'w>,
    lattice: Lattice,
    yaw: f64,
    /// The shared grid's checks when the search began.
    shared: Option<Arc<CheckedCells>>,
    /// The search's own checks and pins (the scratch's, all `None` at the start).
    own: &'s mut CheckedCells,
    /// The cells set in `own`.
    owned: &'s mut Vec<usize>,
    /// The cells this search checked at their centres, for the shared grid (pinned cells stand
    /// for exact poses and stay out of it).
    checked: Vec<usize>,
}

impl Cells<'_, '_> {
    /// The check of `cell`, if any: the search's own, else the shared grid's.
    fn check(&self, cell: usize) -> Option<&CellCheck> {
        self.own[cell].as_ref().or_else(|| self.shared.as_ref().and_then(|shared| shared[cell].as_ref()))
    }

    fn set(&mut self, cell: usize, check: CellCheck) {
        self.own[cell] = Some(check);
        self.owned.push(cell);
    }

    fn cell_of(&self, q: &[f64]) -> usize {
        self.lattice.cell_of(q)
    }

    fn centre(&self, cell: usize) -> Conf {
        let p = self.point(cell);
        vec![p.x, p.y, self.yaw]
    }

    fn point(&self, cell: usize) -> Vector2<f64> {
        self.lattice.point(cell)
    }

    /// The movable bodies the robot touches in `cell`, `None` when it is blocked.
    fn touched(&mut self, cell: usize) -> Result<Option<&[BodyId]>, BuiltinError> {
        if self.check(cell).is_none() {
            let q = self.centre(cell);
            let check = if self.space.is_valid(&q)? {
                CellCheck::Free(self.space.movable_collisions(&q)?)
            } else {
                CellCheck::Blocked
            };
            self.set(cell, check);
            self.checked.push(cell);
        }
        Ok(match self.check(cell) {
            Some(CellCheck::Free(bodies)) => Some(bodies),
            _ => None,
        })
    }

    /// Marks `cell` free with the bodies the exact configuration `q` touches: the start, the
    /// approaches and the end stand for their cells.
    fn pin(&mut self, cell: usize, q: &[f64]) -> Result<(), BuiltinError> {
        let check = CellCheck::Free(self.space.movable_collisions(q)?);
        self.set(cell, check);
        Ok(())
    }

    fn neighbours(&self, cell: usize) -> [Option<(usize, f64)>; 8] {
        self.lattice.neighbours(cell)
    }
}

/// How a search ended.
enum Searched {
    Found(GridRoute),
    /// The open list ran dry: no route. The cells the search reached before any approach, which
    /// are the whole region it could flood when no leg follows.
    Exhausted {
        reached: Vec<usize>,
    },
}

/// The route from `start` to one of `approaches` (the first valid one of the cheapest), and on
/// to `then` when given, over the grid; `None` when the space's obstacles allow none at the
/// grid's resolution. Cells are positions at the start's heading. Crossings of movable bodies
/// are weighed as route variant `variant` says (0: all alike). With `shared`, cells checked by
/// earlier searches there are not checked again, and this search's checks are kept there.
pub(crate) fn grid_route(
    space: &Se2Space<'_>,
    grid: Grid,
    start: &[f64],
    approaches: &[Conf],
    then: Option<&[f64]>,
    variant: u64,
    shared: Option<&SharedCells<'_>>,
) -> Result<Option<GridRoute>, BuiltinError> {
    if grid.step <= 0.0 || grid.max.x <= grid.min.x || grid.max.y <= grid.min.y || start.len() != 3 {
        return Err(BuiltinError::BadArguments {
            builtin: "grid route",
            problem: "needs a non-empty area, a positive step and an SE(2) start".to_string(),
        });
    }
    if !space.is_valid(start)? || then.map(|t| space.is_valid(t)).transpose()? == Some(false) {
        return Ok(None);
    }
    let lattice = Lattice::of(grid);
    let count = lattice.count();
    if let Some(shared) = shared {
        // A route with no onward leg ends in a goal cell, entered from a neighbour.
        let start_cell = lattice.cell_of(start);
        if then.is_none() && shared.memo.closes_off(&shared.key, count, start_cell, &lattice.rim(approaches))
        {
            return Ok(None);
        }
    }
    let checked_before = shared.and_then(|s| s.memo.checked_cells(&s.key, count));
    with_scratch(count, |scratch| {
        let mut cells = Cells {
            space,
            lattice,
            yaw: start[2],
            shared: checked_before,
            own: &mut scratch.own,
            owned: &mut scratch.owned,
            checked: Vec::new(),
        };
        let searched = search(&mut cells, &mut scratch.work, start, approaches, then, variant)?;
        if let Some(shared) = shared {
            // Let go of the shared grid's checks first, so that keeping these copies none.
            let Cells { shared: checked_before, own, checked, .. } = cells;
            drop(checked_before);
            shared.memo.keep_checked_cells(shared.key.clone(), own, &checked);
            if let (Searched::Exhausted { reached }, None) = (&searched, then) {
                shared.memo.keep_closed_region(shared.key.clone(), count, reached);
            }
        }
        Ok(match searched {
            Searched::Found(route) => Some(route),
            Searched::Exhausted { .. } => None,
        })
    })
}

/// The A* search of [`grid_route`] over `cells`.
fn search(
    cells: &mut Cells<'_, '_>,
    work: &mut Work,
    start: &[f64],
    approaches: &[Conf],
    then: Option<&[f64]>,
    variant: u64,
) -> Result<Searched, BuiltinError> {
    let space = cells.space;
    // The valid approaches, by cell; the first approach of a cell stands for it.
    let mut goals: Vec<(usize, usize)> = Vec::new();
    for (index, approach) in approaches.iter().enumerate() {
        let cell = cells.cell_of(approach);
        if space.is_valid(approach)? && !goals.iter().any(|(c, _)| *c == cell) {
            goals.push((cell, index));
        }
    }
    if goals.is_empty() {
        return Ok(Searched::Exhausted { reached: Vec::new() });
    }
    let start_cell = cells.cell_of(start);
    let end_cell = then.map(|t| cells.cell_of(t));
    let point = |q: &[f64]| Vector2::new(q[0], q[1]);
    let end_point = then.map(point);
    // Each approach's position and the rest of the way from it, for the estimate.
    let via: Vec<(Vector2<f64>, f64)> = goals
        .iter()
        .map(|(_, a)| {
            let at = point(&approaches[*a]);
            (at, end_point.map_or(0.0, |end| (at - end).norm()))
        })
        .collect();
    let estimate_afresh = |cells: &Cells<'_, '_>, state: usize| -> f64 {
        let (cell, phase) = (state / 2, state % 2);
        let here = cells.point(cell);
        match (phase, end_point) {
            (1, Some(end)) => (here - end).norm(),
            _ => via.iter().map(|(at, rest)| (here - at).norm() + rest).fold(f64::INFINITY, f64::min),
        }
    };
    // States are (cell, phase): phase 0 before the approach, 1 after it. A state is pushed
    // from up to eight neighbours, and its estimate takes a square root per approach: each is
    // computed once (NaN: not yet).
    let estimate = |work: &mut Work, cells: &Cells<'_, '_>, state: usize| -> f64 {
        if work.estimates[state].is_nan() {
            work.estimates[state] = estimate_afresh(cells, state);
        }
        work.estimates[state]
    };
    // The exact start, approaches and end stand for their cells, which they may not centre.
    for (cell, approach) in &goals {
        cells.pin(*cell, &approaches[*approach])?;
        work.is_approach[*cell] = true;
    }
    if let (Some(cell), Some(then)) = (end_cell, then) {
        cells.pin(cell, then)?;
    }
    cells.pin(start_cell, start)?;
    work.reach(start_cell * 2, 0.0, usize::MAX);
    let first = estimate(work, cells, start_cell * 2);
    work.open.queue(start_cell * 2, first);
    let mut reached = None;
    // The bodies the robot touches in the cell expanded, copied out of the cells (which the
    // neighbours' checks extend) into one buffer for the whole search.
    let mut here: Vec<BodyId> = Vec::new();
    while let Some(state) = work.open.pop() {
        let (cell, phase) = (state / 2, state % 2);
        let g = work.cost[state];
        let at_approach = work.is_approach[cell];
        if (phase == 0 && at_approach && then.is_none()) || (phase == 1 && Some(cell) == end_cell) {
            reached = Some(state);
            break;
        }
        if phase == 0 && at_approach {
            // Passing the approach costs nothing and starts the onward leg.
            let onward = cell * 2 + 1;
            if g < work.cost[onward] {
                work.reach(onward, g, state);
                let rest = estimate(work, cells, onward);
                work.open.queue(onward, g + rest);
            }
        }
        here.clear();
        here.extend_from_slice(cells.touched(cell)?.unwrap_or_default());
        for (neighbour, length) in cells.neighbours(cell).into_iter().flatten() {
            let Some(touched) = cells.touched(neighbour)? else { continue };
            let entered: f64 =
                touched.iter().filter(|id| !here.contains(id)).map(|id| crossing_cost(variant, *id)).sum();
            let state_next = neighbour * 2 + phase;
            let through = g + length + entered;
            if through < work.cost[state_next] {
                work.reach(state_next, through, state);
                let rest = estimate(work, cells, state_next);
                work.open.queue(state_next, through + rest);
            }
        }
    }
    let Some(last) = reached else {
        // The list ran dry, so every state queued was popped: the reached cells are those
        // with a cost before the approach.
        let reached = work.reached.iter().filter(|state| *state % 2 == 0).map(|state| state / 2).collect();
        return Ok(Searched::Exhausted { reached });
    };
    let mut states = vec![last];
    while let Some(&state) = states.last() {
        if work.parent[state] == usize::MAX {
            break;
        }
        states.push(work.parent[state]);
    }
    states.reverse();
    Ok(Searched::Found(route_along(cells, &states, &goals, approaches, start, then)))
}

/// The waypoints and crossed bodies of the states a search passed through.
fn route_along(
    cells: &Cells<'_, '_>,
    states: &[usize],
    goals: &[(usize, usize)],
    approaches: &[Conf],
    start: &[f64],
    then: Option<&[f64]>,
) -> GridRoute {
    // The approach is where the phase changes, or the last state of a route with no onward leg.
    let turn = states.windows(2).position(|w| w[0] % 2 == 0 && w[1] % 2 == 1).unwrap_or(states.len() - 1);
    let approach_cell = states[turn] / 2;
    let approach = goals.iter().find(|(c, _)| *c == approach_cell).map_or(0, |(_, a)| *a);
    let mut waypoints = vec![start.to_vec()];
    for &state in states.get(1..turn).unwrap_or(&[]) {
        waypoints.push(cells.centre(state / 2));
    }
    let approach_at = waypoints.len();
    waypoints.push(approaches[approach].clone());
    if let Some(then) = then {
        let onward = states.get(turn + 1..).unwrap_or(&[]);
        for &state in onward.iter().take(onward.len().saturating_sub(1)) {
            waypoints.push(cells.centre(state / 2));
        }
        waypoints.push(then.to_vec());
    }
    let mut crossed = Vec::new();
    for state in states {
        if let Some(CellCheck::Free(bodies)) = cells.check(state / 2) {
            for id in bodies {
                if !crossed.contains(id) {
                    crossed.push(*id);
                }
            }
        }
    }
    GridRoute { waypoints, approach_at, approach, crossed }
}

/// `path` with waypoints dropped where the robot can drive straight past them, every kept edge
/// checked by the space's exact edge check; `None` when even two neighbouring waypoints are not
/// joined by a valid edge (a grid step the exact check refuses).
pub(crate) fn smoothed(space: &Se2Space<'_>, path: &[Conf]) -> Result<Option<Vec<Conf>>, BuiltinError> {
    let Some(first) = path.first() else { return Ok(Some(Vec::new())) };
    let mut out = vec![first.clone()];
    let mut i = 0;
    while i + 1 < path.len() {
        if !edge_is_valid(space, &path[i], &path[i + 1])? {
            return Ok(None);
        }
        let mut j = i + 1;
        while j + 1 < path.len() && edge_is_valid(space, &path[i], &path[j + 1])? {
            j += 1;
        }
        out.push(path[j].clone());
        i = j;
    }
    Ok(Some(out))
}

/// The route's drive: each leg (to the approach, then on) smoothed, joined at the approach.
pub(crate) fn drive_along(
    space: &Se2Space<'_>,
    route: &GridRoute,
) -> Result<Option<Vec<Conf>>, BuiltinError> {
    let (to, on) = route.waypoints.split_at(route.approach_at);
    let mut first_leg = to.to_vec();
    first_leg.push(route.waypoints[route.approach_at].clone());
    let Some(mut path) = smoothed(space, &first_leg)? else { return Ok(None) };
    if on.len() > 1 {
        let Some(onward) = smoothed(space, on)? else { return Ok(None) };
        path.extend(onward.into_iter().skip(1));
    }
    Ok(Some(path))
}

#[cfg(test)]
mod tests {
    use atamp_geometry::{pose2, Mobility, Shape2, World2};
    use atamp_keys::{KeyBytes, KeyWriter};
    use atamp_motion::Obstacles;

    use super::*;

    /// A 4 × 3 room split at x = 2 by a fixed wall whose gap at the top a movable plug closes,
    /// and a disk robot at (1, 1.5).
    fn room() -> Result<World2, Box<dyn std::error::Error>> {
        let mut world = World2::default();
        world.add("wall", "wall", Shape2::rectangle(0.2, 2.0), pose2(2.0, 1.0, 0.0), Mobility::Fixed)?;
        world.add("plug", "block", Shape2::rectangle(0.2, 1.0), pose2(2.0, 2.5, 0.0), Mobility::Movable)?;
        world.add("robot", "robot", Shape2::Disk { radius: 0.2 }, pose2(1.0, 1.5, 0.0), Mobility::Movable)?;
        Ok(world)
    }

    /// The room's grid.
    fn room_grid() -> Grid {
        Grid { min: Point2::new(0.0, 0.0), max: Point2::new(4.0, 3.0), step: 0.1 }
    }

    /// The space of the robot's disk over the room's grid among `obstacles` (never itself).
    fn room_space(world: &World2, obstacles: Obstacles) -> Result<Se2Space<'_>, Box<dyn std::error::Error>> {
        let robot = world.find("robot").ok_or("no robot")?;
        let grid = room_grid();
        let disk = Shape2::Disk { radius: 0.2 };
        Ok(Se2Space::new(world, &disk, grid.min, grid.max, 0.05, obstacles.ignoring(robot))?)
    }

    /// A shared grid in `memo` under a key of `name` alone.
    fn shared_cells<'m>(memo: &'m Memo, name: &str) -> SharedCells<'m> {
        let mut key = KeyBytes::new();
        key.write_str(name);
        SharedCells { memo, key: CallKey::new(key) }
    }

    #[test]
    fn searches_sharing_cells_find_the_same_routes_and_check_each_cell_once(
    ) -> Result<(), Box<dyn std::error::Error>> {
        let world = room()?;
        let (grid, space) = (room_grid(), || room_space(&world, Obstacles::fixed_only()));
        let (start, beyond) = ([1.0, 1.5, 0.0], vec![3.0, 1.5, 0.0]);
        let memo = Memo::fresh();
        let shared = shared_cells(&memo, "the room's cells");
        for variant in 0..4 {
            let (alone, sharing) = (space()?, space()?);
            let route = grid_route(&alone, grid, &start, std::slice::from_ref(&beyond), None, variant, None)?;
            let same = grid_route(
                &sharing,
                grid,
                &start,
                std::slice::from_ref(&beyond),
                None,
                variant,
                Some(&shared),
            )?;
            let (route, same) =
                (route.ok_or("the plug can be crossed")?, same.ok_or("the plug can be crossed")?);
            assert_eq!((&route.waypoints, &route.crossed), (&same.waypoints, &same.crossed));
            assert_eq!(route.crossed, [world.find("plug").ok_or("no plug")?]);
            // The first search checks what a search alone does; the later ones only the start
            // and the approach, which stand for their cells and are never shared.
            let (checks_alone, checks_sharing) = (alone.collision_checks(), sharing.collision_checks());
            if variant == 0 {
                assert_eq!(checks_sharing, checks_alone);
            } else {
                assert!(checks_sharing * 20 < checks_alone, "{checks_sharing} of {checks_alone}");
            }
        }
        Ok(())
    }

    #[test]
    fn a_search_from_a_region_a_failed_search_flooded_fails_at_once_and_others_are_unchanged(
    ) -> Result<(), Box<dyn std::error::Error>> {
        // Among every body the plug closes the gap: the room's halves are cut off.
        let world = room()?;
        let (grid, space) = (room_grid(), || room_space(&world, Obstacles::all()));
        let memo = Memo::fresh();
        let shared = shared_cells(&memo, "the room's cells among every body");
        // Starts and goals on a lattice over both halves, in a fixed order: the first search
        // across the wall floods the left half; every later answer must be the search's alone.
        let spots: Vec<Conf> =
            [0.5, 1.0, 1.5].iter().flat_map(|&y| [0.6, 1.2, 2.8, 3.4].map(|x| vec![x, y, 0.0])).collect();
        let (mut closed_off, mut found) = (0, 0);
        for start in &spots {
            for goal in &spots {
                let (alone, sharing) = (space()?, space()?);
                let route = grid_route(&alone, grid, start, std::slice::from_ref(goal), None, 0, None)?;
                let same =
                    grid_route(&sharing, grid, start, std::slice::from_ref(goal), None, 0, Some(&shared))?;
                assert_eq!(route.as_ref().map(|r| &r.waypoints), same.as_ref().map(|r| &r.waypoints));
                let across = (start[0] < 2.0) != (goal[0] < 2.0);
                assert_eq!(route.is_none(), across, "{start:?} to {goal:?}");
                found += usize::from(route.is_some());
                // Only the start's own validity is checked where a kept region answers.
                if route.is_none() && sharing.collision_checks() <= 1 {
                    closed_off += 1;
                }
            }
        }
        // Two searches flood a half each; every other search across the wall is answered by
        // the region its start lies in.
        assert_eq!(found, 72);
        assert_eq!(closed_off, 72 - 2);
        Ok(())
    }
}
