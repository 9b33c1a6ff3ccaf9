//! Self-collision of a robot whose chain moves: the link pairs that can meet, and whether any
//! pair touches at a configuration. As in a robot's allowed-collision matrix, some pairs are in
//! contact by construction and never checked: links joined by a joint, and links two joints
//! apart (a link and its grandparent: the fitted primitives of a shoulder overlap the torso's
//! whenever it turns, Fetch's shoulder-lift link lies inside the torso's box at most pans);
//! links no joint of the chain moves apart; and pairs that touch at the chain's zero
//! configuration, the URDF's own pose.

use atamp_geometry::{Dimension, Pose3, Probe, Spatial};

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
        Ok(SelfCollision { shapes, pairs })
    }

    /// The first pair of links that touch at chain configuration `q` (other joints at 0), by
    /// link index.
    pub fn first_contact(
        &self,
        model: &RobotModel,
        chain: &Chain,
        q: &[f64],
    ) -> Result<Option<(usize, usize)>, RobotError> {
        let placed = place(model, chain, &self.shapes, q)?;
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

    /// How many link pairs are checked.
    pub fn pair_count(&self) -> usize {
        self.pairs.len()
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
    if q.len() != chain.dof() {
        return Err(RobotError::WrongDimension { expected: chain.dof(), got: q.len() });
    }
    let mut positions = vec![0.0; model.joints.len()];
    for (&joint, value) in chain.movable.iter().zip(q) {
        positions[joint] = *value;
    }
    let links = model.link_poses(&positions)?;
    Ok(shapes.iter().map(|(link, origin, _)| links[*link] * origin).collect())
}

fn touch(a: &Probe<Spatial>, pose_a: &Pose3, b: &Probe<Spatial>, pose_b: &Pose3) -> Result<bool, RobotError> {
    Ok(Spatial::intersects(a.collider(), pose_a, b.collider(), pose_b)?)
}
