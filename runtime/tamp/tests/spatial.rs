//! The 3-D runtime on the shipped cabinet domain and its fixed scene: bodies placed by `pose3`
//! are solids in space (fixed furniture also covers its footprint on the floor), Fetch is built
//! from its URDF with the arm from its base to the gripper, the domain's `(:test …)` of grasp
//! obstruction is decided by the arm's approach, candidates leave their arm paths to be planned
//! for the plan a decision keeps, a pick out of reach of the drawn stand steps back to draw
//! another, preparation sets items down where the generator could have, and planar domains keep
//! their planar model.

mod support;

use std::path::Path;

use atamp_compiler::ir::{Argument, Expression};
use atamp_geometry::{pose2, pose3, Dimension, Mobility, Planar, Probe, Shape2};
use atamp_motion::space::ConfigurationSpace;
use atamp_motion::{JointSpace, Obstacles};
use atamp_search::SearchTask;
use atamp_stdlib::{Region, Value};
use atamp_tamp::decide::best_of;
use atamp_tamp::facts::Atom;
use atamp_tamp::featurise::{featurise, find, signature};
use atamp_tamp::generate::generate;
use atamp_tamp::interpret::{Bound, Interpreter};
use atamp_tamp::load::compile_text;
use atamp_tamp::observe::observed_initial_state;
use atamp_tamp::plan::{MotionRecord, MovedPart, Step, TampPlan};
use atamp_tamp::prepare::{prepare, AnnealOptions};
use atamp_tamp::task::{ground_instance, parse};
use atamp_tamp::validate::validate;
use atamp_tamp::{ContinuousState, Model, NoPlanReason, Options, Planner, Situation, Solve};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use support::Result;

/// The repository's file at `path`, and its absolute path: the compiler locates the robot's
/// URDF from the folder of the file that declares it.
fn repository(path: &str) -> Result<(String, String)> {
    let full = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(path);
    Ok((full.display().to_string(), std::fs::read_to_string(&full)?))
}

/// The program's scenes: the domain's generator first, then the scene file's.
const GENERATOR: usize = 0;
/// The scene of the file given beside the domain.
const GIVEN: usize = 1;

/// The cabinet domain with `scene` (text), read for the scene's index `index`.
fn cabinet_model(scene: &str, index: usize) -> Result<Model> {
    let (domain_path, domain) = repository("domains/cabinet/cabinet.atamp")?;
    let scene_path = domain_path.replace("cabinet.atamp", "scene.atamp");
    let program = compile_text(&[(&domain_path, &domain), (&scene_path, scene)])?;
    Ok(Model::new(&program, index)?)
}

/// The error reading the fixed scene gives once `written` in the cabinet domain is replaced
/// by `instead` (which the domain must hold).
fn model_error(written: &str, instead: &str) -> Result<atamp_tamp::TampError> {
    let (domain_path, domain) = repository("domains/cabinet/cabinet.atamp")?;
    let (_, scene) = repository("domains/cabinet/front-and-back.atamp")?;
    if !domain.contains(written) {
        return Err(format!("the cabinet no longer holds `{written}` as this test expects").into());
    }
    let edited = domain.replace(written, instead);
    let program =
        compile_text(&[(&domain_path, &edited), (&domain_path.replace("cabinet.atamp", "s.atamp"), &scene)])?;
    Model::new(&program, GIVEN).err().ok_or_else(|| format!("`{instead}` was taken").into())
}

fn front_and_back() -> Result<(Model, Situation)> {
    let (_, scene) = repository("domains/cabinet/front-and-back.atamp")?;
    let model = cabinet_model(&scene, GIVEN)?;
    let state = ContinuousState::from_scene(&model.scene, &model.domain);
    let situation = Situation::new(&model, state, &Options::default().settings)?;
    Ok((model, situation))
}

#[test]
fn a_pose3_domain_builds_solids_in_space_and_footprints_on_the_floor() -> Result {
    let (model, situation) = front_and_back()?;
    assert!(model.spatial);
    let space = &situation.scene.spatial;
    let names: Vec<&str> = space.bodies().map(|(_, b)| b.name.as_str()).collect();
    // The floor and the walls stand in space too, so that no arm reaches through them.
    let fixed = ["floor", "wall-south", "wall-north", "wall-west", "wall-east", "cabinet", "table"];
    assert_eq!(names, [&fixed[..], &["mug1", "mug2", "bottle1", "bowl1"]].concat());
    let mug = space.body(space.find("mug1").ok_or("no mug1")?)?;
    assert_eq!((mug.class.as_str(), mug.mobility), ("mug", Mobility::Movable));
    assert_eq!(space.body(space.find("cabinet").ok_or("no cabinet")?)?.mobility, Mobility::Fixed);
    // On the floor: the walls, Fetch's base and the furniture's footprints; items stand on
    // the furniture and leave none.
    let floor: Vec<&str> = situation.scene.planar.bodies().map(|(_, b)| b.name.as_str()).collect();
    assert_eq!(floor, ["wall-south", "wall-north", "wall-west", "wall-east", "cabinet", "table", "fetch"]);
    // The base's footprint is the URDF base link's cylinder (radius 0.28) seen from above: a
    // point 0.27 m from its centre is on it, one 0.29 m away is not.
    let floor_world = &situation.scene.planar;
    let fetch = floor_world.find("fetch").ok_or("no fetch on the floor")?;
    let point = Probe::<Planar>::new(&Shape2::Disk { radius: 1e-3 })?;
    let on_base =
        |r: f64| floor_world.is_free(&point, &pose2(0.0, r, 0.0), |id, _| id == fetch).map(|free| !free);
    assert!(on_base(0.27)? && !on_base(0.29)?);
    assert!(situation.overlaps()?.is_empty(), "{:?}", situation.overlaps()?);
    Ok(())
}

