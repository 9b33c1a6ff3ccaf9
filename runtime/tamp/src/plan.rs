//! What a solve returns: a refined plan (steps with their continuous values, motions and costs,
//! the test facts refinement asserted, the final continuous state), or the report of why there
//! is none.

use atamp_compiler::ir::ObjectId;
use serde::{Deserialize, Serialize};

use crate::state::ContinuousState;

/// A planned motion of one body along configurations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionRecord {
    /// The body that moves (the robot).
    pub body: String,
    /// What moves: the base (written only when it is not) or the arm.
    #[serde(default, skip_serializing_if = "MovedPart::is_base")]
    pub kind: MovedPart,
    /// Its configurations, start first: x, y, yaw for a base, the arm chain's joints for an arm.
    pub path: Vec<Vec<f64>>,
    /// The distance its base drives (m), or the arm's path length in joint space.
    pub length: f64,
    /// The item an arm motion carries in its gripper, and over which configurations.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub carried: Option<CarriedRecord>,
}

/// An item an arm motion holds over part of its path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CarriedRecord {
    /// The item.
    pub item: String,
    /// Its pose in the gripper's frame, as `(pose3 …)` is written: x, y, z, roll, pitch, yaw.
    pub grip: Vec<f64>,
    /// The first configuration (counted from 0) at which the gripper holds it.
    pub from: usize,
    /// The last: it is held at every configuration from `from` to here.
    pub to: usize,
}

impl CarriedRecord {
    /// The record of what a builtin's motion carries.
    pub fn of(carried: &atamp_stdlib::Carried) -> CarriedRecord {
        let (roll, pitch, yaw) = carried.grip.rotation.euler_angles();
        let t = carried.grip.translation.vector;
        CarriedRecord {
            item: carried.item.clone(),
            grip: vec![t.x, t.y, t.z, roll, pitch, yaw],
            from: carried.from,
            to: carried.to,
        }
    }

    /// What a builtin's motion carries, as this records it.
    pub fn carried(&self) -> atamp_stdlib::Carried {
        atamp_stdlib::Carried { item: self.item.clone(), grip: self.grip(), from: self.from, to: self.to }
    }

    /// The item's pose in the gripper's frame.
    pub fn grip(&self) -> atamp_geometry::Pose3 {
        let c = |i: usize| self.grip.get(i).copied().unwrap_or(0.0);
        atamp_geometry::pose3(c(0), c(1), c(2), c(3), c(4), c(5))
    }

    /// Where the gripper holds the item at arm configuration `q`, the arm's chain base at `base`.
    pub fn held_pose(
        &self,
        arm: &atamp_stdlib::scene::Arm,
        base: &atamp_geometry::Pose3,
        q: &[f64],
    ) -> Result<atamp_geometry::Pose3, atamp_robot::RobotError> {
        Ok(base * arm.chain.tip_pose(&arm.model, q)? * self.grip())
    }
}

/// The part of a robot a recorded motion moves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum MovedPart {
    /// The mobile base, in SE(2).
    #[default]
    Base,
    /// The arm, in joint space.
    Arm,
}

impl MovedPart {
    /// Whether it is the base (the default, left out of plan files).
    pub fn is_base(&self) -> bool {
        *self == MovedPart::Base
    }
}

/// One refined step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// The ground action, `move-aside b4`.
    pub action: String,
    /// The continuous parameters a sampler bound: variable name and coordinates.
    pub values: Vec<(String, Vec<f64>)>,
    /// Its motion, if the action has one.
    pub motion: Option<MotionRecord>,
    /// Its cost.
    pub cost: f64,
    /// Test facts refinement found true just before this step, as `(in-way b4 b2)`.
    pub asserted: Vec<String>,
    /// Test facts asserted earlier that refinement found false again just before this step.
    pub retracted: Vec<String>,
}

