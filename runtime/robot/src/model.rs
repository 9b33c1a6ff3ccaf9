//! A robot's kinematic tree as the planner needs it: links with collision shapes and joints with
//! origins, axes and limits, in nalgebra and atamp-geometry types, built from urdf-rs's records.

use std::collections::BTreeMap;
use std::path::PathBuf;

use atamp_geometry::{pose3, Pose3, Shape3};
use nalgebra::{Translation3, Unit, UnitQuaternion, Vector3};

use crate::error::RobotError;

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rigid.
    Fixed,
    /// Rotation about the axis within limits.
    Revolute,
    /// Rotation about the axis without limits; the angle wraps.
    Continuous,
    /// Translation along the axis within limits.
    Prismatic,
}

/// A joint between a parent and a child link.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Its name.
    pub name: String,
    /// How it moves.
    pub kind: JointKind,
    /// The parent link's index.
    pub parent: usize,
    /// The child link's index.
    pub child: usize,
    /// The joint frame in the parent link's frame.
    pub origin: Pose3,
    /// The axis of motion in the joint frame (x where the URDF gives none or a zero vector).
    pub axis: Unit<Vector3<f64>>,
    /// Lower and upper position limits, for revolute and prismatic joints.
    pub limits: Option<(f64, f64)>,
    /// The URDF's velocity limit (rad/s or m/s) where it gives a positive one.
    pub velocity: Option<f64>,
}

impl Joint {
    /// The child link's frame in the parent's at joint position `q`.
    pub fn transform(&self, q: f64) -> Pose3 {
        match self.kind {
            JointKind::Fixed => self.origin,
            JointKind::Revolute | JointKind::Continuous => {
                self.origin
                    * Pose3::from_parts(
                        Translation3::identity(),
                        UnitQuaternion::from_axis_angle(&self.axis, q),
                    )
            }
            JointKind::Prismatic => {
                self.origin
                    * Pose3::from_parts(
                        Translation3::from(self.axis.into_inner() * q),
                        UnitQuaternion::identity(),
                    )
            }
        }
    }
}

/// A collision mesh the model names but does not load: atamp collides primitives only.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshReference {
    /// The mesh's pose in the link frame.
    pub origin: Pose3,
    /// The resolved file.
    pub file: PathBuf,
}

/// A link and its collision geometry in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Its name.
    pub name: String,
    /// Primitive collision shapes and their poses in the link frame.
    pub collisions: Vec<(Pose3, Shape3)>,
    /// Collision meshes, resolved but not loaded.
    pub meshes: Vec<MeshReference>,
}

/// A robot: links, joints, and the root link that no joint moves.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotModel {
    /// Its name.
    pub name: String,
    /// Its links.
    pub links: Vec<Link>,
    /// Its joints, ordered so that each joint's parent link is placed before it (parents first).
    pub joints: Vec<Joint>,
    /// The root link's index.
    pub root: usize,
    parent_joint: Vec<Option<usize>>,
}

fn urdf_pose(pose: &urdf_rs::Pose) -> Pose3 {
    let (t, r) = (pose.xyz.0, pose.rpy.0);
    pose3(t[0], t[1], t[2], r[0], r[1], r[2])
}

fn urdf_shape(geometry: &urdf_rs::Geometry) -> Option<Shape3> {
    Some(match geometry {
        urdf_rs::Geometry::Box { size } => Shape3::cuboid(size.0[0], size.0[1], size.0[2]),
        urdf_rs::Geometry::Cylinder { radius, length } => {
            Shape3::Cylinder { half_height: length / 2.0, radius: *radius }
        }
        urdf_rs::Geometry::Capsule { radius, length } => {
            Shape3::Capsule { half_length: length / 2.0, radius: *radius }
        }
        urdf_rs::Geometry::Sphere { radius } => Shape3::Sphere { radius: *radius },
        urdf_rs::Geometry::Mesh { .. } => return None,
    })
}

fn urdf_link(link: &urdf_rs::Link) -> Link {
    let mut collisions = Vec::new();
    let mut meshes = Vec::new();
    for collision in &link.collision {
        let origin = urdf_pose(&collision.origin);
        match (&collision.geometry, urdf_shape(&collision.geometry)) {
            (_, Some(shape)) => collisions.push((origin, shape)),
            (urdf_rs::Geometry::Mesh { filename, .. }, None) => {
                meshes.push(MeshReference { origin, file: PathBuf::from(filename) })
            }
            (_, None) => {}
        }
    }
    Link { name: link.name.clone(), collisions, meshes }
}

