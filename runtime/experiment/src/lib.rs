//! `atamp-experiment`: everything that measures anticipatory planning, beside `atamp-tamp`,
//! which plans. Datasets of states labelled with their exact anticipatory cost (generation in
//! parts, the manifest), the trained estimator behind tamp's estimate callbacks, the training set
//! a dataset featurises into, trials of the paper's four planners and their store, the
//! evaluation pipeline, summaries, the report and the plot.
//!
//! It reads and writes its own files (datasets, trials, results) but prints nothing and chooses
//! no exit code: every function returns an [`ExperimentError`] with a code, a message and a help
//! line, and the CLI renders it. It links no libtorch: estimates run on the plain-Rust forward
//! pass, and training is the `atamp-train` executable's.

pub mod blocking;
pub mod datagen;
pub mod dataset;
pub mod error;
pub mod estimator;
pub mod estimator_report;
pub mod eval;
pub mod evaluate;
pub mod label;
pub mod label_check;
pub mod plot;
pub mod report;
pub mod schema;
pub mod store;
pub mod summary;
pub mod training_set;

pub use error::{ErrorKind, ExperimentError};
