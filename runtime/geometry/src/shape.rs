//! Solid shapes in 2-D and 3-D, described in the body's own frame. They are plain data; the world
//! compiles each to a parry shape once, when a body is added or a probe is made.

use nalgebra::{Point2, Point3, Vector2, Vector3};

use crate::pose::{Pose2, Pose3};

/// A planar solid, centred on its frame's origin unless it says otherwise.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape2 {
    /// A disk of the given radius.
    Disk {
        /// Radius (m).
        radius: f64,
    },
    /// An axis-aligned box (in its own frame) of the given half extents.
    Box {
        /// Half the width and height (m).
        half_extents: Vector2<f64>,
    },
    /// A capsule: a segment along the frame's x axis swept by a disk.
    Capsule {
        /// Half the segment's length (m).
        half_length: f64,
        /// Radius of the swept disk (m).
        radius: f64,
    },
    /// The convex hull of a set of points.
    ConvexHull {
        /// Points whose hull is the shape (at least three, not collinear).
        points: Vec<Point2<f64>>,
    },
    /// A union of shapes, each placed in this frame.
    Compound {
        /// The parts and their poses.
        parts: Vec<(Pose2, Shape2)>,
    },
}

/// A spatial solid, centred on its frame's origin unless it says otherwise.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape3 {
    /// A ball of the given radius.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// An axis-aligned box (in its own frame) of the given half extents.
    Box {
        /// Half the sizes along x, y and z (m).
        half_extents: Vector3<f64>,
    },
    /// A cylinder along the frame's z axis (URDF's convention).
    Cylinder {
        /// Half the height (m).
        half_height: f64,
        /// Radius (m).
        radius: f64,
    },
    /// A capsule: a segment along the frame's z axis swept by a ball.
    Capsule {
        /// Half the segment's length (m).
        half_length: f64,
        /// Radius of the swept ball (m).
        radius: f64,
    },
    /// The convex hull of a set of points.
    ConvexHull {
        /// Points whose hull is the shape (at least four, not coplanar).
        points: Vec<Point3<f64>>,
    },
    /// A union of shapes, each placed in this frame.
    Compound {
        /// The parts and their poses.
        parts: Vec<(Pose3, Shape3)>,
    },
}

impl Shape2 {
    /// A box of full width `w` and height `h`.
    pub fn rectangle(w: f64, h: f64) -> Shape2 {
        Shape2::Box { half_extents: Vector2::new(w / 2.0, h / 2.0) }
    }
}

impl Shape3 {
    /// A box of full sizes `x`, `y`, `z`.
    pub fn cuboid(x: f64, y: f64, z: f64) -> Shape3 {
        Shape3::Box { half_extents: Vector3::new(x / 2.0, y / 2.0, z / 2.0) }
    }
}
