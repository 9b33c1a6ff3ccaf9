//! The learnt cost estimator of anticipatory planning: a graph network on libtorch (through tch).
//!
//! This is the only crate of the workspace that links libtorch. It knows nothing of planning,
//! domains or `.atamp` files: graphs of numbers go in ([`Graph`], [`Dataset`], their
//! [`FeatureSignature`]) and numbers come out ([`Estimator::predict_batch`]). The network is
//! three [`TransformerConv`] layers (Shi et al. 2021, as PyTorch Geometric computes them), each
//! followed by a leaky ReLU, a readout concatenating the mean and the sum of the node rows of
//! each graph, and one linear output. [`train`] fits it with a seeded split; a model file
//! ([`Estimator::save`], [`Estimator::load`]) is one safetensors file that carries the signature.

mod batch;
mod error;
mod graph;
mod inference;
mod linear;
mod model;
mod model_file;
mod optimiser;
mod signature;
mod train;
mod transformer_conv;

pub use error::{LearnError, ModelFormatProblem};
pub use graph::{Dataset, Graph};
pub use inference::CompiledEstimator;
pub use model::{Estimator, LabelScale, ModelConfig, NamedParameter, Origin, LEAKY_RELU_SLOPE};
pub use model_file::{read_header, ModelHeader, HEADER_KEY, MODEL_FORMAT_VERSION};
pub use optimiser::Optimiser;
pub use signature::{Feature, FeatureSide, FeatureSignature, SignatureMismatch};
pub use train::{mean_absolute_error, train, EpochReport, Loss, TrainOptions, TrainReport, TrainingRecord};
pub use transformer_conv::{ConvConfig, TransformerConv};

/// The tch this crate is built on, for callers that hand it tensors.
pub use tch;

/// Sets libtorch to one intra-op thread, once per process.
///
/// Callers parallelise over graphs (rayon) instead; one thread per operation also keeps the
/// order of floating-point reductions, and so every result, the same from run to run. Every
/// entry point of this crate calls it; calling it again is free.
pub fn init_threads() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| tch::set_num_threads(1));
}