#[test]
fn fetch_is_built_from_its_urdf_with_the_torso_in_the_arm() -> Result {
    let (model, situation) = front_and_back()?;
    let fetch = model.object("fetch").ok_or("no fetch")?;
    assert_eq!(model.robots, [fetch]);
    assert_eq!(model.type_name(model.scene.objects[fetch.0 as usize].type_), "robot");
    let arm = situation.scene.robot("fetch")?.arm.as_ref().ok_or("Fetch has no arm")?;
    let joints = arm.chain.joint_names(&arm.model);
    assert_eq!(joints.first(), Some(&"torso_lift_joint"));
    assert_eq!(joints.len(), 8, "{joints:?}");
    // The arm rests in the domain's carry configuration, folded up over the base.
    assert_eq!(arm.conf, [0.1, 0.0, -1.2, 0.0, -1.49, 0.0, -0.85, 0.0]);
    Ok(())
}

/// Whether the domain's `(obstructs OBSTACLE ITEM cabinet)` holds in `situation`.
fn obstructs(model: &Model, situation: &Situation, obstacle: &str, item: &str) -> Result<bool> {
    obstructs_in(model, situation, obstacle, item, "cabinet")
}

/// Whether the domain's `(obstructs OBSTACLE ITEM CONTAINER)` holds in `situation`.
fn obstructs_in(
    model: &Model,
    situation: &Situation,
    obstacle: &str,
    item: &str,
    container: &str,
) -> Result<bool> {
    let test = model.domain.tests.first().ok_or("the cabinet declares no test")?;
    let binding = [
        Bound::Object(model.object(obstacle).ok_or("no obstacle")?),
        Bound::Object(model.object(item).ok_or("no item")?),
        Bound::Object(model.object(container).ok_or("no container")?),
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    Ok(Interpreter::new(model).truth(&test.body, &binding, situation, &mut rng)?)
}

#[test]
fn the_item_behind_another_is_obstructed_by_it_alone() -> Result {
    let (model, mut situation) = front_and_back()?;
    // Before the cabinet, as a pick there asks it.
    let fetch = model.object("fetch").ok_or("no fetch")?;
    situation.assign(&model, model.pose, &[fetch], vec![0.56, 0.0, 0.0, 0.0, 0.0, 0.0])?;
    assert!(obstructs(&model, &situation, "bowl1", "mug1")?, "the bowl stands in front of the mug");
    assert!(!obstructs(&model, &situation, "mug1", "bowl1")?, "nothing stands in front of the bowl");
    assert!(!obstructs(&model, &situation, "bottle1", "mug1")?, "the bottle is on another shelf");
    // Through the opening, what stands in front of an item blocks it wherever Fetch is: at its
    // start, out of reach of the shelves, and before the table.
    for (x, yaw) in [(0.0, 0.0), (-0.46, std::f64::consts::PI)] {
        let mut away = situation.clone();
        away.assign(&model, model.pose, &[fetch], vec![x, 0.0, 0.0, 0.0, 0.0, yaw])?;
        assert!(obstructs(&model, &away, "bowl1", "mug1")?, "Fetch at x = {x}");
        assert!(!obstructs(&model, &away, "mug1", "bowl1")?, "Fetch at x = {x}");
    }
    // An item is reached through the opening of what holds it: the mug on the table is in the
    // way of nothing in the cabinet, nor is anything in the cabinet reached through the table.
    assert!(!obstructs_in(&model, &situation, "mug2", "mug1", "cabinet")?);
    assert!(!obstructs_in(&model, &situation, "bowl1", "mug1", "table")?);
    // Beside the corridor, the bowl is in the mug's way no more.
    let mut beside = situation.clone();
    let bowl = model.object("bowl1").ok_or("no bowl")?;
    beside.assign(&model, model.pose, &[bowl], vec![1.15, 0.2, 0.466, 0.0, 0.0, 0.0])?;
    assert!(!obstructs(&model, &beside, "bowl1", "mug1")?, "the bowl stands beside the mug's corridor");
    // Once the bowl is on the table, nothing is in the mug's way.
    let mut moved = situation.clone();
    let bowl = model.object("bowl1").ok_or("no bowl")?;
    moved.assign(&model, model.pose, &[bowl], vec![-1.1, -0.3, 0.786, 0.0, 0.0, 0.0])?;
    assert!(!obstructs(&model, &moved, "bowl1", "mug1")?);
    Ok(())
}

/// The upper shelf after a load: bottle1 stands in front of bottle3, and bottle2 and bottle3
/// stand near the side walls, where Fetch reaches them from some of the poses before the
/// cabinet that `stand-at` draws and not from others.
const OUT_OF_REACH: &str = "(define (scene cabinet-out-of-reach)
  (:domain cabinet)
  (:objects mug1 mug2 mug3 - mug bottle1 bottle2 bottle3 - bottle bowl1 bowl2 bowl3 - bowl)
  (:init
    (= (pose fetch) (pose3 0 0 0 0 0 0))
    (= (pose cabinet) (pose3 1.235 0 0 0 0 0))
    (= (pose table) (pose3 -1.1 0 0 0 0 3.141592653589793))
    (= (pose mug1) (pose3 1.332 0.18 0.791 0 0 0))
    (= (pose mug2) (pose3 -0.98 0.224 0.791 0 0 0))
    (= (pose mug3) (pose3 -1.002 -0.105 0.791 0 0 0))
    (= (pose bottle1) (pose3 1.059 -0.17 0.851 0 0 0))
    (= (pose bottle2) (pose3 1.164 0.2 0.851 0 0 0))
    (= (pose bottle3) (pose3 1.137 -0.2 0.851 0 0 0))
    (= (pose bowl1) (pose3 1.194 -0.06 0.786 0 0 0))
    (= (pose bowl2) (pose3 1.22 0.08 0.786 0 0 0))
    (= (pose bowl3) (pose3 1.36 -0.08 0.786 0 0 0))
    (hand-empty)))";

