//! The tests of atamp-learn, in one binary so that libtorch is linked into one test executable.

mod best_epoch;
mod graphs;
mod model_file;
mod pyg;
mod support;
mod training;
