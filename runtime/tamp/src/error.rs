//! Errors of refinement: a domain or scene refinement cannot interpret, and failures of the
//! builtins beneath. A task that has no plan is not an error but an outcome
//! ([`crate::NoPlan`]).

/// What can go wrong before or during refinement.
#[derive(Debug, thiserror::Error)]
pub enum TampError {
    /// The domain, scene or task lacks something refinement needs, or has something it cannot
    /// interpret; the message says what and how to fix it.
    #[error("{message}")]
    Model {
        /// What is wrong.
        message: String,
        /// How to fix it.
        help: String,
    },
    /// A builtin failed (bad arguments, unknown objects, a failed query).
    #[error(transparent)]
    Builtin(#[from] atamp_stdlib::BuiltinError),
    /// A geometric query failed.
    #[error(transparent)]
    Geometry(#[from] atamp_geometry::GeometryError),
    /// A plan file could not be written or read.
    #[error("plan file: {0}")]
    PlanFile(String),
    /// An action's cost came out negative or not a finite number once refinement computed it.
    #[error("`{action}` costs {cost}: a cost must be a finite number, zero or more")]
    BadCost {
        /// The ground action, as a plan writes it.
        action: String,
        /// The value computed.
        cost: f64,
    },
}

impl TampError {
    /// A model error with its help line.
    pub fn model(message: impl Into<String>, help: impl Into<String>) -> TampError {
        TampError::Model { message: message.into(), help: help.into() }
    }

    /// The help line, where there is one.
    pub fn help(&self) -> Option<&str> {
        match self {
            TampError::Model { help, .. } => Some(help),
            TampError::BadCost { .. } => {
                Some("check the action's `:cost`: what it computes from the motion and the state must not go below 0")
            }
            _ => None,
        }
    }
}
