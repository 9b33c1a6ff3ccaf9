//! Plan files: refined plans as versioned RON, byte-identical for the same inputs and seeds (no
//! timestamps or timings in them, and no path but the scene file as the command named it), read
//! back by `atamp validate DOMAIN PLAN.ron`, which rebuilds the scene they record and re-checks
//! every task, and by the tests.

use serde::{Deserialize, Serialize};

use crate::error::TampError;
use crate::model::Model;
use crate::plan::{Step, TampPlan};
use crate::state::{ContinuousState, NamedValue};

/// The plan file format's version; bump it on any change a reader would notice.
pub const PLAN_FILE_VERSION: u32 = 3;

/// A plan file: one or more tasks planned in sequence in one scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanFile {
    /// [`PLAN_FILE_VERSION`] when written.
    pub version: u32,
    /// The domain's name.
    pub domain: String,
    /// The scene's name.
    pub scene: String,
    /// The file the scene was read from (`--scene`), as the command line gave it; `None` for the
    /// domain's own scene.
    pub scene_file: Option<String>,
    /// The seed of the random scene, if it was generated.
    pub scene_seed: Option<u64>,
    /// The planner's seed.
    pub seed: u64,
    /// Plans sampled per task, the cheapest kept.
    pub candidates: usize,
    /// The tasks, in order.
    pub tasks: Vec<PlannedTask>,
}

/// One task's plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlannedTask {
    /// The task, `(reach b3)`.
    pub task: String,
    /// The plan's cost.
    pub cost: f64,
    /// Skeletons the classical planner proposed.
    pub skeletons: usize,
    /// The route variant it was refined under (version 3 on).
    pub route_variant: u64,
    /// The continuous state it starts from.
    pub start: Vec<NamedValue>,
    /// Its steps, each with its values, motion and cost.
    pub steps: Vec<Step>,
    /// The continuous state it ends in.
    pub end: Vec<NamedValue>,
}

impl PlannedTask {
    /// The file form of a plan.
    pub fn of(model: &Model, plan: &TampPlan) -> PlannedTask {
        PlannedTask {
            task: plan.task.clone(),
            cost: plan.cost,
            skeletons: plan.skeletons,
            route_variant: plan.route_variant,
            start: plan.start.named(model),
            steps: plan.steps.clone(),
            end: plan.end.named(model),
        }
    }

    /// The plan it describes.
    pub fn plan(&self, model: &Model) -> Result<TampPlan, TampError> {
        Ok(TampPlan {
            task: self.task.clone(),
            steps: self.steps.clone(),
            cost: self.cost,
            skeletons: self.skeletons,
            route_variant: self.route_variant,
            start: ContinuousState::from_named(model, &self.start)?,
            end: ContinuousState::from_named(model, &self.end)?,
            deferred: Vec::new(),
        })
    }
}

impl PlanFile {
    /// The file as RON text.
    pub fn to_ron(&self) -> Result<String, TampError> {
        let config = ron::ser::PrettyConfig::new().indentor("  ".to_string()).compact_arrays(true);
        let mut text =
            ron::ser::to_string_pretty(self, config).map_err(|e| TampError::PlanFile(e.to_string()))?;
        text.push('\n');
        Ok(text)
    }

    /// A file read back from RON text.
    pub fn from_ron(text: &str) -> Result<PlanFile, TampError> {
        let file: PlanFile = ron::from_str(text).map_err(|e| TampError::PlanFile(e.to_string()))?;
        if file.version != PLAN_FILE_VERSION {
            return Err(TampError::PlanFile(format!(
                "version {} is not the version this atamp reads ({PLAN_FILE_VERSION})",
                file.version
            )));
        }
        Ok(file)
    }
}