impl RobotModel {
    /// Builds the model from urdf-rs's records, checking that the joints form a tree.
    pub fn from_urdf(robot: &urdf_rs::Robot) -> Result<RobotModel, RobotError> {
        let links: Vec<Link> = robot.links.iter().map(urdf_link).collect();
        let index: BTreeMap<&str, usize> =
            links.iter().enumerate().map(|(i, l)| (l.name.as_str(), i)).collect();
        let link_index =
            |name: &str| index.get(name).copied().ok_or_else(|| RobotError::UnknownLink(name.to_string()));
        let mut joints = Vec::new();
        for joint in &robot.joints {
            let kind = match joint.joint_type {
                urdf_rs::JointType::Fixed => JointKind::Fixed,
                urdf_rs::JointType::Revolute => JointKind::Revolute,
                urdf_rs::JointType::Continuous => JointKind::Continuous,
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                _ => {
                    return Err(RobotError::MalformedTree(format!(
                        "joint `{}`: unsupported type",
                        joint.name
                    )))
                }
            };
            let axis = Vector3::from(joint.axis.xyz.0);
            let limits = matches!(kind, JointKind::Revolute | JointKind::Prismatic)
                .then_some((joint.limit.lower, joint.limit.upper));
            joints.push(Joint {
                name: joint.name.clone(),
                kind,
                parent: link_index(&joint.parent.link)?,
                child: link_index(&joint.child.link)?,
                origin: urdf_pose(&joint.origin),
                axis: Unit::try_new(axis, 1e-12).unwrap_or_else(Vector3::x_axis),
                limits,
                velocity: (joint.limit.velocity.is_finite() && joint.limit.velocity > 0.0)
                    .then_some(joint.limit.velocity),
            });
        }
        let mut parent_joint = vec![None; links.len()];
        for (j, joint) in joints.iter().enumerate() {
            if parent_joint[joint.child].replace(j).is_some() {
                return Err(RobotError::MalformedTree(format!(
                    "link `{}` has two parents",
                    links[joint.child].name
                )));
            }
        }
        let roots: Vec<usize> = (0..links.len()).filter(|&l| parent_joint[l].is_none()).collect();
        let [root] = roots[..] else {
            return Err(RobotError::MalformedTree(format!("{} root links", roots.len())));
        };
        // Order joints parents first, by a walk down from the root; a cycle leaves joints unvisited.
        let mut order = Vec::with_capacity(joints.len());
        let mut frontier = vec![root];
        while let Some(link) = frontier.pop() {
            for (j, joint) in joints.iter().enumerate() {
                if joint.parent == link {
                    order.push(j);
                    frontier.push(joint.child);
                }
            }
        }
        if order.len() != joints.len() {
            return Err(RobotError::MalformedTree("a cycle of joints".to_string()));
        }
        let joints: Vec<Joint> = order.iter().map(|&j| joints[j].clone()).collect();
        let mut parent_joint = vec![None; links.len()];
        for (j, joint) in joints.iter().enumerate() {
            parent_joint[joint.child] = Some(j);
        }
        Ok(RobotModel { name: robot.name.clone(), links, joints, root, parent_joint })
    }

    /// The index of the link with this name.
    pub fn link(&self, name: &str) -> Result<usize, RobotError> {
        self.links
            .iter()
            .position(|l| l.name == name)
            .ok_or_else(|| RobotError::UnknownLink(name.to_string()))
    }

    /// The index of the joint with this name.
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The joint whose child is `link`; none for the root.
    pub fn parent_joint(&self, link: usize) -> Option<usize> {
        self.parent_joint.get(link).copied().flatten()
    }

    /// The pose of every link in the root frame, with `positions[j]` the position of joint `j`
    /// (ignored for fixed joints).
    pub fn link_poses(&self, positions: &[f64]) -> Result<Vec<Pose3>, RobotError> {
        if positions.len() != self.joints.len() {
            return Err(RobotError::WrongDimension { expected: self.joints.len(), got: positions.len() });
        }
        let mut poses = vec![Pose3::identity(); self.links.len()];
        for (joint, q) in self.joints.iter().zip(positions) {
            poses[joint.child] = poses[joint.parent] * joint.transform(*q);
        }
        Ok(poses)
    }
}
