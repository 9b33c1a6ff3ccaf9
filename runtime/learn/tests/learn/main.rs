//! The tests of atamp-learn, in one binary so that libtorch is linked into one test executable.

mod graphs;
mod model_file;
mod pyg;
mod support;
mod training;
