//! Errors of reading robots and of kinematics.

use std::path::PathBuf;

/// What can go wrong with a robot.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// The URDF file could not be read.
    #[error("cannot read `{path}`: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// urdf-rs rejected the XML.
    #[error("invalid URDF: {0}")]
    Parse(String),
    /// A `package://NAME/…` path whose package is not in the map.
    #[error("unknown package `{package}` in `{filename}`: map it to a folder")]
    UnknownPackage {
        /// The package name.
        package: String,
        /// The whole filename.
        filename: String,
    },
    /// A link or joint name the robot does not have.
    #[error("no link `{0}`")]
    UnknownLink(String),
    /// The tree is not a tree: a link with two parents, or no root.
    #[error("malformed kinematic tree: {0}")]
    MalformedTree(String),
    /// Two links with no path from one down to the other.
    #[error("`{tip}` does not descend from `{base}`")]
    NotAChain {
        /// The chain's base link.
        base: String,
        /// The chain's tip link.
        tip: String,
    },
    /// A configuration of the wrong length.
    #[error("expected {expected} joint values, got {got}")]
    WrongDimension {
        /// The chain's number of movable joints.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// A shape the geometry crate rejects.
    #[error(transparent)]
    Geometry(#[from] atamp_geometry::GeometryError),
}
