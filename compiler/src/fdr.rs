//! A finite-domain (SAS+) representation of a ground task, beside its facts: mutex groups found
//! by invariant synthesis on the lifted domain ([`invariant`], after Helmert 2009, "Concise
//! finite-domain representations for PDDL planning tasks"), instantiated on the task's reachable
//! facts and chosen greedily to cover them ([`groups`]). Each chosen group is one variable whose
//! values are its facts, plus "none of those" where the group can be empty; every fact no group
//! covers is a variable of two values. [`relevance`] marks the variables the goal depends on;
//! [`order`] ranks variables and values as Fast Downward's translator orders them.

pub mod groups;
pub mod invariant;
pub mod order;
pub mod relevance;

pub use groups::{finite_domain, FdrVariable, FiniteDomain};
pub use invariant::{synthesise, Invariant, Part};
pub use order::fact_ranks;
