//! SE(2): a rigid planar body at (x, y, θ) among a planar world's bodies.

use std::cell::Cell;

use atamp_geometry::{pose2, BodyId, Dimension, Planar, Probe, Shape2, World2};
use nalgebra::{Point2, Vector2};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::error::MotionError;
use crate::obstacles::Obstacles;
use crate::space::{angle_difference, wrap_angle, Conf, ConfigurationSpace};

/// A planar robot's configuration space: positions in a rectangle, any heading.
pub struct Se2Space<'w> {
    world: &'w World2,
    robot: Probe<Planar>,
    /// The farthest point of the robot from its origin: how far a turn of one radian moves it.
    robot_radius: f64,
    min: Point2<f64>,
    max: Point2<f64>,
    resolution: f64,
    obstacles: Obstacles,
    checks: Cell<u64>,
}

impl<'w> Se2Space<'w> {
    /// The space of `robot` moving with its origin in the rectangle `min`–`max` of `world`,
    /// avoiding `obstacles`, with edges checked so that no point of the robot moves more than
    /// `resolution` metres between checks.
    pub fn new(
        world: &'w World2,
        robot: &Shape2,
        min: Point2<f64>,
        max: Point2<f64>,
        resolution: f64,
        obstacles: Obstacles,
    ) -> Result<Se2Space<'w>, MotionError> {
        let robot = Probe::new(robot)?;
        let (centre, radius) = Planar::bounding_sphere(robot.collider(), &pose2(0.0, 0.0, 0.0));
        let robot_radius = centre.norm() + radius;
        Ok(Se2Space { world, robot, robot_radius, min, max, resolution, obstacles, checks: Cell::new(0) })
    }

    /// The robot's compiled shape.
    pub fn robot(&self) -> &Probe<Planar> {
        &self.robot
    }
}

impl Se2Space<'_> {
    /// Conservative advancement along the edge from `a` to `b` against the bodies `keep`
    /// accepts: the first body the robot comes within [`CONTACT`] of, `None` when it stays
    /// clear of all of them.
    fn first_contact(
        &self,
        a: &[f64],
        b: &[f64],
        keep: impl Fn(BodyId, &atamp_geometry::Body<Planar>) -> bool,
    ) -> Result<Option<BodyId>, MotionError> {
        let sweep = Vector2::new(b[0] - a[0], b[1] - a[1]).norm()
            + self.robot_radius * angle_difference(a[2], b[2]).abs();
        let mut t: f64 = 0.0;
        loop {
            let q = if t >= 1.0 { b.to_vec() } else { self.interpolate(a, b, t) };
            self.checks.set(self.checks.get() + 1);
            let remaining = sweep * (1.0 - t.min(1.0));
            let (clearance, nearest) =
                self.world.nearest(&self.robot, &pose2(q[0], q[1], q[2]), remaining + CONTACT, &keep)?;
            if clearance < CONTACT {
                return Ok(nearest);
            }
            if t >= 1.0 || sweep <= 0.0 {
                return Ok(None);
            }
            t = (t + clearance / sweep).min(1.0);
        }
    }

    /// The movable bodies (not ignored) that stop the robot on the edge from `a` to `b`, in the
    /// order it meets them: the exact edge check is run, the body it stops at set aside, and run
    /// again, until it passes. With a space that ignores movable bodies, these are the ones that
    /// must move for the edge.
    pub fn movable_on_edge(&self, a: &[f64], b: &[f64]) -> Result<Vec<BodyId>, MotionError> {
        let mut found: Vec<BodyId> = Vec::new();
        while let Some(id) = self
            .first_contact(a, b, |id, body| self.obstacles.passes_through(id, body) && !found.contains(&id))?
        {
            found.push(id);
        }
        Ok(found)
    }
}

impl ConfigurationSpace for Se2Space<'_> {
    fn dimension(&self) -> usize {
        3
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> Conf {
        vec![
            rng.random_range(self.min.x..=self.max.x),
            rng.random_range(self.min.y..=self.max.y),
            rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
        ]
    }

    /// Euclidean distance of the positions plus the heading difference in radians: OMPL's SE(2)
    /// metric, so that step sizes and path lengths mean the same in both planners.
    fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        Vector2::new(b[0] - a[0], b[1] - a[1]).norm() + angle_difference(a[2], b[2]).abs()
    }

    fn interpolate(&self, a: &[f64], b: &[f64], t: f64) -> Conf {
        vec![
            a[0] + t * (b[0] - a[0]),
            a[1] + t * (b[1] - a[1]),
            wrap_angle(a[2] + t * angle_difference(a[2], b[2])),
        ]
    }

    fn is_valid(&self, q: &[f64]) -> Result<bool, MotionError> {
        self.checks.set(self.checks.get() + 1);
        if q.len() != 3 {
            return Err(MotionError::WrongDimension { expected: 3, got: q.len() });
        }
        // Valid means at least CONTACT from every obstacle, as exact edge checks demand: a robot
        // left closer than that could never move again.
        let pose = pose2(q[0], q[1], q[2]);
        Ok(self.world.clearance(&self.robot, &pose, CONTACT, |id, body| self.obstacles.counts(id, body))?
            >= CONTACT)
    }

    /// A point at distance r from the origin moves at most |Δp| + r·|Δθ| along a straight
    /// interpolation, so ⌈(|Δp| + r_max·|Δθ|) / resolution⌉ steps bound every point's motion
    /// between checks by the resolution.
    fn edge_steps(&self, a: &[f64], b: &[f64]) -> usize {
        let sweep = Vector2::new(b[0] - a[0], b[1] - a[1]).norm()
            + self.robot_radius * angle_difference(a[2], b[2]).abs();
        (sweep / self.resolution).ceil() as usize
    }

    /// The movable bodies the robot at `q` overlaps or comes within [`CONTACT`] of: the bodies
    /// an exact edge check would stop at.
    fn movable_collisions(&self, q: &[f64]) -> Result<Vec<BodyId>, MotionError> {
        let pose = pose2(q[0], q[1], q[2]);
        Ok(self
            .world
            .within(&self.robot, &pose, CONTACT, |id, body| self.obstacles.passes_through(id, body))?)
    }

    fn collision_checks(&self) -> u64 {
        self.checks.get()
    }

    /// Conservative advancement: at each configuration the clearance to the nearest obstacle
    /// bounds how far the robot may move before it can touch one, and no point of the robot moves
    /// farther than |Δp| + r_max·|Δθ| over the whole edge; so the edge is exactly free when the
    /// clearance never drops below [`CONTACT`]. Open space takes a check or two per edge, and
    /// the check cannot miss a thin obstacle between steps.
    fn edge_free(&self, a: &[f64], b: &[f64]) -> Result<bool, MotionError> {
        Ok(self.first_contact(a, b, |id, body| self.obstacles.counts(id, body))?.is_none())
    }
}

/// The clearance (m) below which an edge check calls the robot in contact: an edge is accepted
/// only if the robot stays at least this far from every obstacle.
pub const CONTACT: f64 = 5e-4;
