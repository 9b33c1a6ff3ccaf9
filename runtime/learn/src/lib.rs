//! Training the learnt cost estimator of anticipatory planning: a graph network on libtorch
//! (through tch).
//!
//! This is the only crate of the workspace that links libtorch, and only training needs it:
//! graphs, signatures, model files and the plain-Rust forward pass that planning uses are in
//! `atamp-estimator`, which links no libtorch; this crate re-exports them, so that
//! `atamp_learn::Graph` and `atamp_estimator::Graph` are one type. It knows nothing of planning,
//! domains or `.atamp` files: graphs of numbers go in ([`Graph`], [`Dataset`], their
//! [`FeatureSignature`]) and numbers come out ([`Estimator::predict_batch`]). The network is
//! three [`TransformerConv`] layers (Shi et al. 2021, as PyTorch Geometric computes them), each
//! followed by a leaky ReLU, a readout concatenating the mean and the sum of the node rows of
//! each graph, and one linear output. [`train`] fits it with a seeded split; a model file
//! ([`Estimator::save`], [`Estimator::load`]) is one safetensors file that carries the signature,
//! and [`CompiledEstimator::load`] reads it back without libtorch.

mod batch;
mod error;
mod export;
mod linear;
mod model;
mod optimiser;
mod tensor_graph;
mod train;
mod transformer_conv;

pub use atamp_estimator::{
    read_header, read_model_file, write_model_file, CompiledEstimator, ConvConfig, Dataset, EpochReport,
    EstimatorError, Feature, FeatureSide, FeatureSignature, Graph, HeldOutMeasures, LabelScale, Loss,
    ModelConfig, ModelFormatProblem, ModelHeader, NamedParameter, Optimiser, OrderAccuracy, Origin,
    OutputFloor, PeerExport, SignatureMismatch, Split, TrainOptions, TrainReport, TrainingRecord, HEADER_KEY,
    LEAKY_RELU_SLOPE, MODEL_FORMAT_VERSION, READOUT,
};
pub use error::LearnError;
pub use model::Estimator;
pub use tensor_graph::GraphFromTensors;
pub use train::{mean_absolute_error, train};
pub use transformer_conv::TransformerConv;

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
