//! The one error type of the experiment crate: a stable code, a message and a help line, as
//! every command shows it, and what kind of failure it is (the CLI maps the kind to an exit code).

use atamp_tamp::TampError;

/// What kind of failure an [`ExperimentError`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The input is wrong: arguments, files, a domain, a model of another featurisation.
    BadInput,
    /// atamp failed where it should not have (a bug, or a machine that refused threads).
    Internal,
    /// A stage run as its own process failed and has already said why: exit with its code.
    Reported(i32),
}

/// A failure of a dataset, training-set, trial or evaluation step.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct ExperimentError {
    /// The stable code, `atamp::eval::results`.
    pub code: String,
    /// What went wrong.
    pub message: String,
    /// How to fix it.
    pub help: String,
    /// What kind of failure it is.
    pub kind: ErrorKind,
}

impl ExperimentError {
    /// Bad input with code `code`.
    pub fn bad_input(
        code: &str,
        message: impl std::fmt::Display,
        help: impl std::fmt::Display,
    ) -> ExperimentError {
        ExperimentError {
            code: code.to_owned(),
            message: message.to_string(),
            help: help.to_string(),
            kind: ErrorKind::BadInput,
        }
    }

    /// An internal failure with code `code`.
    pub fn internal(
        code: &str,
        message: impl std::fmt::Display,
        help: impl std::fmt::Display,
    ) -> ExperimentError {
        ExperimentError { kind: ErrorKind::Internal, ..ExperimentError::bad_input(code, message, help) }
    }

    /// A stage that already reported its failure and exited with `exit`.
    pub fn reported(code: &str, exit: i32) -> ExperimentError {
        ExperimentError { kind: ErrorKind::Reported(exit), ..ExperimentError::bad_input(code, "", "") }
    }

    /// A refinement error of the step coded `code`, with the error's own help line where it has
    /// one; file errors get the `write` code of the step's command.
    pub fn tamp(code: &str, error: &TampError) -> ExperimentError {
        ExperimentError::bad_input(
            code,
            error,
            error.help().unwrap_or("check the domain and scene with `atamp check`"),
        )
    }
}