#[test]
fn a_pick_out_of_reach_of_the_drawn_stand_steps_back_and_draws_another() -> Result {
    let model = cabinet_model(OUT_OF_REACH, GIVEN)?;
    let state = ContinuousState::from_scene(&model.scene, &model.domain);
    let situation = Situation::new(&model, state, &Options::default().settings)?;
    let task = parse(&model, "(unload (bottle))")?;
    // A pick that fails from where the robot stands, no test saying why, refines the skeleton
    // again from the start by default: that forgets the obstruction found on the way, so the
    // next skeleton tries bottle3 first again, and many solves run out of skeletons. Stepping
    // back to before the drive draws another stand and keeps what was found (12 and 19 of these
    // 20 candidates found a plan when this test was written).
    let solved = |options: Options| -> Result<Vec<u64>> {
        let mut planner = Planner::new(&model, options)?;
        let mut solved = Vec::new();
        for seed in 0..20 {
            match planner.candidate(&situation, &task, seed)? {
                Solve::Plan(_) => solved.push(seed),
                Solve::NoPlan(report) => {
                    assert_eq!(report.reason, NoPlanReason::SkeletonLimit(12), "seed {seed}")
                }
            }
        }
        Ok(solved)
    };
    let from_the_start = solved(Options::default())?;
    assert_eq!(Options::default().step_backs, 0, "stepping back is off by default");
    let stepping_back = solved(Options { step_backs: 4, ..Options::default() })?;
    assert!(from_the_start.len() <= 14, "{from_the_start:?}");
    assert!(
        stepping_back.len() >= 17 && stepping_back.len() >= from_the_start.len() + 4,
        "{stepping_back:?}"
    );
    // The plans, their arm paths planned, are valid and move the bottle in front first.
    let mut planner = Planner::new(&model, Options { step_backs: 4, ..Options::default() })?;
    let ground = planner.ground(&task)?;
    for &seed in &stepping_back[..2] {
        let Solve::Plan(plan) = planner.solve(&situation, &task, seed)? else {
            return Err(format!("seed {seed}: no plan").into());
        };
        validate(&model, &ground, &plan, &Options::default().settings)?;
        let found: Vec<&String> = plan.steps.iter().flat_map(|s| &s.asserted).collect();
        assert!(found.iter().any(|f| *f == "(obstructs bottle1 bottle3 cabinet)"), "seed {seed}: {found:?}");
        let picked: Vec<&str> =
            plan.steps.iter().filter(|s| s.action.starts_with("pick")).map(|s| s.action.as_str()).collect();
        let at = |item: &str| picked.iter().position(|a| a.starts_with(&format!("pick {item} ")));
        assert_eq!(picked.len(), 3, "seed {seed}: {picked:?}");
        assert!(at("bottle1") < at("bottle3"), "seed {seed}: {picked:?}");
    }
    Ok(())
}

#[test]
fn spatial_regions_are_boxes_and_their_draws_are_poses_in_them() -> Result {
    let (model, situation) = front_and_back()?;
    let Some(Region::Spatial(inside)) = model.regions.get("(inside cabinet)") else {
        return Err(format!("{:?}", model.regions.get("(inside cabinet)")).into());
    };
    assert!(matches!(model.regions.get("floor"), Some(Region::Planar(_))));
    let cabinet = model.object("cabinet").ok_or("no cabinet")?;
    let call = Expression::Call(
        "std/uniform-pose".into(),
        vec![Expression::Call("region:inside".into(), vec![Expression::Argument(Argument::Object(cabinet))])],
    );
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..20 {
        let Value::Pose3(pose) = Interpreter::new(&model).evaluate(&call, &[], &situation, &mut rng, None)?
        else {
            return Err("a draw from a box is a pose3".into());
        };
        assert!(inside.contains_point(&pose.translation.vector.into()));
    }
    Ok(())
}

/// Checks that every item of `situation` rests upright on a shelf of the cabinet or on the table,
/// inside what holds it and clear of every other body; how many are in the cabinet and how many
/// on the table.
fn resting_clear(situation: &Situation, label: &str) -> Result<(usize, usize)> {
    // The cabinet's shelves and the table top, and the half heights of mugs, bottles and bowls.
    let surfaces = [0.42, 0.74];
    let half_height = |class: &str| match class {
        "mug" => 0.05,
        "bottle" => 0.11,
        _ => 0.045,
    };
    assert!(situation.overlaps()?.is_empty(), "{label}: {:?}", situation.overlaps()?);
    let items: Vec<_> = situation.scene.spatial.bodies().filter(|(_, b)| b.is_movable()).collect();
    assert_eq!(items.len(), 9);
    let (mut in_cabinet, mut on_table) = (0, 0);
    for (_, item) in items {
        let at = item.pose.translation.vector;
        let resting = surfaces.iter().any(|z| (at.z - (z + half_height(&item.class) + 0.001)).abs() < 1e-9);
        assert!(resting, "{label}: {} floats at {at:?}", item.name);
        let (roll, pitch, _) = item.pose.rotation.euler_angles();
        assert!(roll.abs() < 1e-12 && pitch.abs() < 1e-12, "{} is not upright", item.name);
        if at.x > 0.0 {
            in_cabinet += 1;
            assert!((1.0..=1.45).contains(&at.x) && at.y.abs() <= 0.4, "{}: {at:?}", item.name);
        } else {
            on_table += 1;
            // Within the table's reachable middle, where the domain lets items stand.
            assert!((-1.34..=-0.92).contains(&at.x) && at.y.abs() <= 0.6, "{}: {at:?}", item.name);
        }
    }
    Ok((in_cabinet, on_table))
}