/// A refined plan.
#[derive(Clone, Debug, PartialEq)]
pub struct TampPlan {
    /// The task, `(reach b3)`.
    pub task: String,
    /// The steps.
    pub steps: Vec<Step>,
    /// The sum of the steps' costs.
    pub cost: f64,
    /// Skeletons the classical planner proposed; one more than the replans.
    pub skeletons: usize,
    /// The route variant it was refined under (see `Scene::route_variant`): its checks ask
    /// the same obstruction questions under it.
    pub route_variant: u64,
    /// Where it started.
    pub start: ContinuousState,
    /// Where it ends.
    pub end: ContinuousState,
    /// Its arm motions whose paths are still to be planned ([`crate::deferred::complete`]); a
    /// plan is printed, written or validated only once this is empty.
    pub deferred: Vec<crate::deferred::DeferredMotion>,
}

impl TampPlan {
    /// The plan without the situations its deferred motions keep (for what reads its states
    /// and steps alone, as an estimator does).
    pub fn without_deferred(&self) -> TampPlan {
        TampPlan {
            task: self.task.clone(),
            steps: self.steps.clone(),
            cost: self.cost,
            skeletons: self.skeletons,
            route_variant: self.route_variant,
            start: self.start.clone(),
            end: self.end.clone(),
            deferred: Vec::new(),
        }
    }

    /// How often refinement replanned.
    pub fn replans(&self) -> usize {
        self.skeletons.saturating_sub(1)
    }

    /// How many bodies other than the robot end somewhere else than they started.
    pub fn moved(&self, model: &crate::Model) -> usize {
        self.moved_except(model, &[])
    }

    /// How many bodies, not the robot and not one of `kept`, end where they did not start: with
    /// a task's goal objects as `kept`, the bodies moved out of the way.
    pub fn moved_except(&self, model: &crate::Model, kept: &[ObjectId]) -> usize {
        let robot = model.robot();
        self.start
            .values
            .iter()
            .filter(|((function, arguments), value)| {
                *function == model.pose
                    && arguments.as_slice() != [robot]
                    && !(arguments.len() == 1 && kept.contains(&arguments[0]))
                    && self.end.values.get(&(*function, arguments.clone())) != Some(*value)
            })
            .count()
    }

    /// How many steps are of the action called `name`.
    pub fn count(&self, name: &str) -> usize {
        self.steps.iter().filter(|s| s.action.split_whitespace().next() == Some(name)).count()
    }
}

/// Why one step could not be refined.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepFailure {
    /// The ground action.
    pub step: String,
    /// Its position in the skeleton.
    pub index: usize,
    /// Refinement attempts made (each draws every sampler and plans the motion).
    pub attempts: usize,
    /// Attempts whose motion the planner found none for.
    pub motion_failures: usize,
    /// Attempts whose sampled values no longer certified once the motion moved the robot.
    pub uncertified_after_motion: usize,
    /// Samplers that drew no certified value within their budget.
    pub exhausted_samplers: Vec<String>,
    /// Tests of the precondition the scene makes true: they become facts.
    pub true_tests: Vec<String>,
    /// Tests of the precondition the scene makes false.
    pub false_tests: Vec<String>,
}

/// One skeleton tried.
#[derive(Clone, Debug, PartialEq)]
pub struct SkeletonAttempt {
    /// Its actions, from the state it was planned in.
    pub actions: Vec<String>,
    /// The step that failed, if one did.
    pub failure: Option<StepFailure>,
}

/// Why a solve found no plan.
#[derive(Clone, Debug, PartialEq)]
pub enum NoPlanReason {
    /// With the facts refinement asserted, the classical planner proves the goal unreachable.
    SymbolicallyUnsolvable,
    /// A step failed and no test of its precondition explains why: replanning would propose
    /// the same step.
    Unexplained,
    /// The skeleton limit ran out.
    SkeletonLimit(usize),
    /// The time limit ran out.
    TimeLimit,
    /// Plans were found on their arm motions' grasp checks, but no path to a grasp of any of
    /// them (see [`crate::deferred`]).
    ArmPaths,
}

