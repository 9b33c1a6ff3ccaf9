//! Self-collision of a robot whose chain moves: the link pairs that can meet, and whether any
//! pair touches at a configuration. As in a robot's allowed-collision matrix, some pairs are in
//! contact by construction and never checked: links joined by a joint, and links two joints
//! apart (a link and its grandparent: the fitted primitives of a shoulder overlap the torso's
//! whenever it turns, Fetch's shoulder-lift link lies inside the torso's box at most pans);
//! links no joint of the chain moves apart; and pairs that touch at the chain's zero
//! configuration, the URDF's own pose. A held item moves with the gripper and is checked
//! against every link the gripper moves relative to.

use atamp_geometry::{Dimension, Pose3, Probe, Shape3, Spatial};

use crate::chain::Chain;
use crate::error::RobotError;
use crate::model::{JointKind, RobotModel};

/// The collision shapes of every link, and the pairs of them a chain's motion can bring together.
#[derive(Clone, Debug)]
pub struct SelfCollision {
    /// Per shape: its link, its pose in the link frame, the compiled shape.
    shapes: Vec<(usize, Pose3, Probe<Spatial>)>,
    /// Pairs of indices into `shapes` that are checked.
    pairs: Vec<(usize, usize)>,
    /// A held item: its shape, its pose in the tip link's frame, and the indices into `shapes`
    /// it is checked against.
    held: Option<Held>,
}

/// What touches what on a robot: two of its links, or its held item and a link (by index).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// Two links.
    Links(usize, usize),
    /// The held item and a link.
    Held(usize),
}

/// An item the gripper holds, as self-collision sees it.
#[derive(Clone, Debug)]
struct Held {
    probe: Probe<Spatial>,
    grip: Pose3,
    against: Vec<usize>,
}

impl SelfCollision {
    /// The pairs of `model`'s link shapes that `chain` can move into each other.
    pub fn new(model: &RobotModel, chain: &Chain) -> Result<SelfCollision, RobotError> {
        let mut shapes = Vec::new();
        for (link, body) in model.links.iter().enumerate() {
            for (origin, shape) in &body.collisions {
                shapes.push((link, *origin, Probe::new(shape)?));
            }
        }
        let moved_by = moving_joints(model, chain);
        let parent_of = |link: usize| model.parent_joint(link).map(|j| model.joints[j].parent);
        let near = |a: usize, b: usize| {
            let up = |from: usize, to: usize| {
                parent_of(from) == Some(to) || parent_of(from).and_then(parent_of) == Some(to)
            };
            up(a, b) || up(b, a)
        };
        let placed = place(model, chain, &shapes, &vec![0.0; chain.dof()])?;
        let mut pairs = Vec::new();
        for a in 0..shapes.len() {
            for b in a + 1..shapes.len() {
                let (la, lb) = (shapes[a].0, shapes[b].0);
                if la == lb || near(la, lb) || moved_by[la] == moved_by[lb] {
                    continue;
                }
                if !touch(&shapes[a].2, &placed[a], &shapes[b].2, &placed[b])? {
                    pairs.push((a, b));
                }
            }
        }
        Ok(SelfCollision { shapes, pairs, held: None })
    }

    /// The same robot holding `shape` at `grip` in the frame of `chain`'s tip: the item is
    /// checked against every link shape that moves relative to the tip (the base, the torso, the
    /// arm's upper links), never against the gripper and its fingers, which hold it. No pair is
    /// excused for touching at the zero configuration: a held item touches no link by design.
    pub fn holding(
        mut self,
        model: &RobotModel,
        chain: &Chain,
        shape: &Shape3,
        grip: Pose3,
    ) -> Result<SelfCollision, RobotError> {
        let moved_by = moving_joints(model, chain);
        let against =
            (0..self.shapes.len()).filter(|&s| moved_by[self.shapes[s].0] != moved_by[chain.tip]).collect();
        self.held = Some(Held { probe: Probe::new(shape)?, grip, against });
        Ok(self)
    }

    /// The first pair of links that touch at chain configuration `q` (other joints at 0), by
    /// link index.
    pub fn first_contact(
        &self,
        model: &RobotModel,
        chain: &Chain,
        q: &[f64],
    ) -> Result<Option<(usize, usize)>, RobotError> {
        let links = link_poses(model, chain, q)?;
        self.links_contact(&links)
    }