#[test]
fn the_scene_generator_sets_items_on_the_shelves_and_the_table_clear_of_everything() -> Result {
    let (_, scene) = repository("domains/cabinet/front-and-back.atamp")?;
    let model = cabinet_model(&scene, GENERATOR)?;
    assert_eq!(model.scene.name, "cabinet-random");
    let (mut in_cabinet, mut on_table) = (0, 0);
    for seed in 0..4 {
        let situation = generate(&model, seed, &Options::default().settings)?;
        let (cabinet, table) = resting_clear(&situation, &format!("seed {seed}"))?;
        (in_cabinet, on_table) = (in_cabinet + cabinet, on_table + table);
    }
    // The table's top has less floor than the two shelves: a third of the items or so land there.
    assert!(in_cabinet > 12 && on_table > 6, "{in_cabinet} in the cabinet, {on_table} on the table");
    Ok(())
}

#[test]
fn preparation_sets_items_down_where_the_generator_could_have() -> Result {
    let (_, scene) = repository("domains/cabinet/front-and-back.atamp")?;
    let model = cabinet_model(&scene, GENERATOR)?;
    let start = generate(&model, 5, &Options::default().settings)?;
    // A stand-in estimate, of the state alone: how far the items stand from the table, summed.
    // Annealing lowers it by moving items to the table, each move a fresh draw of the generator.
    let mut estimate = |situation: &Situation| -> std::result::Result<f64, atamp_tamp::TampError> {
        Ok(situation
            .scene
            .spatial
            .bodies()
            .filter(|(_, b)| b.is_movable())
            .map(|(_, b)| b.pose.translation.x + 2.0)
            .sum())
    };
    let options = AnnealOptions { iterations: 40, ..AnnealOptions::default() };
    let prepared = prepare(&model, &start, &options, 9, &mut estimate)?;
    assert!(prepared.value < prepared.start_value, "{} from {}", prepared.value, prepared.start_value);
    assert!(prepared.accepted > 0);
    let situation = Situation::new(&model, prepared.state, &Options::default().settings)?;
    let (_, on_table) = resting_clear(&situation, "prepared")?;
    let (_, at_start) = resting_clear(&start, "start")?;
    assert!(on_table > at_start, "{on_table} items on the table, {at_start} at the start");
    Ok(())
}

#[test]
fn candidates_leave_arm_paths_to_the_kept_plan_which_has_them_planned() -> Result {
    let (model, situation) = front_and_back()?;
    let settings = Options::default().settings;
    let mut planner = Planner::new(&model, Options::default())?;
    let task = parse(&model, "(unload (bottle))")?;
    let ground = planner.ground(&task)?;
    let Solve::Plan(candidate) = planner.candidate(&situation, &task, 3)? else {
        return Err("no candidate plan".into());
    };
    // The pick and the place checked their grasps and left their paths: each motion holds its
    // waypoints alone: the carry configuration, then a pick's pre-grasp, grasp, lift and
    // retreat, a place's approach from behind and above the spot, the spot's height and the
    // spot itself.
    assert_eq!(candidate.deferred.len(), 2, "{:?}", candidate.steps);
    for deferred in &candidate.deferred {
        let step = &candidate.steps[deferred.step];
        let motion = step.motion.as_ref().ok_or("no motion")?;
        let waypoints = if step.action.starts_with("pick") { 5 } else { 4 };
        assert_eq!((motion.kind, motion.path.len()), (MovedPart::Arm, waypoints), "{}", step.action);
    }
    let refused = validate(&model, &ground, &candidate, &settings).err().ok_or("an unplanned plan passed")?;
    assert!(refused.contains("not planned yet"), "{refused}");
    // The decision plans the paths of the plan it keeps, which then passes the 3-D check: every
    // arm motion goes there and back from the carry configuration.
    let decision = best_of(&mut planner, &situation, &task, 3, 3)?;
    let best = decision.best.ok_or("no plan kept")?;
    assert!(best.deferred.is_empty());
    validate(&model, &ground, &best, &settings)?;
    // The pick comes back holding the bottle, from its grasp on; the place holds it until it
    // lets go, at its grasp.
    for step in best.steps.iter().filter(|s| s.motion.as_ref().is_some_and(|m| m.kind == MovedPart::Arm)) {
        let motion = step.motion.as_ref().ok_or("no motion")?;
        let path = &motion.path;
        assert!(path.len() > 3 && path.first() == path.last(), "{}: {path:?}", step.action);
        let carried = motion.carried.as_ref().ok_or("an arm motion carries nothing")?;
        assert_eq!(carried.item, "bottle1");
        if step.action.starts_with("pick") {
            assert!(carried.from > 0 && carried.to == path.len() - 1, "{carried:?}");
        } else {
            assert!(carried.from == 0 && carried.to > 0 && carried.to < path.len() - 1, "{carried:?}");
        }
    }
    // The carried bottle is checked where the gripper holds it: taken where it stands, set down
    // where the place puts it, and kept off the table on the way.
    let refusal = |at: &str, change: &dyn Fn(&mut Vec<f64>)| -> Result<String> {
        let mut tampered = best.clone();
        let step = tampered.steps.iter_mut().find(|s| s.action.starts_with(at)).ok_or("no such step")?;
        let carried = step.motion.as_mut().and_then(|m| m.carried.as_mut()).ok_or("it carries nothing")?;
        change(&mut carried.grip);
        Ok(validate(&model, &ground, &tampered, &settings).err().ok_or("a tampered grip passed")?)
    };
    let message = refusal("pick", &|grip| grip[2] += 0.01)?;
    assert!(message.contains("`pick bottle1 cabinet`: it takes hold of `bottle1` 0.0"), "{message}");
    assert!(message.ends_with("from where it stands"), "{message}");
    let message = refusal("place", &|grip| grip[1] += 0.005)?;
    assert!(message.contains("`place bottle1 table`: it lets go of `bottle1` 0.00"), "{message}");
    let message = refusal("place", &|grip| grip[2] -= 0.05)?;
    assert!(message.contains("`place bottle1 table`: its arm motion touches"), "{message}");
    // A plain solve plans them too.
    let Solve::Plan(solved) = planner.solve(&situation, &task, 3)? else { return Err("no plan".into()) };
    assert!(solved.deferred.is_empty());
    validate(&model, &ground, &solved, &settings)?;
    Ok(())
}

