//! `atamp-tamp`: refinement task and motion planning over compiled `.atamp` domains, in the
//! style of Srivastava et al. (2014). The classical planner proposes a skeleton on the ground
//! task with every geometric test optimistically false; refinement binds each step's continuous
//! parameters with the domain's samplers, plans its motion on the current scene and computes its
//! cost; when a step cannot be refined, the tests in its precondition that the scene makes true
//! become facts and the planner replans from there. Nothing here knows a domain: NAMO lives in
//! `.atamp` and the stdlib's builtins.

pub mod action;
pub mod anticipate;
pub mod decide;
pub mod deferred;
pub mod elevation;
pub mod error;
pub mod facts;
pub mod featurise;
pub mod generate;
pub mod geometric_need;
pub mod interpret;
pub mod load;
pub mod model;
pub mod observe;
pub mod plan;
pub mod plan_file;
pub mod prepare;
pub mod refine;
pub mod regions;
pub mod render;
pub mod robots;
pub mod scene_choice;
pub mod shapes;
pub mod state;
pub mod strip;
pub mod task;
pub mod trajectory;
pub mod validate;
pub mod viewer;

pub use error::TampError;
pub use model::Model;
pub use plan::{CarriedRecord, MotionRecord, NoPlan, NoPlanReason, Solve, Step, TampPlan};
pub use refine::{Options, Planner};
pub use state::{ContinuousState, NamedValue, Situation};
pub use task::TaskInstance;
