//! The one error type of `atamp-learn`: `atamp-estimator`'s (bad graphs, mismatched signatures,
//! bad options, bad model files), and what only tensors and libtorch add.

use atamp_estimator::EstimatorError;

/// Everything that can go wrong while building, training, saving or loading an estimator.
#[derive(Debug, thiserror::Error)]
pub enum LearnError {
    /// A problem with graphs, options or model files, as `atamp-estimator` reports it.
    #[error(transparent)]
    Estimator(#[from] EstimatorError),
    /// A tensor handed to [`crate::GraphFromTensors::from_tensors`] has the wrong rank or
    /// element kind.
    #[error("{what} must be a {expected} tensor, got kind {kind} of shape {shape:?}")]
    TensorShape {
        /// Which tensor.
        what: &'static str,
        /// What was expected, in words.
        expected: &'static str,
        /// The element kind found.
        kind: String,
        /// The shape found.
        shape: Vec<i64>,
    },
    /// libtorch reported an error.
    #[error("libtorch: {0}")]
    Torch(#[from] tch::TchError),
}
