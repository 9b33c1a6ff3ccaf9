//! Errors of motion planning: geometric queries that fail and problems that are malformed.

/// What can go wrong while planning.
#[derive(Debug, thiserror::Error)]
pub enum MotionError {
    /// A collision query failed.
    #[error(transparent)]
    Geometry(#[from] atamp_geometry::GeometryError),
    /// Forward kinematics failed.
    #[error(transparent)]
    Robot(#[from] atamp_robot::RobotError),
    /// A configuration of the wrong length.
    #[error("expected a configuration of {expected} values, got {got}")]
    WrongDimension {
        /// The space's dimension.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// No collision-free goal configuration was found for a scene.
    #[error("no collision-free goal configuration")]
    NoGoal,
}
