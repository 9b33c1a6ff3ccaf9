//! Heuristics over the delete relaxation.

pub mod admissible;
pub mod ff;
pub mod relaxed;

pub use admissible::{Blind, GoalCount, HMax, Heuristic};
pub use ff::FfHeuristic;