    /// What touches at chain configuration `q` (other joints at 0): the first pair of links, else
    /// the link a held item touches; one forward kinematics for both.
    pub fn contact(
        &self,
        model: &RobotModel,
        chain: &Chain,
        q: &[f64],
    ) -> Result<Option<Contact>, RobotError> {
        let links = link_poses(model, chain, q)?;
        if let Some((a, b)) = self.links_contact(&links)? {
            return Ok(Some(Contact::Links(a, b)));
        }
        Ok(self.held_against(chain, &links)?.map(Contact::Held))
    }

    /// The first pair of links that touch, their poses given.
    fn links_contact(&self, links: &[Pose3]) -> Result<Option<(usize, usize)>, RobotError> {
        let placed: Vec<Pose3> = self.shapes.iter().map(|(link, origin, _)| links[*link] * origin).collect();
        // Bounding boxes first: most pairs are far apart, and a box test is cheaper than the
        // shapes'.
        let bounds: Vec<_> =
            self.shapes.iter().zip(&placed).map(|((_, _, probe), pose)| probe.bounds(pose)).collect();
        for (a, b) in &self.pairs {
            if !Spatial::bounds_intersect(&bounds[*a], &bounds[*b]) {
                continue;
            }
            if touch(&self.shapes[*a].2, &placed[*a], &self.shapes[*b].2, &placed[*b])? {
                return Ok(Some((self.shapes[*a].0, self.shapes[*b].0)));
            }
        }
        Ok(None)
    }

    /// The link a held item touches, the links' poses given.
    fn held_against(&self, chain: &Chain, links: &[Pose3]) -> Result<Option<usize>, RobotError> {
        let Some(held) = &self.held else { return Ok(None) };
        let item = links[chain.tip] * held.grip;
        let bounds = held.probe.bounds(&item);
        for &s in &held.against {
            let (link, origin, probe) = &self.shapes[s];
            let pose = links[*link] * origin;
            if !Spatial::bounds_intersect(&bounds, &probe.bounds(&pose)) {
                continue;
            }
            if touch(&held.probe, &item, probe, &pose)? {
                return Ok(Some(*link));
            }
        }
        Ok(None)
    }

    /// How many link pairs are checked.
    pub fn pair_count(&self) -> usize {
        self.pairs.len()
    }

    /// The pairs of links whose shapes are checked against each other, by link index, each once
    /// (lower index first): the allowed-collision matrix's complement, for a peer that checks
    /// the same pairs.
    pub fn checked_link_pairs(&self) -> Vec<(usize, usize)> {
        let mut pairs: Vec<(usize, usize)> = self
            .pairs
            .iter()
            .map(|&(a, b)| {
                let (la, lb) = (self.shapes[a].0, self.shapes[b].0);
                (la.min(lb), la.max(lb))
            })
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        pairs
    }
}

/// For each link, the chain's movable joints between the root and it: links with the same set
/// never move relative to each other.
fn moving_joints(model: &RobotModel, chain: &Chain) -> Vec<Vec<usize>> {
    (0..model.links.len())
        .map(|link| {
            let mut joints = Vec::new();
            let mut at = link;
            while let Some(j) = model.parent_joint(at) {
                if chain.movable.contains(&j) && model.joints[j].kind != JointKind::Fixed {
                    joints.push(j);
                }
                at = model.joints[j].parent;
            }
            joints
        })
        .collect()
}

/// Every shape's pose in the root frame at chain configuration `q`, other joints at 0.
fn place(
    model: &RobotModel,
    chain: &Chain,
    shapes: &[(usize, Pose3, Probe<Spatial>)],
    q: &[f64],
) -> Result<Vec<Pose3>, RobotError> {
    let links = link_poses(model, chain, q)?;
    Ok(shapes.iter().map(|(link, origin, _)| links[*link] * origin).collect())
}

/// Every link's pose in the root frame at chain configuration `q`, other joints at 0.
fn link_poses(model: &RobotModel, chain: &Chain, q: &[f64]) -> Result<Vec<Pose3>, RobotError> {
    if q.len() != chain.dof() {
        return Err(RobotError::WrongDimension { expected: chain.dof(), got: q.len() });
    }
    let mut positions = vec![0.0; model.joints.len()];
    for (&joint, value) in chain.movable.iter().zip(q) {
        positions[joint] = *value;
    }
    model.link_poses(&positions)
}

fn touch(a: &Probe<Spatial>, pose_a: &Pose3, b: &Probe<Spatial>, pose_b: &Pose3) -> Result<bool, RobotError> {
    Ok(Spatial::intersects(a.collider(), pose_a, b.collider(), pose_b)?)
}
