//! Errors of builtin calls: bad arguments, unknown names, and failures of the queries beneath.

/// What can go wrong when a builtin runs.
#[derive(Debug, thiserror::Error)]
pub enum BuiltinError {
    /// No builtin has this name.
    #[error("unknown builtin `{0}`")]
    UnknownBuiltin(String),
    /// An argument of the wrong kind, or too few or too many arguments.
    #[error("`{builtin}`: {problem}")]
    BadArguments {
        /// The builtin.
        builtin: &'static str,
        /// What is wrong, in words.
        problem: String,
    },
    /// An object the scene does not have.
    #[error("no object `{0}` in the scene")]
    UnknownObject(String),
    /// A robot the scene does not have, or one without the part a builtin needs.
    #[error("robot `{robot}` has no {part}")]
    MissingRobotPart {
        /// The robot.
        robot: String,
        /// The part (an arm, a gripper).
        part: &'static str,
    },
    /// `std/path-length` called where no motion was planned.
    #[error("no motion has been planned for this action")]
    NoMotion,
    /// A geometric query failed.
    #[error(transparent)]
    Geometry(#[from] atamp_geometry::GeometryError),
    /// Planning failed with an error (not merely found no path).
    #[error(transparent)]
    Motion(#[from] atamp_motion::MotionError),
    /// Kinematics failed.
    #[error(transparent)]
    Robot(#[from] atamp_robot::RobotError),
}
