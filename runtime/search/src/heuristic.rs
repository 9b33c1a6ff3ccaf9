//! Heuristics over the delete relaxation.

pub mod ff;
pub mod relaxed;

pub use ff::FfHeuristic;
