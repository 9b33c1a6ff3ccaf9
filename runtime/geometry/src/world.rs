//! A world of bodies: named, classed shapes at poses, fixed or movable, with a broad phase over
//! their bounds so that a query touches only the bodies near it.

use crate::dimension::{Dimension, Planar, Spatial};
use crate::error::GeometryError;

/// A body's index in its world; stable for the world's life.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct BodyId(pub usize);

/// Whether a body can be moved by the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mobility {
    /// Walls, shelves, furniture: never moved.
    Fixed,
    /// Boxes, items: the robot may push or carry them.
    Movable,
}

/// A shape compiled once for queries: the robot's footprint, a gripper, a probe segment.
#[derive(Clone)]
pub struct Probe<D: Dimension> {
    collider: D::Collider,
}

impl<D: Dimension> Probe<D> {
    /// The segment from `a` to `b`, in world coordinates (placed at the identity).
    pub fn segment(a: &D::Vector, b: &D::Vector) -> Probe<D> {
        Probe { collider: D::segment(a, b) }
    }

    /// Compiles `shape`.
    pub fn new(shape: &D::Shape) -> Result<Probe<D>, GeometryError> {
        Ok(Probe { collider: D::collider(shape)? })
    }

    /// The compiled shape.
    pub fn collider(&self) -> &D::Collider {
        &self.collider
    }

    /// The probe's world-space bounds at `pose`.
    pub fn bounds(&self, pose: &D::Pose) -> D::Bounds {
        D::bounds(&self.collider, pose)
    }
}

impl<D: Dimension> std::fmt::Debug for Probe<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Probe").finish_non_exhaustive()
    }
}

/// A body of the world.
#[derive(Clone, Debug)]
pub struct Body<D: Dimension> {
    /// Its name, unique in the world.
    pub name: String,
    /// Its class (an object type of the domain), for queries that count bodies of a kind.
    pub class: String,
    /// Its shape as described.
    pub shape: D::Shape,
    /// Its shape, compiled.
    pub probe: Probe<D>,
    /// Its pose in the world frame.
    pub pose: D::Pose,
    /// Whether it can be moved.
    pub mobility: Mobility,
}

impl<D: Dimension> Body<D> {
    /// Whether the robot may move it.
    pub fn is_movable(&self) -> bool {
        self.mobility == Mobility::Movable
    }
}

/// Bodies and a bounding-volume hierarchy over them, kept in step on every change.
pub struct World<D: Dimension> {
    bodies: Vec<Body<D>>,
    /// Each body's world-space bounds, in body order.
    bounds: Vec<D::Bounds>,
    broad_phase: D::BroadPhase,
}

/// Up to this many bodies, queries test every body's bounds in turn: for the tens of bodies of a
/// room that is faster than walking the hierarchy, which pays off in larger worlds.
const LINEAR_SCAN: usize = 32;

/// A planar world.
pub type World2 = World<Planar>;
/// A spatial world.
pub type World3 = World<Spatial>;

impl<D: Dimension> Default for World<D> {
    fn default() -> Self {
        World { bodies: Vec::new(), bounds: Vec::new(), broad_phase: D::broad_phase(&[]) }
    }
}

impl<D: Dimension> std::fmt::Debug for World<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World").field("bodies", &self.bodies).finish()
    }
}

impl<D: Dimension> Clone for World<D> {
    fn clone(&self) -> Self {
        let mut world =
            World { bodies: self.bodies.clone(), bounds: Vec::new(), broad_phase: D::broad_phase(&[]) };
        world.rebuild_broad_phase();
        world
    }
}

impl<D: Dimension> World<D> {
    /// An empty world.
    pub fn new() -> World<D> {
        World::default()
    }

    /// Adds a body and returns its id.
    pub fn add(
        &mut self,
        name: &str,
        class: &str,
        shape: D::Shape,
        pose: D::Pose,
        mobility: Mobility,
    ) -> Result<BodyId, GeometryError> {
        let probe = Probe::new(&shape)?;
        let body = Body { name: name.to_string(), class: class.to_string(), shape, probe, pose, mobility };
        self.bodies.push(body);
        self.rebuild_broad_phase();
        Ok(BodyId(self.bodies.len() - 1))
    }

