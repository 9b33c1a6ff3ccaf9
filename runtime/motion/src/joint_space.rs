//! Joint space: a kinematic chain's coordinates within their limits (continuous joints wrap),
//! valid where the chain's link shapes, placed by forward kinematics, touch no obstacle and the
//! robot does not touch itself; a held item moves with the gripper and is checked as one of its
//! shapes.

use std::cell::Cell;

use atamp_geometry::{BodyId, Pose3, Shape3, World3};
use atamp_robot::{Chain, Contact, LinkShapes, RobotModel, SelfCollision};
use rand_chacha::ChaCha8Rng;

use crate::error::MotionError;
use crate::obstacles::Obstacles;
use crate::space::{angle_difference, wrap_angle, Conf, ConfigurationSpace};

/// The configuration space of a chain mounted at a pose in a spatial world.
pub struct JointSpace<'a> {
    model: &'a RobotModel,
    chain: &'a Chain,
    shapes: LinkShapes,
    self_collision: Option<SelfCollision>,
    base: Pose3,
    world: &'a World3,
    limits: Vec<Option<(f64, f64)>>,
    resolution: f64,
    obstacles: Obstacles,
    /// The held item's name, shape and pose in the tip link's frame.
    held: Option<(String, Shape3, Pose3)>,
    checks: Cell<u64>,
}

impl<'a> JointSpace<'a> {
    /// The space of `chain` of `model`, its base link at `base` in `world`, avoiding `obstacles`,
    /// with edges checked so that no point of the links moves more than `resolution` metres
    /// between checks. The robot's links are not checked against each other unless
    /// [`JointSpace::with_self_collision`] asks.
    pub fn new(
        model: &'a RobotModel,
        chain: &'a Chain,
        base: Pose3,
        world: &'a World3,
        resolution: f64,
        obstacles: Obstacles,
    ) -> Result<JointSpace<'a>, MotionError> {
        let shapes = LinkShapes::of_chain(model, chain)?;
        let limits = chain.limits(model);
        Ok(JointSpace {
            model,
            chain,
            shapes,
            self_collision: None,
            base,
            world,
            limits,
            resolution,
            obstacles,
            held: None,
            checks: Cell::new(0),
        })
    }

    /// The same space with the gripper holding `item`, of `shape`, at `grip` in the tip link's
    /// frame: the item moves with the tip, touches no obstacle and no link of the robot but the
    /// gripper's, and edges are stepped finely enough for its points too. The item's own body
    /// in the world is the caller's to leave out of the obstacles.
    pub fn holding(mut self, item: &str, shape: &Shape3, grip: Pose3) -> Result<Self, MotionError> {
        self.shapes = self.shapes.holding(self.model, self.chain, shape, grip)?;
        if let Some(self_collision) = self.self_collision.take() {
            self.self_collision = Some(self_collision.holding(self.model, self.chain, shape, grip)?);
        }
        self.held = Some((item.to_string(), shape.clone(), grip));
        Ok(self)
    }

    /// Each coordinate's limits; `None` for a continuous joint.
    pub fn limits(&self) -> &[Option<(f64, f64)>] {
        &self.limits
    }

    /// The chain's link shapes.
    pub fn shapes(&self) -> &LinkShapes {
        &self.shapes
    }

    /// The same space where the robot must not touch itself either, as [`SelfCollision`] checks
    /// it (links joined by a joint excepted). Planning for a robot wants it; a benchmark against
    /// a peer that checks no self-collision does not.
    pub fn with_self_collision(mut self) -> Result<Self, MotionError> {
        let mut self_collision = SelfCollision::new(self.model, self.chain)?;
        if let Some((_, shape, grip)) = &self.held {
            self_collision = self_collision.holding(self.model, self.chain, shape, *grip)?;
        }
        self.self_collision = Some(self_collision);
        Ok(self)
    }

    /// What the robot touches at `q`, in words for a report: the first body of the world it
    /// (or the item it holds) touches, else the first pair of its own links, else the link its
    /// held item touches; none when it is free.
    pub fn contact(&self, q: &[f64]) -> Result<Option<String>, MotionError> {
        if let Some(hit) = self.first_hit(q, |_| true)? {
            return Ok(Some(format!("`{}`", self.world.body(hit)?.name)));
        }
        let Some(self_collision) = &self.self_collision else { return Ok(None) };
        let name = |link: usize| &self.model.links[link].name;
        Ok(match self_collision.contact(self.model, self.chain, q)? {
            Some(Contact::Links(a, b)) => Some(format!("the robot itself (`{}` and `{}`)", name(a), name(b))),
            Some(Contact::Held(link)) => {
                let item = self.held.as_ref().map_or("item", |(item, ..)| item.as_str());
                Some(format!("the robot itself (the held `{item}` and `{}`)", name(link)))
            }
            None => None,
        })
    }

    /// The first pair of the robot's links that touch each other at `q`, by name; none when
    /// self-collision is not checked.
    pub fn self_contact(&self, q: &[f64]) -> Result<Option<(String, String)>, MotionError> {
        let Some(self_collision) = &self.self_collision else { return Ok(None) };
        let names =
            |(a, b): (usize, usize)| (self.model.links[a].name.clone(), self.model.links[b].name.clone());
        Ok(self_collision.first_contact(self.model, self.chain, q)?.map(names))
    }

    fn difference(&self, i: usize, a: f64, b: f64) -> f64 {
        match self.limits[i] {
            Some(_) => b - a,
            None => angle_difference(a, b),
        }
    }

    fn first_hit(&self, q: &[f64], keep: impl Fn(BodyId) -> bool) -> Result<Option<BodyId>, MotionError> {
        let poses = self.shapes.placed(self.model, self.chain, &self.base, q)?;
        for ((_, _, probe), pose) in self.shapes.shapes.iter().zip(&poses) {
            if let Some(hit) = self
                .world
                .first_collision(probe, pose, |id, body| self.obstacles.counts(id, body) && keep(id))?
            {
                return Ok(Some(hit));
            }
        }
        Ok(None)
    }
}

