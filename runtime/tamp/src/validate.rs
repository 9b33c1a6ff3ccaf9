//! The independent check of a refined plan, run before any plan is printed: the symbolic replay
//! of its steps on the ground task (with the test facts it asserted), and the geometric replay:
//! every motion re-checked for collisions at a fine resolution from where the robot really is
//! (but for the bodies the step moves, which travel with it),
//! every sampled value re-certified, every body's pose free of every other body after each
//! step, every cost recomputed, and the final state compared.

use atamp_compiler::ground::GroundTask;
use atamp_compiler::ir::{ValueType, VariableType};
use atamp_motion::space::{angle_difference, stepped_edge_is_valid};
use atamp_motion::{Obstacles, Se2Space};
use atamp_search::SearchTask;
use atamp_stdlib::{Motion, MotionKind};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::action::{apply_continuous_effects, certified, operator_binding};
use crate::error::TampError;
use crate::interpret::{pose_value, Bound, Interpreter};
use crate::model::Model;
use crate::plan::TampPlan;
use crate::refine::{fact_text, Planner};
use crate::state::Situation;
use crate::task::parse;

/// How finely motions are re-checked: no robot point moves more than this between checks (m).
pub const FINE_RESOLUTION: f64 = 0.01;
/// How far recomputed numbers may drift from the plan's.
const TOLERANCE: f64 = 1e-6;

/// Checks `plan` on `ground` (its task's ground task) from its start state; the first problem
/// found, in words, if any.
pub fn validate(
    model: &Model,
    ground: &GroundTask,
    plan: &TampPlan,
    settings: &atamp_stdlib::Settings,
) -> Result<(), String> {
    check(model, ground, plan, settings).map_err(|e| match e {
        Check::Invalid(message) => message,
        Check::Error(error) => format!("the check itself failed: {error}"),
    })
}

/// Checks `plan`, which `planner` found, on the ground task the planner solved (its cached
/// grounding of the plan's task, so the replay sees the same facts and operators).
pub fn validate_solved(planner: &mut Planner<'_>, plan: &TampPlan) -> Result<(), String> {
    let model = planner.model();
    let instance = parse(model, &plan.task).map_err(|e| format!("its task does not parse: {e}"))?;
    let ground = planner.ground(&instance).map_err(|e| format!("its task does not ground: {e}"))?;
    validate(model, &ground, plan, &planner.options().settings)
}

enum Check {
    Invalid(String),
    Error(TampError),
}

impl From<TampError> for Check {
    fn from(error: TampError) -> Check {
        Check::Error(error)
    }
}

fn invalid<T>(message: String) -> Result<T, Check> {
    Err(Check::Invalid(message))
}

fn check(
    model: &Model,
    ground: &GroundTask,
    plan: &TampPlan,
    settings: &atamp_stdlib::Settings,
) -> Result<(), Check> {
    let interpreter = Interpreter::new(model);
    let search = SearchTask::new(ground);
    let mut symbolic = search.initial_state();
    let mut situation = Situation::new(model, plan.start.clone(), settings)?;
    // Certificates that ask obstruction questions ask them as refinement did.
    situation.scene.route_variant = plan.route_variant;
    // The builtins a plan is checked with (certificates, lengths) draw nothing; a fixed stream
    // keeps the check deterministic all the same.
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut total = 0.0;
    for (index, step) in plan.steps.iter().enumerate() {
        let at = |what: String| format!("step {} `{}`: {what}", index + 1, step.action);
        for (facts, value) in [(&step.retracted, false), (&step.asserted, true)] {
            for text in facts {
                let fact = (0..ground.facts.len() as u32)
                    .map(atamp_compiler::ground::FactId)
                    .find(|f| fact_text(model, ground, *f) == *text);
                match fact {
                    Some(fact) => symbolic.set(fact, value),
                    None => return invalid(at(format!("names `{text}`, which is no fact of the task"))),
                }
            }
        }
        search.derive(&mut symbolic);
        let Some(operator) = ground.operators.iter().find(|o| o.name == step.action) else {
            return invalid(at("no such ground action".into()));
        };
        if !search.applicable(operator, &symbolic) {
            return invalid(at("its precondition does not hold".into()));
        }
        let action = &model.domain.actions[operator.action as usize];
        let mut binding = operator_binding(action, operator);
        for (name, value) in &step.values {
            let Some(slot) = action.variables.iter().position(|v| v.name == *name) else {
                return invalid(at(format!("binds `?{name}`, which the action does not have")));
            };
            let type_ = match &action.variables[slot].type_ {
                VariableType::Value(type_) => type_.clone(),
                VariableType::Objects(_) => ValueType::Pose2,
            };
            binding[slot] = Bound::Value(pose_value(type_, value));
        }
        let before = situation.clone();
        let motion = match (&action.motion, &step.motion) {
            (Some(_), Some(record)) => {
                let Some(body) = model.object(&record.body) else {
                    return invalid(at(format!("moves `{}`, which is no object", record.body)));
                };
                let length = travel(&record.path);
                let value = Motion { kind: MotionKind::Base, path: record.path.clone(), length };
                let carried = carried_bodies(&interpreter, action, &binding, &situation, &value, body)?;
                check_motion(model, &situation, body, &record.path, &carried)
                    .map_err(|m| Check::Invalid(at(m)))?;
                if (length - record.length).abs() > TOLERANCE {
                    return invalid(at(format!(
                        "its motion is {length:.6} m long, the plan says {:.6}",
                        record.length
                    )));
                }
                if let Some(last) = record.path.last() {
                    situation.assign(model, model.pose, &[body], model.pose_on_floor(last))?;
                }
                Some(value)
            }
            (None, None) => None,
            (Some(_), None) => return invalid(at("the action has a motion and the step none".into())),
            (None, Some(_)) => return invalid(at("the step has a motion and the action none".into())),
        };
        if !certified(&interpreter, action, &binding, &situation, &mut rng)? {
            return invalid(at("a sampled value does not satisfy its sampler's `:certifies`".into()));
        }
        apply_continuous_effects(&interpreter, action, &binding, &mut situation, &mut rng, motion.as_ref())?;
        check_no_overlaps(&situation).map_err(|m| Check::Invalid(at(m)))?;
        let cost = match &action.cost {
            Some(cost) => interpreter.number(cost, &binding, &before, &mut rng, motion.as_ref())?,
            None => operator.cost,
        };
        if (cost - step.cost).abs() > TOLERANCE {
            return invalid(at(format!("costs {cost:.6}, the plan says {:.6}", step.cost)));
        }
        total += cost;
        symbolic = search.apply(operator, &symbolic);
    }
    if !search.is_goal(&symbolic) {
        return invalid("the goal does not hold after the last step".into());
    }
    if (total - plan.cost).abs() > TOLERANCE {
        return invalid(format!("the steps cost {total:.6}, the plan says {:.6}", plan.cost));
    }
    if !same_state(&situation.state, &plan.end) {
        return invalid("the final continuous state differs from the plan's".into());
    }
    Ok(())
}