    /// Moves a body.
    pub fn set_pose(&mut self, id: BodyId, pose: D::Pose) -> Result<(), GeometryError> {
        self.bodies.get_mut(id.0).ok_or(GeometryError::UnknownBody(id.0))?.pose = pose;
        // Worlds hold tens of bodies and move one between motion plans, not inside them: a rebuild
        // costs microseconds and keeps the hierarchy as tight as a fresh one.
        self.rebuild_broad_phase();
        Ok(())
    }

    fn rebuild_broad_phase(&mut self) {
        self.bounds = self.bodies.iter().map(|b| b.probe.bounds(&b.pose)).collect();
        self.broad_phase = D::broad_phase(&self.bounds);
    }

    /// The body with this id.
    pub fn body(&self, id: BodyId) -> Result<&Body<D>, GeometryError> {
        self.bodies.get(id.0).ok_or(GeometryError::UnknownBody(id.0))
    }

    /// Every body with its id, in insertion order.
    pub fn bodies(&self) -> impl Iterator<Item = (BodyId, &Body<D>)> {
        self.bodies.iter().enumerate().map(|(i, b)| (BodyId(i), b))
    }

    /// The number of bodies.
    pub fn len(&self) -> usize {
        self.bodies.len()
    }

    /// Whether the world has no body.
    pub fn is_empty(&self) -> bool {
        self.bodies.is_empty()
    }

    /// The id of the body with this name.
    pub fn find(&self, name: &str) -> Option<BodyId> {
        self.bodies.iter().position(|b| b.name == name).map(BodyId)
    }

