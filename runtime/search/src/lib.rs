//! `atamp-search`: classical planning on the compiler's ground task. States are bitsets of
//! facts; derived facts are recomputed from the axioms in every state; successors come from an
//! index of operators by one of their positive preconditions.

pub mod astar;
pub mod gbfs;
pub mod heuristic;
pub mod lazy;
mod node;
pub mod state;
pub mod successor;

pub use astar::astar;
pub use gbfs::{greedy_best_first, Outcome, Plan, Statistics};
pub use lazy::lazy_greedy_best_first;
pub use state::{SearchTask, State};