impl ConfigurationSpace for JointSpace<'_> {
    fn dimension(&self) -> usize {
        self.limits.len()
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> Conf {
        atamp_robot::ik::random_configuration(&self.limits, rng)
    }

    /// Euclidean in the coordinates, continuous ones by their shortest angular difference.
    fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        (0..a.len()).map(|i| self.difference(i, a[i], b[i]).powi(2)).sum::<f64>().sqrt()
    }

    fn interpolate(&self, a: &[f64], b: &[f64], t: f64) -> Conf {
        (0..a.len())
            .map(|i| match self.limits[i] {
                Some(_) => a[i] + t * (b[i] - a[i]),
                None => wrap_angle(a[i] + t * angle_difference(a[i], b[i])),
            })
            .collect()
    }

    fn is_valid(&self, q: &[f64]) -> Result<bool, MotionError> {
        self.checks.set(self.checks.get() + 1);
        if q.len() != self.dimension() {
            return Err(MotionError::WrongDimension { expected: self.dimension(), got: q.len() });
        }
        if self.first_hit(q, |_| true)?.is_some() {
            return Ok(false);
        }
        // The robot against itself and its held item against the robot, from one forward
        // kinematics.
        Ok(match &self.self_collision {
            Some(self_collision) => self_collision.contact(self.model, self.chain, q)?.is_none(),
            None => true,
        })
    }

    /// Turning joint k by Δq_k moves no point farther than reach_k·|Δq_k| (reach_k bounds the
    /// distance of every moved point from the axis; 1 for a prismatic joint), and the motions
    /// add up along the chain, so Σ reach_k·|Δq_k| / resolution steps bound every point's motion
    /// between checks by the resolution.
    fn edge_steps(&self, a: &[f64], b: &[f64]) -> usize {
        let sweep: f64 =
            (0..a.len()).map(|i| self.shapes.reach[i] * self.difference(i, a[i], b[i]).abs()).sum();
        (sweep / self.resolution).ceil() as usize
    }

    fn movable_collisions(&self, q: &[f64]) -> Result<Vec<BodyId>, MotionError> {
        let poses = self.shapes.placed(self.model, self.chain, &self.base, q)?;
        let mut hits = Vec::new();
        for ((_, _, probe), pose) in self.shapes.shapes.iter().zip(&poses) {
            for id in self.world.collisions(probe, pose, |id, body| {
                self.obstacles.passes_through(id, body) && !hits.contains(&id)
            })? {
                hits.push(id);
            }
        }
        hits.sort_unstable();
        Ok(hits)
    }

    fn collision_checks(&self) -> u64 {
        self.checks.get()
    }
}
