//! The trained cost estimator of anticipatory planning, without libtorch: what planning needs of
//! a model that `atamp-learn` trained.
//!
//! It knows nothing of planning, domains or `.atamp` files, and it links no libtorch, so a
//! program that only plans with a trained model pays neither libtorch's start-up nor its size.
//! Graphs of numbers go in ([`Graph`], [`Dataset`], their [`FeatureSignature`]) and numbers come
//! out ([`CompiledEstimator::predict`]). A model file ([`write_model_file`], [`read_model_file`],
//! [`read_header`]) is one safetensors file whose JSON header records the architecture
//! ([`ModelConfig`]), the signature, the label scale, the domain and featurisation trained for
//! ([`Origin`]) and the training run ([`TrainingRecord`]). [`CompiledEstimator::load`] reads one
//! and computes the network — three TransformerConv layers with leaky ReLU, a mean‖sum readout
//! and one linear output under a smooth floor at zero ([`OutputFloor`]) — in plain Rust, as
//! `atamp-learn`'s libtorch pass does. What training measures on its held-out graphs (the
//! [`Split`], [`order_accuracy`], the constant baseline) is here too, as pure functions of a seed.

mod architecture;
mod error;
mod graph;
mod held_out;
mod inference;
mod model_file;
mod peer_export;
mod record;
mod signature;

pub use architecture::{
    ConvConfig, LabelScale, ModelConfig, NamedParameter, Origin, OutputFloor, LEAKY_RELU_SLOPE, MAX_LAYERS,
    MAX_LAYER_WIDTH,
};
pub use error::{EstimatorError, ModelFormatProblem};
pub use graph::{Dataset, Graph};
pub use held_out::{
    constant_error, median, order_accuracy, order_accuracy_over, order_pairs, training_stream, OrderAccuracy,
    Split, ORDER_PAIRS,
};
pub use inference::CompiledEstimator;
pub use model_file::{
    read_header, read_model_file, write_model_file, ModelHeader, HEADER_KEY, MODEL_FORMAT_VERSION, READOUT,
};
pub use peer_export::{ExportedGraph, PeerExport, PEER_EXPORT_VERSION};
pub use record::{EpochReport, HeldOutMeasures, Loss, Optimiser, TrainOptions, TrainReport, TrainingRecord};
pub use signature::{Feature, FeatureSide, FeatureSignature, SignatureMismatch};