    /// The bodies whose bounds overlap `bounds` and that `keep` accepts, in id order.
    fn candidates<'a>(
        &'a self,
        bounds: &D::Bounds,
        keep: &'a impl Fn(BodyId, &Body<D>) -> bool,
    ) -> impl Iterator<Item = (BodyId, &'a Body<D>)> + 'a {
        let indices = if self.bodies.len() <= LINEAR_SCAN {
            let bounds = *bounds;
            Indices::Linear(
                (0..self.bodies.len()).filter(move |i| D::bounds_intersect(&self.bounds[*i], &bounds)),
            )
        } else {
            Indices::Listed(D::broad_phase_query(&self.broad_phase, bounds).into_iter())
        };
        indices.filter_map(move |i| {
            let body = self.bodies.get(i)?;
            keep(BodyId(i), body).then_some((BodyId(i), body))
        })
    }

    /// The first body (lowest id) that `keep` accepts and `probe` at `pose` overlaps.
    pub fn first_collision(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<Option<BodyId>, GeometryError> {
        for (id, body) in self.candidates(&probe.bounds(pose), &keep) {
            if D::intersects(probe.collider(), pose, body.probe.collider(), &body.pose)? {
                return Ok(Some(id));
            }
        }
        Ok(None)
    }

    /// Every body that `keep` accepts and `probe` at `pose` overlaps, in id order.
    pub fn collisions(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<Vec<BodyId>, GeometryError> {
        let mut hits = Vec::new();
        for (id, body) in self.candidates(&probe.bounds(pose), &keep) {
            if D::intersects(probe.collider(), pose, body.probe.collider(), &body.pose)? {
                hits.push(id);
            }
        }
        Ok(hits)
    }

    /// Whether `probe` at `pose` overlaps no body that `keep` accepts.
    pub fn is_free(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<bool, GeometryError> {
        Ok(self.first_collision(probe, pose, keep)?.is_none())
    }

    /// The distance from `probe` at `pose` to the nearest body `keep` accepts, looking no farther
    /// than `horizon`: `horizon` when no such body is nearer, 0 when one overlaps. Motion checks
    /// advance by it (conservative advancement): no point of the probe can reach a body before
    /// it has moved this far.
    pub fn clearance(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        horizon: f64,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<f64, GeometryError> {
        Ok(self.nearest(probe, pose, horizon, keep)?.0)
    }

    /// As [`clearance`](Self::clearance), with the nearest body (the lowest id among equals),
    /// `None` when none is nearer than `horizon`.
    pub fn nearest(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        horizon: f64,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<(f64, Option<BodyId>), GeometryError> {
        let near = D::bounds_loosened(&probe.bounds(pose), horizon);
        let (mut nearest, mut which) = (horizon, None);
        for (id, body) in self.candidates(&near, &keep) {
            let d = D::distance(probe.collider(), pose, body.probe.collider(), &body.pose)?;
            if d < nearest {
                (nearest, which) = (d, Some(id));
                if nearest <= 0.0 {
                    return Ok((0.0, which));
                }
            }
        }
        Ok((nearest, which))
    }

    /// The bodies `keep` accepts that `probe` at `pose` overlaps or comes nearer than `margin`
    /// to, in id order.
    pub fn within(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        margin: f64,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<Vec<BodyId>, GeometryError> {
        let near = D::bounds_loosened(&probe.bounds(pose), margin);
        let mut hits = Vec::new();
        for (id, body) in self.candidates(&near, &keep) {
            if D::distance(probe.collider(), pose, body.probe.collider(), &body.pose)? < margin {
                hits.push(id);
            }
        }
        Ok(hits)
    }

    /// The distance between two bodies' shapes; 0 when they overlap.
    pub fn distance_between(&self, a: BodyId, b: BodyId) -> Result<f64, GeometryError> {
        let (a, b) = (self.body(a)?, self.body(b)?);
        D::distance(a.probe.collider(), &a.pose, b.probe.collider(), &b.pose)
    }

    /// The distance from `probe` at `pose` to a body's shape; 0 when they overlap.
    pub fn distance_to(&self, probe: &Probe<D>, pose: &D::Pose, body: BodyId) -> Result<f64, GeometryError> {
        let body = self.body(body)?;
        D::distance(probe.collider(), pose, body.probe.collider(), &body.pose)
    }

    /// Casts `probe` from `pose` along `velocity` for times in [0, `max_time`]: the first body
    /// that `keep` accepts which it touches, and the time of impact. The broad phase is asked once
    /// for the bounds of the whole sweep.
    pub fn cast(
        &self,
        probe: &Probe<D>,
        pose: &D::Pose,
        velocity: &D::Vector,
        max_time: f64,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<Option<(BodyId, f64)>, GeometryError> {
        let end = D::translated(pose, &D::scaled(velocity, max_time));
        let sweep = D::bounds_merged(&probe.bounds(pose), &probe.bounds(&end));
        let mut first: Option<(BodyId, f64)> = None;
        for (id, body) in self.candidates(&sweep, &keep) {
            let hit = D::time_of_impact(
                probe.collider(),
                pose,
                velocity,
                body.probe.collider(),
                &body.pose,
                max_time,
            )?;
            if let Some(time) = hit {
                if first.is_none_or(|(_, best)| time < best) {
                    first = Some((id, time));
                }
            }
        }
        Ok(first)
    }

    /// The bodies that `keep` accepts and the straight segment from `a` to `b` touches.
    pub fn bodies_on_segment(
        &self,
        a: &D::Vector,
        b: &D::Vector,
        keep: impl Fn(BodyId, &Body<D>) -> bool,
    ) -> Result<Vec<BodyId>, GeometryError> {
        self.collisions(&Probe::segment(a, b), &D::identity(), keep)
    }
}

/// Body indices from a linear scan or from the hierarchy, without boxing either.
enum Indices<L, V> {
    Linear(L),
    Listed(V),
}

impl<L: Iterator<Item = usize>, V: Iterator<Item = usize>> Iterator for Indices<L, V> {
    type Item = usize;

    fn next(&mut self) -> Option<usize> {
        match self {
            Indices::Linear(l) => l.next(),
            Indices::Listed(v) => v.next(),
        }
    }
}