#[test]
fn a_held_item_moves_with_the_gripper_and_keeps_off_the_robot() -> Result {
    let (_, situation) = front_and_back()?;
    let scene = &situation.scene;
    let arm = scene.robot("fetch")?.arm.as_ref().ok_or("no arm")?;
    let base = scene.base_pose3("fetch")? * arm.mount;
    let bottle = scene.solids.get("bottle1").ok_or("no bottle")?;
    let own = scene.spatial.find("bottle1").ok_or("no bottle body")?;
    let holding = |grip| -> Result<JointSpace<'_>> {
        let space = JointSpace::new(
            &arm.model,
            &arm.chain,
            base,
            &scene.spatial,
            0.01,
            Obstacles::all().ignoring(own),
        )?;
        Ok(space.with_self_collision()?.holding("bottle1", bottle, grip)?)
    };
    // Held as the cabinet's grasp holds it, 2 cm below its top, the bottle fits the carry
    // configuration; the reach bounds grow, so edges take more steps.
    let hanging = holding(pose3(0.0, 0.0, -0.09, 0.0, 0.0, 0.0))?;
    assert!(hanging.is_valid(&arm.conf)?, "{:?}", hanging.contact(&arm.conf)?);
    let empty = JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, 0.01, Obstacles::all())?;
    let turned: Vec<f64> =
        arm.conf.iter().enumerate().map(|(i, q)| if i == 1 { q + 0.5 } else { *q }).collect();
    assert!(hanging.edge_steps(&arm.conf, &turned) > empty.edge_steps(&arm.conf, &turned));
    // Held where the base stands, it is in the robot.
    let tip = arm.chain.tip_pose(&arm.model, &arm.conf)?;
    let inside = holding(tip.inverse() * pose3(0.0, 0.0, 0.2, 0.0, 0.0, 0.0))?;
    assert!(!inside.is_valid(&arm.conf)?);
    let contact = inside.contact(&arm.conf)?.ok_or("no contact")?;
    assert_eq!(contact, "the robot itself (the held `bottle1` and `base_link`)");
    // Held where the cabinet's lower shelf is, it touches the cabinet.
    let shelf = base.inverse() * pose3(1.2, 0.0, 0.41, 0.0, 0.0, 0.0);
    let in_shelf = holding(tip.inverse() * shelf)?;
    assert_eq!(in_shelf.contact(&arm.conf)?.as_deref(), Some("`cabinet`"));
    // The base drives with the arm folded over it, the gripper behind its 0.28 m cylinder: its
    // footprint covers the gripper, and, once it holds the bottle, the bottle.
    let covers = |scene: &atamp_stdlib::Scene, x: f64, y: f64| -> Result<bool> {
        let shape = Probe::<Planar>::new(&scene.base_shape("fetch")?)?;
        let point = Probe::<Planar>::new(&Shape2::Disk { radius: 1e-3 })?;
        Ok(Planar::intersects(shape.collider(), &pose2(0.0, 0.0, 0.0), point.collider(), &pose2(x, y, 0.0))?)
    };
    let gripper = tip.translation.vector;
    assert!(gripper.x < -0.28 && covers(scene, gripper.x, gripper.y)?, "{gripper:?}");
    let grip = pose3(0.0, 0.0, -0.09, 0.0, 0.0, 0.0);
    let held = (tip * grip).translation.vector;
    let mut carrying = situation.clone();
    carrying.scene.robots[0].holding = Some(("bottle1".to_string(), grip));
    // A point 0.1 m out from the bottle's axis, away from the robot: within the disk about the
    // bottle (its bounding ball's radius, 0.115 m), beyond the folded arm.
    let beyond = held.xy() + held.xy().normalize() * 0.1;
    assert!(covers(&carrying.scene, beyond.x, beyond.y)?, "{held:?} {beyond:?}");
    assert!(!covers(scene, beyond.x, beyond.y)?, "{held:?} {beyond:?}");
    Ok(())
}

#[test]
fn a_union_of_the_floor_and_space_is_a_model_error() -> Result {
    let floor = "(:region floor (rect -1.7 -1.2 1.7 1.2))";
    let error =
        model_error(floor, &format!("{floor}\n  (:region odd (union (rect 0 0 1 1) (box 0 0 0 1 1 1)))"))?;
    assert!(error.to_string().contains("joins regions of the floor and of space"), "{error}");
    Ok(())
}

