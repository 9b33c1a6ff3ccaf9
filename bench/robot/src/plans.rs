//! What the cabinet's own plans ask of the arm: the gripper poses of their picks and places
//! (reachable by construction, for the IK section) and the first pick's outward motion, from
//! the carry configuration to the pre-grasp, as a joint-space planning problem (for the arm
//! section).

use atamp_geometry::Pose3;
use atamp_tamp::generate::generate;
use atamp_tamp::plan::MovedPart;
use atamp_tamp::task::parse;
use atamp_tamp::{Model, Options, Planner, Situation, Solve, TampPlan};

use crate::fetch::Error;

/// The arm configurations at which the plans' picks close the gripper and their places open
/// it, over random cabinet scenes (unloading everything, then loading everything) until `count`
/// are found or 60 scenes are tried.
pub fn grasp_configurations(model: &Model, count: usize) -> Result<Vec<Vec<f64>>, Error> {
    let settings = Options::default().settings;
    let mut planner = Planner::new(model, Options::default())?;
    let mut found = Vec::new();
    for seed in 0..60u64 {
        if found.len() >= count {
            break;
        }
        let situation = generate(model, seed, &settings)?;
        for task in ["(unload (mug bottle bowl))", "(load (mug bottle bowl))"] {
            let task = parse(model, task)?;
            if let Solve::Plan(plan) = planner.solve(&situation, &task, seed)? {
                found.extend(grasps_of(&plan));
            }
        }
    }
    found.truncate(count);
    Ok(found)
}

fn grasps_of(plan: &TampPlan) -> Vec<Vec<f64>> {
    let mut grasps = Vec::new();
    for step in &plan.steps {
        let Some(motion) = &step.motion else { continue };
        let Some(carried) = &motion.carried else { continue };
        if motion.kind != MovedPart::Arm {
            continue;
        }
        let at = if step.action.starts_with("pick") { carried.from } else { carried.to };
        if let Some(q) = motion.path.get(at) {
            grasps.push(q.clone());
        }
    }
    grasps
}

/// One arm planning problem from a plan: the world as the pick finds it, where the base stands,
/// the item the arm may touch, and the motion's ends.
pub struct ArmProblem {
    pub situation: Situation,
    pub base: Pose3,
    pub item: String,
    pub start: Vec<f64>,
    pub goal: Vec<f64>,
}

/// The first pick of `task`'s plan in `situation`, its arm paths left unplanned: from the carry
/// configuration to the pre-grasp, with Fetch where the drive before it left it.
pub fn first_pick(model: &Model, situation: &Situation, task: &str) -> Result<ArmProblem, Error> {
    let mut planner = Planner::new(model, Options::default())?;
    let instance = parse(model, task)?;
    let Solve::Plan(plan) = planner.candidate(situation, &instance, 1)? else {
        return Err(format!("no plan for {task}").into());
    };
    let mut stand = situation.scene.base_pose3("fetch")?;
    for step in &plan.steps {
        let Some(motion) = &step.motion else { continue };
        match motion.kind {
            MovedPart::Base => {
                if let Some(&[x, y, yaw]) = motion.path.last().map(Vec::as_slice) {
                    stand = atamp_geometry::pose3(x, y, 0.0, 0.0, 0.0, yaw);
                }
            }
            MovedPart::Arm if step.action.starts_with("pick") => {
                let (Some(start), Some(goal)) = (motion.path.first(), motion.path.get(1)) else { continue };
                let item = step.action.split_whitespace().nth(1).unwrap_or_default().to_string();
                let arm = situation.scene.robot("fetch")?.arm.as_ref().ok_or("fetch has no arm")?;
                return Ok(ArmProblem {
                    situation: situation.clone(),
                    base: stand * arm.mount,
                    item,
                    start: start.clone(),
                    goal: goal.clone(),
                });
            }
            MovedPart::Arm => {}
        }
    }
    Err(format!("the plan for {task} picks nothing").into())
}
