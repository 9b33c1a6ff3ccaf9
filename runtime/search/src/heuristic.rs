//! The heuristics: over the delete relaxation (h_max, h_add, h_FF), LM-cut, landmarks and the
//! landmark count, and the trivial ones.

pub mod ff;
pub mod landmarks;
pub mod lmcount;
pub mod lmcut;
pub mod relaxed;
pub mod simple;

pub use ff::FfHeuristic;
pub use lmcount::LandmarkCount;
pub use lmcut::LmCut;
pub use simple::{Blind, GoalCount, RelaxedCost};
