//! A robot's collision shapes placed by forward kinematics: compiled once, then posed for each
//! configuration a planner checks.

use atamp_geometry::{Pose3, Probe, Shape3, Spatial};

use crate::chain::Chain;
use crate::error::RobotError;
use crate::model::{JointKind, RobotModel};

/// The collision shapes of the links that a chain moves, compiled, with their link-frame poses.
#[derive(Clone, Debug)]
pub struct LinkShapes {
    /// Per shape: the link it belongs to, its pose in the link frame, the compiled shape.
    pub shapes: Vec<(usize, Pose3, Probe<Spatial>)>,
    /// Per shape: the chain's link it rides on, and its pose in that link's frame (its link's
    /// pose there, joints off the chain at 0, composed with its own pose in its link's frame).
    mounts: Vec<(usize, Pose3)>,
    /// The largest distance from each movable joint's axis to any point of the shapes it moves,
    /// base first: bounds how far the robot's surface moves when that joint turns (m/rad).
    pub reach: Vec<f64>,
}

impl LinkShapes {
    /// The shapes of every link the chain moves: its links after its first movable joint, and
    /// the links hanging off them (fingers, a head on a lifting torso, sensors), those with their
    /// own joints at 0. The base's are not included: the chain does not move it.
    pub fn of_chain(model: &RobotModel, chain: &Chain) -> Result<LinkShapes, RobotError> {
        let (mut shapes, mut mounts) = (Vec::new(), Vec::new());
        for (link, mount) in chain.moved_links(model).iter().enumerate() {
            let Some((carrier, pose)) = mount else { continue };
            for (origin, shape) in &model.links[link].collisions {
                shapes.push((link, *origin, Probe::new(shape)?));
                mounts.push((*carrier, pose * origin));
            }
        }
        let reach = reach_bounds(model, chain, &shapes, &mounts)?;
        Ok(LinkShapes { shapes, mounts, reach })
    }

    /// The same shapes and a held item's: `shape`, at `grip` in the tip link's frame, moves with
    /// the tip as one of its shapes, and the reach bounds grow to cover it.
    pub fn holding(
        mut self,
        model: &RobotModel,
        chain: &Chain,
        shape: &Shape3,
        grip: Pose3,
    ) -> Result<LinkShapes, RobotError> {
        self.shapes.push((chain.tip, grip, Probe::new(shape)?));
        self.mounts.push((chain.tip, grip));
        self.reach = reach_bounds(model, chain, &self.shapes, &self.mounts)?;
        Ok(self)
    }

    /// Each shape's pose in the chain's base frame at configuration `q`, composed with `base`.
    pub fn placed(
        &self,
        model: &RobotModel,
        chain: &Chain,
        base: &Pose3,
        q: &[f64],
    ) -> Result<Vec<Pose3>, RobotError> {
        let poses = chain.link_poses(model, q)?;
        Ok(self
            .mounts
            .iter()
            .map(|(carrier, offset)| {
                let link_pose =
                    poses.iter().find(|(l, _)| l == carrier).map(|(_, p)| *p).unwrap_or_else(Pose3::identity);
                base * link_pose * offset
            })
            .collect())
    }
}

/// For each movable joint `k`, a bound on how far any moved point lies from its axis, valid for
/// every configuration: by the triangle inequality along the chain, the distance from joint `k`
/// to a point `P` on a link after joint `m` is at most the sum of the joint-to-joint distances
/// from `k` to `m` plus the distance from joint `m` to `P`. Rotation about a joint keeps distances
/// to points on its axis, so those terms are the same in every configuration; a prismatic joint
/// adds at most its travel. A prismatic joint `k` itself moves every point by exactly its own
/// displacement, so its weight is 1.
fn reach_bounds(
    model: &RobotModel,
    chain: &Chain,
    shapes: &[(usize, Pose3, Probe<Spatial>)],
    mounts: &[(usize, Pose3)],
) -> Result<Vec<f64>, RobotError> {
    use atamp_geometry::Dimension;
    let zero = vec![0.0; chain.dof()];
    let frames = chain.frames(model, &zero)?;
    let poses = chain.link_poses(model, &zero)?;
    let travel: Vec<f64> = chain
        .movable
        .iter()
        .map(|&j| match (model.joints[j].kind, model.joints[j].limits) {
            (JointKind::Prismatic, Some((lower, upper))) => lower.abs().max(upper.abs()),
            _ => 0.0,
        })
        .collect();
    // The last movable joint before each link of the chain.
    let mut last_movable = Vec::new();
    let mut seen = None;
    for &j in &chain.joints {
        if let Some(index) = chain.movable.iter().position(|&m| m == j) {
            seen = Some(index);
        }
        last_movable.push((model.joints[j].child, seen));
    }
    let segment = |i: usize| (frames.axes[i + 1].position - frames.axes[i].position).norm() + travel[i];
    let mut reach = Vec::with_capacity(chain.dof());
    for k in 0..chain.dof() {
        if frames.axes[k].kind == JointKind::Prismatic {
            reach.push(1.0);
            continue;
        }
        let mut farthest: f64 = 0.0;
        for ((_, _, probe), (carrier, offset)) in shapes.iter().zip(mounts) {
            let Some(m) = last_movable.iter().find(|(l, _)| l == carrier).and_then(|(_, m)| *m) else {
                continue;
            };
            if m < k {
                continue;
            }
            let Some(link_pose) = poses.iter().find(|(l, _)| l == carrier).map(|(_, p)| *p) else { continue };
            let (centre, radius) = Spatial::bounding_sphere(probe.collider(), &(link_pose * offset));
            let along: f64 = (k..m).map(segment).sum();
            farthest = farthest.max(along + (centre - frames.axes[m].position).norm() + travel[m] + radius);
        }
        reach.push(farthest);
    }
    Ok(reach)
}