#[test]
fn a_planar_shape_where_bodies_are_spatial_is_a_model_error_with_help() -> Result {
    let error = model_error("(:shape mug (cylinder 0.04 0.10))", "(:shape mug (box 0.08 0.08))")?;
    assert!(error.to_string().contains("placed by a `pose3` is spatial"), "{error}");
    assert!(error.help().is_some_and(|h| h.contains("(box X Y Z)")));
    Ok(())
}

#[test]
fn a_missing_urdf_is_an_error_naming_the_file() -> Result {
    let error = model_error("../fetch/fetch.urdf", "../fetch/nowhere.urdf")?;
    assert!(error.to_string().contains("nowhere.urdf"), "{error}");
    Ok(())
}

/// A two-step plan from `start`: Fetch stands where it is at the cabinet (a base motion that
/// goes nowhere), then picks the bottle on the upper shelf with the arm motion `path`, its
/// length in joint space as validation measures it (the joints turn less than half a turn).
fn picking_plan(model: &Model, start: &ContinuousState, path: Vec<Vec<f64>>) -> Result<TampPlan> {
    let fetch = model.object("fetch").ok_or("no fetch")?;
    let here = model.floor_of(start.get(model.pose, &[fetch]).ok_or("Fetch has no pose")?).to_vec();
    let length = path
        .windows(2)
        .map(|p| p[0].iter().zip(&p[1]).map(|(a, b)| (b - a).powi(2)).sum::<f64>().sqrt())
        .sum();
    let stand = staying(MovedPart::Base, &here);
    let reach = MotionRecord { body: "fetch".into(), kind: MovedPart::Arm, path, length, carried: None };
    Ok(TampPlan {
        task: "(load (bottle))".into(),
        steps: vec![
            step("move-to cabinet", vec![("q".into(), here)], stand, 0.0),
            step("pick bottle1 cabinet", Vec::new(), reach, 20.0),
        ],
        cost: 20.0,
        skeletons: 1,
        route_variant: 0,
        start: start.clone(),
        end: start.clone(),
        deferred: Vec::new(),
    })
}

/// A step of a hand-written plan, asserting and retracting nothing.
fn step(action: &str, values: Vec<(String, Vec<f64>)>, motion: MotionRecord, cost: f64) -> Step {
    Step {
        action: action.into(),
        values,
        motion: Some(motion),
        cost,
        asserted: Vec::new(),
        retracted: Vec::new(),
    }
}

/// A motion of Fetch's `kind` that stays at `conf`.
fn staying(kind: MovedPart, conf: &[f64]) -> MotionRecord {
    MotionRecord {
        body: "fetch".into(),
        kind,
        path: vec![conf.to_vec(), conf.to_vec()],
        length: 0.0,
        carried: None,
    }
}

/// What validation says of `plan`.
fn validation(model: &Model, plan: &TampPlan) -> Result<std::result::Result<(), String>> {
    let ground = ground_instance(model, &parse(model, &plan.task)?)?;
    Ok(validate(model, &ground, plan, &Options::default().settings))
}

