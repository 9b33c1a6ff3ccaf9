//! A kinematic chain: the joints on the path from a base link down to a tip link, its movable
//! joints as the configuration's coordinates, and its forward kinematics and Jacobian.

use atamp_geometry::Pose3;
use nalgebra::{Matrix6xX, Vector3};

use crate::error::RobotError;
use crate::model::{JointKind, RobotModel};

/// The joints from `base` to `tip`; a configuration gives one value per movable joint, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// The base link's index.
    pub base: usize,
    /// The tip link's index.
    pub tip: usize,
    /// Every joint on the path, base first.
    pub joints: Vec<usize>,
    /// The movable joints on the path, base first: the configuration's coordinates.
    pub movable: Vec<usize>,
}

impl Chain {
    /// The chain from the link named `base` to the link named `tip`.
    pub fn new(model: &RobotModel, base: &str, tip: &str) -> Result<Chain, RobotError> {
        let (base_index, tip_index) = (model.link(base)?, model.link(tip)?);
        let mut joints = Vec::new();
        let mut link = tip_index;
        while link != base_index {
            let joint = model
                .parent_joint(link)
                .ok_or_else(|| RobotError::NotAChain { base: base.to_string(), tip: tip.to_string() })?;
            joints.push(joint);
            link = model.joints[joint].parent;
        }
        joints.reverse();
        let movable = joints.iter().copied().filter(|&j| model.joints[j].kind != JointKind::Fixed).collect();
        Ok(Chain { base: base_index, tip: tip_index, joints, movable })
    }

    /// Every link the chain moves, by link index: `Some((carrier, pose))` with the chain link it
    /// rides on and its pose in that link's frame. The chain's own links after its first movable
    /// joint carry themselves; links hanging off them (fingers, a head on a lifting torso,
    /// sensors) ride on their nearest chain link with their own joints at 0. Links the chain
    /// does not move, the base's among them, are `None`.
    pub fn moved_links(&self, model: &RobotModel) -> Vec<Option<(usize, Pose3)>> {
        let first_movable = self.joints.iter().position(|j| self.movable.first() == Some(j)).unwrap_or(0);
        let mut mount_of: Vec<Option<(usize, Pose3)>> = vec![None; model.links.len()];
        for &joint in &self.joints[first_movable..] {
            let link = model.joints[joint].child;
            mount_of[link] = Some((link, Pose3::identity()));
        }
        // Joints are ordered parents first, so each link's mount is known before its children's.
        for joint in &model.joints {
            if mount_of[joint.child].is_none() {
                mount_of[joint.child] =
                    mount_of[joint.parent].map(|(carrier, pose)| (carrier, pose * joint.transform(0.0)));
            }
        }
        mount_of
    }

    /// The number of coordinates.
    pub fn dof(&self) -> usize {
        self.movable.len()
    }

    /// The names of the movable joints, in coordinate order.
    pub fn joint_names<'m>(&self, model: &'m RobotModel) -> Vec<&'m str> {
        self.movable.iter().map(|&j| model.joints[j].name.as_str()).collect()
    }

    /// Each coordinate's limits; `None` for continuous joints.
    pub fn limits(&self, model: &RobotModel) -> Vec<Option<(f64, f64)>> {
        self.movable.iter().map(|&j| model.joints[j].limits).collect()
    }

    fn check(&self, q: &[f64]) -> Result<(), RobotError> {
        if q.len() == self.dof() {
            Ok(())
        } else {
            Err(RobotError::WrongDimension { expected: self.dof(), got: q.len() })
        }
    }

    /// The pose of the tip in the base frame at configuration `q`.
    pub fn tip_pose(&self, model: &RobotModel, q: &[f64]) -> Result<Pose3, RobotError> {
        Ok(self.frames(model, q)?.tip)
    }

    /// The pose in the base frame of the base and every link on the chain, at `q`, by link index.
    pub fn link_poses(&self, model: &RobotModel, q: &[f64]) -> Result<Vec<(usize, Pose3)>, RobotError> {
        self.check(q)?;
        let mut pose = Pose3::identity();
        let mut poses = vec![(self.base, pose)];
        let mut coordinates = q.iter();
        for &j in &self.joints {
            let joint = &model.joints[j];
            let value =
                if joint.kind == JointKind::Fixed { 0.0 } else { coordinates.next().copied().unwrap_or(0.0) };
            pose *= joint.transform(value);
            poses.push((joint.child, pose));
        }
        Ok(poses)
    }

    /// The tip pose and each movable joint's axis and position in the base frame.
    pub fn frames(&self, model: &RobotModel, q: &[f64]) -> Result<Frames, RobotError> {
        self.check(q)?;
        let mut pose = Pose3::identity();
        let mut axes = Vec::with_capacity(self.dof());
        let mut coordinates = q.iter();
        for &j in &self.joints {
            let joint = &model.joints[j];
            if joint.kind == JointKind::Fixed {
                pose *= joint.origin;
                continue;
            }
            let frame = pose * joint.origin;
            axes.push(JointAxis {
                kind: joint.kind,
                axis: frame.rotation * joint.axis.into_inner(),
                position: frame.translation.vector,
            });
            pose *= joint.transform(coordinates.next().copied().unwrap_or(0.0));
        }
        Ok(Frames { tip: pose, axes })
    }

    /// The geometric Jacobian of the tip in the base frame: rows 0–2 linear, 3–5 angular velocity.
    pub fn jacobian(&self, frames: &Frames) -> Matrix6xX<f64> {
        let tip = frames.tip.translation.vector;
        let mut jacobian = Matrix6xX::zeros(frames.axes.len());
        for (column, joint) in frames.axes.iter().enumerate() {
            let (linear, angular) = match joint.kind {
                JointKind::Prismatic => (joint.axis, Vector3::zeros()),
                _ => (joint.axis.cross(&(tip - joint.position)), joint.axis),
            };
            jacobian.fixed_view_mut::<3, 1>(0, column).copy_from(&linear);
            jacobian.fixed_view_mut::<3, 1>(3, column).copy_from(&angular);
        }
        jacobian
    }
}

/// A movable joint's axis and position in the base frame.
#[derive(Clone, Debug, PartialEq)]
pub struct JointAxis {
    /// How it moves.
    pub kind: JointKind,
    /// The unit axis in the base frame.
    pub axis: Vector3<f64>,
    /// A point on the axis in the base frame.
    pub position: Vector3<f64>,
}

/// What forward kinematics gives the Jacobian.
#[derive(Clone, Debug, PartialEq)]
pub struct Frames {
    /// The tip pose in the base frame.
    pub tip: Pose3,
    /// The movable joints' axes, base first.
    pub axes: Vec<JointAxis>,
}