/// The bodies other than `robot` whose pose the step's effects change: the bodies the motion
/// carries along, which its path may sweep where they stood (a robot pushing a block).
fn carried_bodies(
    interpreter: &Interpreter<'_>,
    action: &atamp_compiler::ir::Action,
    binding: &[Bound],
    situation: &Situation,
    motion: &Motion,
    robot: atamp_compiler::ir::ObjectId,
) -> Result<Vec<atamp_geometry::BodyId>, TampError> {
    let mut after = situation.clone();
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    apply_continuous_effects(interpreter, action, binding, &mut after, &mut rng, Some(motion))?;
    let model = interpreter.model;
    Ok(after
        .state
        .values
        .iter()
        .filter(|((function, objects), value)| {
            *function == model.pose
                && objects.first() != Some(&robot)
                && situation.state.values.get(&(*function, objects.clone())) != Some(*value)
        })
        .filter_map(|((_, objects), _)| objects.first().and_then(|o| situation.body(*o)))
        .collect())
}

/// The motion starts where `body` is and sweeps no other body but the `carried` ones at the
/// fine resolution.
fn check_motion(
    model: &Model,
    situation: &Situation,
    body: atamp_compiler::ir::ObjectId,
    path: &[Vec<f64>],
    carried: &[atamp_geometry::BodyId],
) -> Result<(), String> {
    let Some(id) = situation.body(body) else { return Err(format!("`{}` is not a body", model.name(body))) };
    let shape = situation.scene.planar.body(id).map_err(|e| e.to_string())?.shape.clone();
    let Some(here) = situation.state.get(model.pose, &[body]) else {
        return Err(format!("`{}` has no pose", model.name(body)));
    };
    let Some(first) = path.first() else { return Err("its motion has no configurations".into()) };
    let moved = (first[0] - here[0]).hypot(first[1] - here[1]);
    if moved > TOLERANCE || angle_difference(here[2], first[2]).abs() > TOLERANCE {
        return Err(format!("its motion starts {moved:.6} m from where `{}` is", model.name(body)));
    }
    let (min, max) = model.workspace;
    let space = Se2Space::new(
        &situation.scene.planar,
        &shape,
        min,
        max,
        FINE_RESOLUTION,
        carried.iter().fold(Obstacles::all().ignoring(id), |obstacles, c| obstacles.ignoring(*c)),
    )
    .map_err(|e| e.to_string())?;
    for (k, pair) in path.windows(2).enumerate() {
        let free = stepped_edge_is_valid(&space, &pair[0], &pair[1]).map_err(|e| e.to_string())?;
        if !free {
            return Err(format!("its motion collides between configurations {} and {}", k + 1, k + 2));
        }
    }
    Ok(())
}

/// No body that moves (the robot, movable bodies) overlaps another body, walls included.
fn check_no_overlaps(situation: &Situation) -> Result<(), String> {
    let world = &situation.scene.planar;
    let robots: Vec<&str> = situation.scene.robots.iter().map(|r| r.name.as_str()).collect();
    for (id, body) in world.bodies().filter(|(_, b)| b.is_movable() || robots.contains(&b.name.as_str())) {
        let hits =
            world.collisions(&body.probe, &body.pose, |other, _| other != id).map_err(|e| e.to_string())?;
        if let Some(other) = hits.first() {
            let other = world.body(*other).map_err(|e| e.to_string())?;
            return Err(format!("`{}` overlaps `{}` after it", body.name, other.name));
        }
    }
    Ok(())
}

/// The same variables with the same values, to rounding (a yaw read back from a rotation may
/// differ in its last bit).
fn same_state(a: &crate::state::ContinuousState, b: &crate::state::ContinuousState) -> bool {
    a.values.len() == b.values.len()
        && a.values.iter().zip(&b.values).all(|((ka, va), (kb, vb))| {
            ka == kb && va.len() == vb.len() && va.iter().zip(vb).all(|(x, y)| (x - y).abs() <= 1e-9)
        })
}

/// The distance a base path drives.
fn travel(path: &[Vec<f64>]) -> f64 {
    path.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum()
}
