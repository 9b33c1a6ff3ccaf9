//! The tests of atamp-estimator, in one binary: graphs, model files, the plain-Rust forward
//! pass and its output floor, the held-out measures, and the crate's freedom from libtorch.

mod dependencies;
mod graphs;
mod held_out;
mod inference;
mod model_file;
mod output_floor;
mod support;
