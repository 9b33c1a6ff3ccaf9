//! Arm paths planned for the plans that are kept: refinement under
//! [`Settings::defer_arm_paths`](atamp_stdlib::Settings) checks an arm motion's waypoints (IK at
//! the pre-grasp and the grasp, the straight approach) and keeps the pending motion with the
//! situation it starts from; [`complete`] plans those paths there.

use atamp_keys::derive_seed;
use atamp_stdlib::builtins::kinematics::plan_pending;
use atamp_stdlib::{Motion, Value};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::TampError;
use crate::plan::TampPlan;
use crate::refine::Planner;
use crate::state::Situation;

/// An arm motion whose path waits to be planned.
#[derive(Clone, Debug)]
pub struct DeferredMotion {
    /// The plan step whose motion it is.
    pub step: usize,
    /// The motion, its waypoints checked and its path pending.
    pub motion: Motion,
    /// The situation the step starts from.
    pub before: Situation,
}

impl PartialEq for DeferredMotion {
    /// Two are the same when they are the same motion of the same step from the same state (the
    /// situation's worlds follow from its state).
    fn eq(&self, other: &DeferredMotion) -> bool {
        (self.step, &self.motion, &self.before.state) == (other.step, &other.motion, &other.before.state)
    }
}

/// Plans the path of every deferred arm motion of `plan` (each from its own stream of `seed`,
/// up to the planner's attempts per step, the first to the checked waypoints and the others to
/// waypoints solved afresh) and writes it into its step; whether every one was found. A plan
/// for which it returns false is left part-planned and must not be used.
pub fn complete(planner: &Planner<'_>, plan: &mut TampPlan, seed: u64) -> Result<bool, TampError> {
    for (index, deferred) in std::mem::take(&mut plan.deferred).into_iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, index as u64));
        let scene = &deferred.before.scene;
        let mut planned = None;
        for attempt in 0..planner.options().samples_per_step.max(1) {
            if let Value::Motion(motion) = plan_pending(scene, &deferred.motion, attempt > 0, &mut rng)? {
                planned = Some(motion);
                break;
            }
        }
        let Some(motion) = planned else { return Ok(false) };
        let Some(record) = plan.steps.get_mut(deferred.step).and_then(|s| s.motion.as_mut()) else {
            return Err(TampError::model(
                "a deferred motion names a step without a motion",
                "this is a bug in atamp",
            ));
        };
        record.carried = motion.carried.as_deref().map(crate::plan::CarriedRecord::of);
        record.path = motion.path;
        record.length = motion.length;
    }
    Ok(true)
}