#[test]
fn validation_rejects_an_arm_through_a_shelf_or_through_the_robot_itself() -> Result {
    let (model, situation) = front_and_back()?;
    let carry = situation.scene.robot("fetch")?.arm.as_ref().ok_or("no arm")?.conf.clone();
    // Unfolded straight ahead with the torso raised, the gripper ends in the cabinet's top.
    let ahead = vec![0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let verdict = validation(&model, &picking_plan(&model, &situation.state, vec![carry.clone(), ahead])?)?;
    let message = verdict.err().ok_or("an arm through the cabinet's top passed")?;
    assert!(message.contains("step 2 `pick bottle1 cabinet`: its arm motion touches `cabinet`"), "{message}");
    // Turned to face the empty side of the room, the torso raised (so that the fingers keep off
    // the floor), the arm lowered with the elbow bent back folds into the robot.
    let mut turned = situation.state.clone();
    let fetch = model.object("fetch").ok_or("no fetch")?;
    turned
        .values
        .insert((model.pose, vec![fetch]), vec![0.0, 0.1, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2]);
    let lowered = vec![0.38, 0.0, 1.5, 0.0, 2.2, 0.0, 0.0, 0.0];
    let verdict = validation(&model, &picking_plan(&model, &turned, vec![carry.clone(), lowered])?)?;
    let message = verdict.err().ok_or("an arm through the robot passed")?;
    assert!(message.contains("its arm motion touches the robot itself (`"), "{message}");
    // Lowered straight, it reaches through the floor.
    let down = vec![0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0];
    let verdict = validation(&model, &picking_plan(&model, &turned, vec![carry.clone(), down])?)?;
    let message = verdict.err().ok_or("an arm through the floor passed")?;
    assert!(message.contains("its arm motion touches `floor`"), "{message}");
    // A motion that does not start at the arm's configuration is refused as such.
    let verdict = validation(&model, &picking_plan(&model, &turned, vec![vec![0.0; 8], carry.clone()])?)?;
    assert!(verdict.err().is_some_and(|m| m.contains("not at the arm's configuration")));
    // Raising the folded arm with the torso touches nothing: the plan fails only at its goal,
    // which picking does not reach.
    let raised: Vec<f64> = carry.iter().enumerate().map(|(i, q)| if i == 0 { 0.3 } else { *q }).collect();
    let verdict = validation(&model, &picking_plan(&model, &turned, vec![carry, raised])?)?;
    assert_eq!(verdict, Err("the goal does not hold after the last step".to_string()));
    Ok(())
}

#[test]
fn a_carry_configuration_must_fit_the_arm_and_keep_it_off_the_robot() -> Result {
    let carry = "(:carry 0.1 0 -1.2 0 -1.49 0 -0.85 0)";
    let error_for =
        |replacement: &str| -> Result<String> { Ok(model_error(carry, replacement)?.to_string()) };
    assert!(error_for("(:carry 0.1 0 -1.2)")?.contains("has 3 values, and the arm 8 joints"));
    assert!(error_for("(:carry 0.5 0 -1.2 0 -1.49 0 -0.85 0)")?
        .contains("puts `torso_lift_joint` at 0.5, outside [0, 0.38615]"));
    // Fetch's own tuck, in the fitted boxes of our URDF, presses the upper arm into the torso.
    let tuck = error_for("(:carry 0.1 1.32 1.4 -0.2 1.72 0 1.66 0)")?;
    assert!(tuck.contains("puts `torso_lift_link` against `upperarm_roll_link`"), "{tuck}");
    Ok(())
}

/// The `(in ITEM CONTAINER)` facts of the observed initial state of `task` from `situation`.
fn observed_in_facts(model: &Model, situation: &Situation, task: &str) -> Result<Vec<String>> {
    let ground = ground_instance(model, &parse(model, task)?)?;
    let search = SearchTask::new(&ground);
    let state = observed_initial_state(model, &ground, &search, situation)?;
    let mut facts: Vec<String> = state
        .facts()
        .map(|f| &ground.facts[f.0 as usize])
        .filter(|f| model.domain.predicates[f.predicate.0 as usize].name == "in")
        .map(|f| format!("(in {} {})", model.name(f.arguments[0]), model.name(f.arguments[1])))
        .collect();
    facts.sort();
    Ok(facts)
}

#[test]
fn where_items_are_is_observed_at_the_start_of_a_task() -> Result {
    let (model, situation) = front_and_back()?;
    // The scene writes no `in` fact: each is observed.
    assert_eq!(
        observed_in_facts(&model, &situation, "(load (mug))")?,
        ["(in bottle1 cabinet)", "(in bowl1 cabinet)", "(in mug1 cabinet)", "(in mug2 table)"]
    );
    // Where the bowl has been moved to the table, the next task starts with it there.
    let mut moved = situation.clone();
    let bowl = model.object("bowl1").ok_or("no bowl")?;
    moved.assign(&model, model.pose, &[bowl], vec![-1.1, -0.3, 0.786, 0.0, 0.0, 0.0])?;
    let facts = observed_in_facts(&model, &moved, "(unload (bowl))")?;
    assert!(
        facts.contains(&"(in bowl1 table)".to_string()) && !facts.contains(&"(in bowl1 cabinet)".to_string())
    );
    // A generated scene's items are each in the container they were set down in.
    let scene = "(define (scene stocked) (:domain cabinet) (:objects m1 m2 m3 - mug b1 b2 - bottle w1 - bowl)
        (:init (= (pose fetch) (pose3 0 0 0 0 0 0)) (= (pose cabinet) (pose3 1.235 0 0 0 0 0))
               (= (pose table) (pose3 -1.1 0 0 0 0 3.141592653589793)) (hand-empty))
        (:place (?i - item) :state (pose ?i) :draw (std/resting-pose ?i storage)
          :certifies (std/collision-free ?i (pose ?i))))";
    let model = cabinet_model(scene, GIVEN)?;
    let generated = generate(&model, 5, &Options::default().settings)?;
    let facts = observed_in_facts(&model, &generated, "(load (mug bottle bowl))")?;
    assert_eq!(facts.len(), 6, "{facts:?}");
    for fact in &facts {
        let words: Vec<&str> = fact.trim_matches(|c| c == '(' || c == ')').split(' ').collect();
        let x = generated.state.get(model.pose, &[model.object(words[1]).ok_or("item")?]).ok_or("pose")?[0];
        assert_eq!(words[2], if x > 0.0 { "cabinet" } else { "table" }, "{fact} at x = {x}");
    }
    Ok(())
}

#[test]
fn validation_rejects_an_item_set_down_inside_another() -> Result {
    let (model, situation) = front_and_back()?;
    let carry = situation.scene.robot("fetch")?.arm.as_ref().ok_or("no arm")?.conf.clone();
    let fetch = model.object("fetch").ok_or("no fetch")?;
    let here = model.floor_of(situation.state.get(model.pose, &[fetch]).ok_or("no pose")?).to_vec();
    let mug =
        situation.state.get(model.pose, &[model.object("mug1").ok_or("no mug")?]).ok_or("no pose")?.to_vec();
    let arm_still = staying(MovedPart::Arm, &carry);
    let mut end = situation.state.clone();
    end.values.insert((model.pose, vec![model.object("bowl1").ok_or("no bowl")?]), mug.clone());
    let plan = TampPlan {
        task: "(load (bowl))".into(),
        steps: vec![
            step("move-to cabinet", vec![("q".into(), here.clone())], staying(MovedPart::Base, &here), 0.0),
            step("pick bowl1 cabinet", Vec::new(), arm_still.clone(), 20.0),
            // Set down where the mug stands.
            step("place bowl1 cabinet", vec![("p".into(), mug)], arm_still, 20.0),
        ],
        cost: 40.0,
        skeletons: 1,
        route_variant: 0,
        start: situation.state.clone(),
        end,
        deferred: Vec::new(),
    };
    let message = validation(&model, &plan)?.err().ok_or("a bowl set down inside the mug passed")?;
    assert!(message.starts_with("step 3 `place bowl1 cabinet`"), "{message}");
    assert!(message.contains("does not satisfy its sampler's `:certifies`"), "{message}");
    // Where the sampler certifies nothing, the check that no item overlaps another catches it.
    let (domain_path, domain) = repository("domains/cabinet/cabinet.atamp")?;
    let certificate =
        "    :draw (std/resting-pose ?i (inside ?c))\n    :certifies (std/collision-free ?i ?p))";
    if !domain.contains(certificate) {
        return Err("the cabinet's place-in no longer reads as this test expects".into());
    }
    let trusting = domain.replace(certificate, "    :draw (std/resting-pose ?i (inside ?c)))");
    let (_, scene) = repository("domains/cabinet/front-and-back.atamp")?;
    let program = compile_text(&[
        (&domain_path, &trusting),
        (&domain_path.replace("cabinet.atamp", "s.atamp"), &scene),
    ])?;
    let model = Model::new(&program, GIVEN)?;
    let message = validation(&model, &plan)?.err().ok_or("a bowl set down inside the mug passed")?;
    assert_eq!(message, "step 3 `place bowl1 cabinet`: `mug1` overlaps `bowl1` after it");
    Ok(())
}