/// The report of a failed solve: what was tried and what failed.
#[derive(Clone, Debug, PartialEq)]
pub struct NoPlan {
    /// The task.
    pub task: String,
    /// Why it ended.
    pub reason: NoPlanReason,
    /// The skeletons, in order.
    pub skeletons: Vec<SkeletonAttempt>,
    /// Every test fact asserted.
    pub asserted: Vec<String>,
}

impl NoPlan {
    /// The report of `task` whose plans all passed their grasp checks but had an arm path the
    /// motion planner could not find: no skeleton failed, no test was asserted.
    pub fn arm_paths(task: String) -> NoPlan {
        NoPlan { task, reason: NoPlanReason::ArmPaths, skeletons: Vec::new(), asserted: Vec::new() }
    }

    /// The report as lines a user can act on.
    pub fn explain(&self) -> Vec<String> {
        let mut lines = vec![match &self.reason {
            NoPlanReason::SymbolicallyUnsolvable => {
                "no skeleton reaches the goal once the tests found true are facts".to_string()
            }
            NoPlanReason::Unexplained => {
                "a step failed and no test in its precondition says why, so replanning cannot avoid it"
                    .to_string()
            }
            NoPlanReason::SkeletonLimit(n) => format!("the limit of {n} skeletons ran out"),
            NoPlanReason::TimeLimit => "the time limit ran out".to_string(),
            NoPlanReason::ArmPaths => {
                "every plan found had an arm motion whose grasp checks passed but whose path the motion planner could not find".to_string()
            }
        }];
        for (i, skeleton) in self.skeletons.iter().enumerate() {
            lines.push(format!("skeleton {}: {}", i + 1, skeleton.actions.join("; ")));
            if let Some(f) = &skeleton.failure {
                lines.push(format!(
                    "  step {} `{}` failed after {} attempt{} ({} without a motion, {} with samples the motion invalidated)",
                    f.index + 1,
                    f.step,
                    f.attempts,
                    if f.attempts == 1 { "" } else { "s" },
                    f.motion_failures,
                    f.uncertified_after_motion
                ));
                if !f.exhausted_samplers.is_empty() {
                    lines.push(format!("  samplers exhausted: {}", f.exhausted_samplers.join(", ")));
                }
                if !f.true_tests.is_empty() {
                    lines.push(format!("  tests found true: {}", f.true_tests.join(" ")));
                }
                if !f.false_tests.is_empty() {
                    lines.push(format!("  tests false: {}", f.false_tests.join(" ")));
                }
            }
        }
        lines
    }

    /// A help line: what to change.
    pub fn help(&self) -> String {
        let exhausted = self
            .skeletons
            .iter()
            .filter_map(|s| s.failure.as_ref())
            .any(|f| !f.exhausted_samplers.is_empty());
        match self.reason {
            NoPlanReason::SkeletonLimit(_) => "raise the skeleton limit, or check that moved bodies have room to go".into(),
            NoPlanReason::TimeLimit => "raise the time limit".into(),
            NoPlanReason::ArmPaths => {
                "raise the motion planner's iterations, or give the arm more room around the grasps".into()
            }
            _ if exhausted => "the samplers found no free value: give them a larger region or the scene fewer bodies".into(),
            NoPlanReason::Unexplained => {
                "the motion fails for a reason no test names: make the route possible (walls, room size) or add a test for what blocks it".into()
            }
            NoPlanReason::SymbolicallyUnsolvable => {
                "every skeleton needs something the scene rules out: check the scene, or the domain's actions".into()
            }
        }
    }
}

/// What a solve returns.
#[derive(Clone, Debug, PartialEq)]
pub enum Solve {
    /// A refined plan.
    Plan(TampPlan),
    /// No plan, and why.
    NoPlan(NoPlan),
}
