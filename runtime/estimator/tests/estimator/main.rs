//! The tests of atamp-estimator, in one binary: graphs, model files, the plain-Rust forward
//! pass, and the crate's freedom from libtorch.

mod dependencies;
mod graphs;
mod inference;
mod model_file;
mod support;