/// The cabinet's edge feature `(std/count-between ?x ?y item :ignore same-class …)` between two
/// objects of the fixed scene, Fetch standing before the cabinet.
fn count_between(from: &str, to: &str) -> Result<f32> {
    counted(from, to, &[])
}

/// The same, with some items first moved to the poses given.
fn counted(from: &str, to: &str, moved: &[(&str, [f64; 6])]) -> Result<f32> {
    let (_, scene) = repository("domains/cabinet/front-and-back.atamp")?;
    let (domain_path, domain) = repository("domains/cabinet/cabinet.atamp")?;
    let program =
        compile_text(&[(&domain_path, &domain), (&domain_path.replace("cabinet.atamp", "s.atamp"), &scene)])?;
    let model = Model::new(&program, GIVEN)?;
    let featurisation = find(&program, program.scenes[GIVEN].domain, None)?;
    let mut situation = Situation::new(
        &model,
        ContinuousState::from_scene(&model.scene, &model.domain),
        &Options::default().settings,
    )?;
    let fetch = model.object("fetch").ok_or("no fetch")?;
    situation.assign(&model, model.pose, &[fetch], vec![0.56, 0.0, 0.0, 0.0, 0.0, 0.0])?;
    for (name, pose) in moved {
        let item = model.object(name).ok_or("no item")?;
        situation.assign(&model, model.pose, &[item], pose.to_vec())?;
    }
    let graph = featurise(&model, featurisation, &situation)?;
    let row = |name: &str| graph.nodes.iter().position(|o| model.name(*o) == name).ok_or("no node");
    let edge = graph.edge(row(from)?, row(to)?).ok_or("no edge")?;
    let names = signature(&model.domain, featurisation).edge_features;
    let before = names.iter().position(|c| c.name.starts_with("(std/count-between")).ok_or("no count")?;
    let column: usize = names[..before].iter().map(|c| c.width).sum();
    Ok(graph.edge_row(edge)[column])
}

#[test]
fn count_between_sees_the_item_in_front_of_another_and_nothing_from_furniture() -> Result {
    // From Fetch's column, level with the mug on the lower shelf: the bowl stands in between.
    assert_eq!(count_between("fetch", "mug1")?, 1.0);
    assert_eq!(count_between("mug1", "fetch")?, 1.0);
    assert_eq!(count_between("fetch", "bowl1")?, 0.0, "nothing stands before the bowl");
    assert_eq!(count_between("fetch", "bottle1")?, 0.0, "the upper shelf is clear");
    // A fixed end has no one point that items lie between: the paper's zero.
    assert_eq!(count_between("cabinet", "mug1")?, 0.0);
    assert_eq!(count_between("table", "bowl1")?, 0.0);
    // Even with an item on the segment from the cabinet's floor point to the bottle above it.
    let on_the_way = [("mug2", [1.216, 0.11, 0.471, 0.0, 0.0, 0.0])];
    assert_eq!(counted("cabinet", "bottle1", &on_the_way)?, 0.0);
    Ok(())
}

#[test]
fn an_observed_or_tested_atom_holds_as_its_definition_finds() -> Result {
    let (model, mut situation) = front_and_back()?;
    let fetch = model.object("fetch").ok_or("no fetch")?;
    situation.assign(&model, model.pose, &[fetch], vec![0.56, 0.0, 0.0, 0.0, 0.0, 0.0])?;
    let object = |name: &str| model.object(name).ok_or(format!("no {name}"));
    let atom = |name: &str, arguments: &[&str]| -> Result<Atom> {
        let arguments = arguments.iter().map(|a| object(a)).collect::<std::result::Result<_, _>>()?;
        Ok(Atom::new(&model, name, arguments)?)
    };
    assert!(atom("obstructs", &["bowl1", "mug1", "cabinet"])?.holds(&model, &situation, 0)?);
    assert!(!atom("obstructs", &["mug1", "bowl1", "cabinet"])?.holds(&model, &situation, 0)?);
    assert!(atom("in", &["mug1", "cabinet"])?.holds(&model, &situation, 0)?);
    assert!(atom("in", &["mug2", "table"])?.holds(&model, &situation, 0)?);
    assert!(!atom("in", &["mug2", "cabinet"])?.holds(&model, &situation, 0)?);
    // Facts that only actions change are not decided from where bodies are.
    let error = atom("holding", &["mug1"]).err().ok_or("`holding` was decided")?.to_string();
    assert!(error.contains("neither observed nor tested"), "{error}");
    let error = atom("in", &["mug1"]).err().ok_or("one argument was taken")?.to_string();
    assert!(error.contains("takes 2 arguments, not 1"), "{error}");
    Ok(())
}
