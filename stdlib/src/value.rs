//! The values builtins take and return, one variant per kind of the stdlib's signatures.

use atamp_geometry::{Pose2, Pose3, Region2, Region3};

/// A region of the plane or of space.
#[derive(Clone, Debug, PartialEq)]
pub enum Region {
    /// A planar region.
    Planar(Region2),
    /// A spatial region.
    Spatial(Region3),
}

/// What a motion moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotionKind {
    /// The mobile base, in SE(2).
    Base,
    /// The arm, in joint space.
    Arm,
}

/// A planned motion: its path and its length (the action's cost).
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// What moves.
    pub kind: MotionKind,
    /// The configurations, start first.
    pub path: Vec<Vec<f64>>,
    /// The path's length in the space's metric.
    pub length: f64,
    /// Set where only its waypoints are checked and the path between them is still to be
    /// planned ([`crate::Settings::defer_arm_paths`]): `path` then holds the waypoints alone.
    pub pending: Option<Box<PendingArmPath>>,
    /// The item an arm motion carries, and over which of its waypoints.
    pub carried: Option<Box<Carried>>,
}

/// An item an arm motion carries in its gripper over part of its path: a pick holds it from the
/// grasp on, a place until it lets go.
#[derive(Clone, Debug, PartialEq)]
pub struct Carried {
    /// The item.
    pub item: String,
    /// The item's pose in the frame of the gripper (the arm chain's tip).
    pub grip: Pose3,
    /// The first waypoint at which it is held.
    pub from: usize,
    /// The last: it is held at every waypoint from `from` to here, and on the edges between.
    pub to: usize,
}

/// What a pending arm motion does with an item: nothing, take hold of the one it reaches (a
/// pick), or set down the one it holds (a place).
#[derive(Clone, Debug, PartialEq)]
pub enum Handling {
    /// It reaches, and comes back empty-handed.
    Nothing,
    /// It grasps `item` at the end of its approach and comes back holding it at `grip`.
    Picks { item: String, grip: Pose3 },
    /// It holds `item` at `grip` until the end of its approach, and comes back without it.
    Places { item: String, grip: Pose3 },
}

/// What planning a deferred arm motion still needs: `path` holds the current configuration,
/// the pre-grasp and the grasp, all checked, and the straight approach from the pre-grasp to the
/// grasp is checked too (for a pick, then the lift and the retreat with the item, checked too);
/// the path from the current configuration to the pre-grasp and back is not
/// ([`crate::builtins::kinematics::plan_pending`] plans it).
#[derive(Clone, Debug, PartialEq)]
pub struct PendingArmPath {
    /// The robot whose arm moves.
    pub robot: String,
    /// The body the arm may touch (the item it reaches for).
    pub ignoring: Option<String>,
    /// Whether the motion comes back along the same path (a visit).
    pub round_trip: bool,
    /// The gripper's target pose in the world, for solving the waypoints afresh.
    pub target: Pose3,
    /// The item it takes hold of or sets down, if any.
    pub handling: Handling,
}

/// A value of a builtin's parameter or result.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// An object of the scene, by name.
    Object(String),
    /// A number.
    Real(f64),
    /// A truth value.
    Bool(bool),
    /// A planar pose.
    Pose2(Pose2),
    /// A spatial pose.
    Pose3(Pose3),
    /// A robot configuration.
    Conf(Vec<f64>),
    /// A region.
    Region(Region),
    /// The name of an object type.
    Type(String),
    /// A word the builtin interprets.
    Word(String),
    /// A motion.
    Motion(Motion),
    /// Several columns of a feature.
    Vector(Vec<f64>),
    /// No value exists or was found: an unreachable target, no collision-free motion. Refinement
    /// treats it as a failed sample or motion, not as an error.
    Nothing,
}

impl Value {
    /// The word for messages.
    pub fn kind_word(&self) -> &'static str {
        match self {
            Value::Object(_) => "an object",
            Value::Real(_) => "a number",
            Value::Bool(_) => "a truth value",
            Value::Pose2(_) => "a `pose2`",
            Value::Pose3(_) => "a `pose3`",
            Value::Conf(_) => "a `conf`",
            Value::Region(_) => "a region",
            Value::Type(_) => "a type name",
            Value::Word(_) => "a word",
            Value::Motion(_) => "a motion",
            Value::Vector(_) => "a vector",
            Value::Nothing => "nothing",
        }
    }
}
