//! The independent check of a refined plan, run before any plan is printed: the symbolic replay
//! of its steps on the ground task (with the test facts it asserted), and the geometric replay:
//! every motion re-checked for collisions at a fine resolution from where the robot really is
//! (but for the bodies the step moves, which travel with it),
//! every sampled value re-certified, every body's pose free of every other body after each
//! step, every cost recomputed, and the final state compared. An item an arm carries is checked
//! in the gripper where it is held, and taken where it stands and set down where it ends up.

use atamp_compiler::ground::GroundTask;
use atamp_compiler::ir::{Expression, ObjectId, ValueType, VariableType};
use atamp_motion::space::{angle_difference, stepped_edge_is_valid, ConfigurationSpace};
use atamp_motion::{JointSpace, Obstacles, Se2Space};
use atamp_search::SearchTask;
use atamp_stdlib::{Motion, MotionKind, Value};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::action::{apply_continuous_effects, certified, operator_binding};
use crate::error::TampError;
use crate::interpret::{pose_value, Bound, Interpreter};
use crate::model::Model;
use crate::observe::observed_initial_state;
use crate::plan::{MotionRecord, MovedPart, TampPlan};
use crate::refine::{fact_text, Planner};
use crate::state::Situation;
use crate::task::parse;

/// How finely motions are re-checked: no robot point moves more than this between checks (m).
pub const FINE_RESOLUTION: f64 = 0.01;
/// How far recomputed numbers may drift from the plan's.
const TOLERANCE: f64 = 1e-6;
/// How far a carried item may stand from where the gripper holds it when it is taken or set down
/// (m, and rad): inverse kinematics reaches its targets within a tenth of a millimetre.
const GRIP_TOLERANCE: f64 = 1e-3;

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
    if !plan.deferred.is_empty() {
        return invalid(format!("{} of its arm motions are not planned yet", plan.deferred.len()));
    }
    let interpreter = Interpreter::new(model);
    let search = SearchTask::new(ground);
    let mut situation = Situation::new(model, plan.start.clone(), settings)?;
    let mut symbolic = observed_initial_state(model, ground, &search, &situation)?;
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
            (Some(expression), Some(record)) => {
                let Some(body) = model.object(&record.body) else {
                    return invalid(at(format!("moves `{}`, which is no object", record.body)));
                };
                let value = match record.kind {
                    MovedPart::Base => {
                        let length = travel(&record.path);
                        let value = Motion {
                            kind: MotionKind::Base,
                            path: record.path.clone(),
                            length,
                            pending: None,
                            carried: None,
                        };
                        let carried =
                            carried_bodies(&interpreter, action, &binding, &situation, &value, body)?;
                        check_motion(model, &situation, body, &record.path, &carried)
                            .map_err(|m| Check::Invalid(at(m)))?;
                        value
                    }
                    MovedPart::Arm => {
                        let touched = motion_objects(&interpreter, expression, &binding, &situation, body)?;
                        let length = check_arm_motion(&situation, record, &touched)
                            .map_err(|m| Check::Invalid(at(m)))?;
                        let carried = record.carried.as_ref().map(|c| Box::new(c.carried()));
                        let motion = Motion {
                            kind: MotionKind::Arm,
                            path: record.path.clone(),
                            length,
                            pending: None,
                            carried,
                        };
                        // What it picked up, the base carries on.
                        situation.after_arm_motion(&record.body, &motion);
                        motion
                    }
                };
                if (value.length - record.length).abs() > TOLERANCE {
                    return invalid(at(format!(
                        "its motion is {:.6} long, the plan says {:.6}",
                        value.length, record.length
                    )));
                }
                if let (Some(last), MovedPart::Base) = (record.path.last(), record.kind) {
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
        if let Some(record) = &step.motion {
            check_set_down(&situation, record).map_err(|m| Check::Invalid(at(m)))?;
        }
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
    // A robot's base drives with its arm folded and what it holds: its footprint covers both.
    let shape = if situation.scene.robot(model.name(body)).is_ok() {
        situation.scene.base_shape(model.name(body)).map_err(|e| e.to_string())?
    } else {
        situation.scene.planar.body(id).map_err(|e| e.to_string())?.shape.clone()
    };
    let Some(here) = situation.state.get(model.pose, &[body]).map(|pose| model.floor_of(pose)) else {
        return Err(format!("`{}` has no pose", model.name(body)));
    };
    let Some(first) = path.first() else { return Err("its motion has no configurations".into()) };
    let moved = (first[0] - here[0]).hypot(first[1] - here[1]);
    let turned = angle_difference(here[2], first[2]).abs();
    if moved > TOLERANCE || turned > TOLERANCE {
        return Err(format!(
            "its motion starts {moved:.6} m and {turned:.6} rad from where `{}` is",
            model.name(body)
        ));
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

/// The bodies of the objects a motion's call names other than the robot (the item an arm
/// reaches for): the motion may touch them, as the builtin that planned it allowed.
fn motion_objects(
    interpreter: &Interpreter<'_>,
    expression: &Expression,
    binding: &[Bound],
    situation: &Situation,
    robot: ObjectId,
) -> Result<Vec<atamp_geometry::BodyId>, TampError> {
    let Expression::Call(_, arguments) = expression else { return Ok(Vec::new()) };
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut bodies = Vec::new();
    // Keyword options (`:holding ?i`) are not what the motion reaches for.
    let reached =
        arguments.iter().filter(|a| !matches!(a, Expression::Call(name, _) if name.starts_with("option:")));
    for argument in reached {
        if let Value::Object(name) = interpreter.evaluate(argument, binding, situation, &mut rng, None)? {
            let object = interpreter.model.object(&name);
            if let Some(body) = object.filter(|o| *o != robot).and_then(|o| situation.solid(o)) {
                bodies.push(body);
            }
        }
    }
    Ok(bodies)
}

/// The arm motion starts at the arm's configuration and touches neither the world (but the
/// `touched` bodies) nor the robot itself, checked at the fine resolution; where it carries an
/// item, the item too, from where the gripper takes hold of it (where it stands) to where it
/// lets go. Its length in joint space.
fn check_arm_motion(
    situation: &Situation,
    record: &MotionRecord,
    touched: &[atamp_geometry::BodyId],
) -> Result<f64, String> {
    let (robot, path) = (record.body.as_str(), record.path.as_slice());
    let scene = &situation.scene;
    let arm = scene.robot(robot).map_err(|e| e.to_string())?.arm.as_ref();
    let Some(arm) = arm else { return Err(format!("`{robot}` has no arm to move")) };
    let Some(first) = path.first() else { return Err("its motion has no configurations".into()) };
    let away =
        first.len() != arm.conf.len() || first.iter().zip(&arm.conf).any(|(a, b)| (a - b).abs() > TOLERANCE);
    if away {
        return Err(format!(
            "its arm motion starts at {first:?}, not at the arm's configuration {:?}",
            arm.conf
        ));
    }
    let base = scene.base_pose3(robot).map_err(|e| e.to_string())? * arm.mount;
    let mut obstacles = touched.iter().fold(Obstacles::all(), |o, body| o.ignoring(*body));
    let mut holding = None;
    if let Some(carried) = &record.carried {
        if carried.from > carried.to || carried.to >= path.len() {
            return Err(format!(
                "it carries `{}` from configuration {} to {}, of {}",
                carried.item,
                carried.from + 1,
                carried.to + 1,
                path.len()
            ));
        }
        let item = scene
            .spatial
            .find(&carried.item)
            .ok_or_else(|| format!("it carries `{}`, which is no solid", carried.item))?;
        // Taken where it stands: a motion that picks an item up closes the gripper on it.
        if carried.from > 0 {
            let stands = scene.spatial.body(item).map_err(|e| e.to_string())?.pose;
            let held = carried.held_pose(arm, &base, &path[carried.from]).map_err(|e| e.to_string())?;
            apart(&held, &stands)
                .map_err(|gap| format!("it takes hold of `{}` {gap} from where it stands", carried.item))?;
        }
        // The item the gripper handles is the motion's to touch: it holds it, or reaches it.
        obstacles = obstacles.ignoring(item);
        let shape = scene.solid(&carried.item).map_err(|_| format!("`{}` has no shape", carried.item))?;
        let space =
            JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, FINE_RESOLUTION, obstacles.clone())
                .and_then(JointSpace::with_self_collision)
                .and_then(|space| space.holding(&carried.item, shape, carried.grip()))
                .map_err(|e| e.to_string())?;
        holding = Some((space, carried.from, carried.to));
    }
    let space = JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, FINE_RESOLUTION, obstacles)
        .and_then(JointSpace::with_self_collision)
        .map_err(|e| e.to_string())?;
    let mut length = 0.0;
    for (k, pair) in path.windows(2).enumerate() {
        let space = match &holding {
            Some((holding, from, to)) if *from <= k && k < *to => holding,
            _ => &space,
        };
        if !stepped_edge_is_valid(space, &pair[0], &pair[1]).map_err(|e| e.to_string())? {
            let steps = space.edge_steps(&pair[0], &pair[1]).max(1);
            let what = (1..=steps)
                .map(|i| space.interpolate(&pair[0], &pair[1], i as f64 / steps as f64))
                .find_map(|q| space.contact(&q).ok().flatten())
                .unwrap_or_else(|| "something".to_string());
            return Err(format!(
                "its arm motion touches {what} between configurations {} and {}",
                k + 1,
                k + 2
            ));
        }
        length += space.distance(&pair[0], &pair[1]);
    }
    Ok(length)
}

/// Whether two poses agree to [`GRIP_TOLERANCE`]; how far apart they are, in words, if not.
fn apart(a: &atamp_geometry::Pose3, b: &atamp_geometry::Pose3) -> Result<(), String> {
    let distance = (a.translation.vector - b.translation.vector).norm();
    let angle = a.rotation.angle_to(&b.rotation);
    if distance > GRIP_TOLERANCE || angle > GRIP_TOLERANCE {
        return Err(format!("{distance:.4} m and {angle:.4} rad"));
    }
    Ok(())
}

/// Set down where it ends up: an arm motion that lets go of its item before its last
/// configuration leaves it where the step's effects put it.
fn check_set_down(situation: &Situation, record: &MotionRecord) -> Result<(), String> {
    let Some(carried) = record.carried.as_ref().filter(|c| c.from == 0 && c.to + 1 < record.path.len())
    else {
        return Ok(());
    };
    let scene = &situation.scene;
    let Some(arm) = scene.robot(&record.body).ok().and_then(|r| r.arm.as_ref()) else {
        return Err(format!("`{}` has no arm to carry `{}`", record.body, carried.item));
    };
    let base = scene.base_pose3(&record.body).map_err(|e| e.to_string())? * arm.mount;
    let item = scene
        .spatial
        .find(&carried.item)
        .ok_or_else(|| format!("it carries `{}`, which is no solid", carried.item))?;
    let stands = scene.spatial.body(item).map_err(|e| e.to_string())?.pose;
    let held = carried.held_pose(arm, &base, &record.path[carried.to]).map_err(|e| e.to_string())?;
    apart(&held, &stands)
        .map_err(|gap| format!("it lets go of `{}` {gap} from where the step sets it down", carried.item))
}

/// No body that moves (the robot, movable bodies) overlaps another body, walls included, on the
/// floor or in space.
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
    // In space: no movable solid (an item set down) overlaps another solid.
    let space = &situation.scene.spatial;
    for (id, body) in space.bodies().filter(|(_, b)| b.is_movable()) {
        let hits =
            space.collisions(&body.probe, &body.pose, |other, _| other != id).map_err(|e| e.to_string())?;
        if let Some(other) = hits.first() {
            let other = space.body(*other).map_err(|e| e.to_string())?;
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
