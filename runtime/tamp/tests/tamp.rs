//! Refinement TAMP on NAMO's fixed scenes and random ones: replans only where a block is in the
//! way, every plan valid under the independent check, seeds deciding everything, and a report
//! that says why when there is no plan.

mod support;

use support::{fixed_start, model, Result, NAMO, OPEN, RANDOM, WALL};

use std::collections::BTreeSet;

use atamp_keys::derive_seed;
use atamp_tamp::decide::{best_of, run_sequence};
use atamp_tamp::generate::generate;
use atamp_tamp::plan_file::{PlanFile, PlannedTask, PLAN_FILE_VERSION};
use atamp_tamp::task::{ground_instance, instances, parse};
use atamp_tamp::validate::validate;
use atamp_tamp::{Model, NoPlan, NoPlanReason, Options, Planner, Situation, Solve, TampPlan};

fn solve(model: &Model, start: &Situation, task: &str, seed: u64) -> Result<Solve> {
    let mut planner = Planner::new(model, Options::default())?;
    Ok(planner.solve(start, &parse(model, task)?, seed)?)
}

fn plan(model: &Model, start: &Situation, task: &str, seed: u64) -> Result<TampPlan> {
    match solve(model, start, task, seed)? {
        Solve::Plan(plan) => {
            assert_valid(model, &plan)?;
            Ok(plan)
        }
        Solve::NoPlan(report) => Err(report.explain().join("\n").into()),
    }
}

fn assert_valid(model: &Model, plan: &TampPlan) -> Result {
    let ground = ground_instance(model, &parse(model, &plan.task)?)?;
    validate(model, &ground, plan, &Options::default().settings)
        .map_err(|e| format!("{}: {e}", plan.task).into())
}

fn actions(plan: &TampPlan) -> Vec<&str> {
    plan.steps.iter().map(|s| s.action.split_whitespace().next().unwrap_or("")).collect()
}

#[test]
fn an_open_scene_is_solved_without_replanning() -> Result {
    let model = model(NAMO, OPEN)?;
    let start = fixed_start(&model)?;
    for b in 1..=10 {
        let plan = plan(&model, &start, &format!("(reach b{b})"), b)?;
        assert_eq!(plan.replans(), 0, "{}", plan.task);
        assert_eq!(actions(&plan), ["reach"]);
        assert_eq!(plan.moved(&model), 0);
        // Reach and return home: the cost is the path's length, at least twice the distance.
        let robot_to_block = {
            let b = model.object(&format!("b{b}")).ok_or("no block")?;
            let p = start.state.get(model.pose, &[b]).ok_or("no pose")?;
            (p[0] - 0.5).hypot(p[1] - 0.5)
        };
        assert!(
            plan.cost > 2.0 * (robot_to_block - 1.0) && plan.cost < 4.0 * robot_to_block,
            "{}",
            plan.cost
        );
    }
    Ok(())
}

#[test]
fn a_blocked_task_asserts_the_blockers_replans_and_moves_them() -> Result {
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    let plan = plan(&model, &start, "(reach b10)", 1)?;
    assert!(plan.replans() > 0);
    assert!(plan.steps[0].asserted.iter().any(|f| f.starts_with("(in-way ")), "{:?}", plan.steps[0].asserted);
    assert_eq!(actions(&plan).last(), Some(&"reach"));
    assert!(plan.count("move-aside") >= 2, "a 0.7 m robot needs two 0.55 m blocks out of the wall");
    // 200 for each block moved plus the path: every step's cost is its drive, plus 200 to move.
    for step in &plan.steps {
        let drive = step.motion.as_ref().map_or(0.0, |m| m.length);
        let moved = if step.action.starts_with("move-aside") { 200.0 } else { 0.0 };
        assert!((step.cost - moved - drive).abs() < 1e-9, "{step:?}");
    }
    assert!((plan.cost - plan.steps.iter().map(|s| s.cost).sum::<f64>()).abs() < 1e-9);
    Ok(())
}

#[test]
fn different_seeds_end_in_different_states_on_a_blocked_task() -> Result {
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    let mut ends = BTreeSet::new();
    for seed in 0..4 {
        let plan = plan(&model, &start, "(reach b10)", seed)?;
        ends.insert(format!("{:?}", plan.end.named(&model)));
    }
    assert!(ends.len() >= 3, "where the moved blocks end is sampled: {} distinct end states", ends.len());
    Ok(())
}

#[test]
fn the_same_seed_gives_the_same_plan_file_bytes() -> Result {
    let model = model(NAMO, RANDOM)?;
    let settings = Options::default().settings;
    let file = |seed: u64| -> Result<String> {
        let start = generate(&model, 7, &settings)?;
        let mut planner = Planner::new(&model, Options::default())?;
        let decision = best_of(&mut planner, &start, &parse(&model, "(reach b4)")?, seed, 5)?;
        let plan = decision.best.ok_or("no plan")?;
        Ok(PlanFile {
            version: PLAN_FILE_VERSION,
            domain: model.domain.name.clone(),
            scene: model.scene.name.clone(),
            scene_file: None,
            scene_seed: Some(7),
            seed,
            candidates: 5,
            tasks: vec![PlannedTask::of(&model, &plan)],
        }
        .to_ron()?)
    };
    let (a, b) = (file(3)?, file(3)?);
    assert_eq!(a, b);
    assert!(!a.contains("time") && !a.contains('/'), "no timings, and no paths but a scene file's");
    // The file reads back into a plan the validator accepts.
    let read = PlanFile::from_ron(&a)?;
    assert_eq!(read.tasks.len(), 1);
    assert_valid(&model, &read.tasks[0].plan(&model)?)?;
    Ok(())
}

#[test]
fn random_scenes_are_seeded_and_free_of_overlaps() -> Result {
    let model = model(NAMO, RANDOM)?;
    let settings = Options::default().settings;
    let (a, b, c) =
        (generate(&model, 1, &settings)?, generate(&model, 1, &settings)?, generate(&model, 2, &settings)?);
    assert_eq!(a.state, b.state);
    assert_ne!(a.state, c.state);
    let world = &a.scene.planar;
    assert_eq!(world.len(), 4 + 11, "four walls, the robot, ten blocks");
    for (id, body) in world.bodies().filter(|(_, b)| b.class != "wall") {
        let hits = world.collisions(&body.probe, &body.pose, |other, _| other != id)?;
        assert!(hits.is_empty(), "{} overlaps {:?}", body.name, hits);
    }
    Ok(())
}

#[test]
fn every_plan_on_random_scenes_is_valid() -> Result {
    let model = model(NAMO, RANDOM)?;
    let settings = Options::default().settings;
    let mut planner = Planner::new(&model, Options::default())?;
    let (mut solved, mut replanned) = (0, 0);
    for scene in 0..4 {
        let start = generate(&model, scene, &settings)?;
        for (i, (task, _)) in instances(&model)?.iter().enumerate() {
            if let Solve::Plan(plan) = planner.solve(&start, task, derive_seed(scene, i as u64))? {
                assert_valid(&model, &plan)?;
                solved += 1;
                replanned += usize::from(plan.replans() > 0);
            }
        }
    }
    assert!(solved >= 38, "solved {solved} of 40");
    assert!(replanned > 0, "some random tasks need a block moved");
    Ok(())
}

#[test]
fn the_validator_rejects_tampered_plans() -> Result {
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    let plan = plan(&model, &start, "(reach b10)", 1)?;
    let rejected = |tampered: &TampPlan| assert_valid(&model, tampered).err().map(|e| e.to_string());

    // A waypoint moved into a wall block.
    let mut through_wall = plan.clone();
    let last = through_wall.steps.len() - 1;
    let motion = through_wall.steps[last].motion.as_mut().ok_or("no motion")?;
    let wall_block = start.state.get(model.pose, &[model.object("b6").ok_or("no b6")?]).ok_or("no pose")?;
    motion.path.insert(1, vec![wall_block[0], wall_block[1], 0.0]);
    let message = rejected(&through_wall).ok_or("accepted a motion through a block")?;
    assert!(message.contains("collides") || message.contains("long"), "{message}");

    // A cost that is not what the step costs.
    let mut cheaper = plan.clone();
    cheaper.steps[0].cost -= 150.0;
    assert!(rejected(&cheaper).ok_or("accepted a wrong cost")?.contains("costs"));

    // A moved block put down on top of another.
    let mut stacked = plan.clone();
    let on = start.state.get(model.pose, &[model.object("b10").ok_or("no b10")?]).ok_or("no pose")?.to_vec();
    stacked.steps[0].values[0].1 = on;
    assert!(rejected(&stacked).is_some(), "accepted a block put down on another");

    // A step left out: the next motion no longer starts where the robot is.
    let mut skipped = plan.clone();
    skipped.steps.remove(1);
    assert!(rejected(&skipped).is_some(), "accepted a plan with a step left out");
    Ok(())
}

#[test]
fn a_scene_with_nowhere_to_put_a_block_reports_why() -> Result {
    // The same domain with blocks moved not at all: every spot is where the block stands, in
    // the way of the route it should open.
    let cramped = NAMO.replace("(std/near-pose ?o 1.5 floor)", "(std/near-pose ?o 0 floor)");
    assert_ne!(cramped, NAMO);
    let model = model(&cramped, WALL)?;
    let start = fixed_start(&model)?;
    let Solve::NoPlan(report) = solve(&model, &start, "(reach b10)", 1)? else {
        return Err("planned around a wall with nowhere to put its blocks".into());
    };
    let NoPlan { reason, skeletons, asserted, .. } = &report;
    assert_eq!(*reason, NoPlanReason::Unexplained);
    assert!(!asserted.is_empty(), "the blockers were found");
    let failure = skeletons.last().and_then(|s| s.failure.as_ref()).ok_or("no failed step")?;
    assert!(failure.step.starts_with("move-aside"));
    assert_eq!(failure.exhausted_samplers, ["clear-spot"]);
    insta::assert_snapshot!(
        "no_plan_report",
        format!("{}\nhelp: {}", report.explain().join("\n"), report.help())
    );
    Ok(())
}

#[test]
fn a_fixed_scene_plan_summary_is_pinned() -> Result {
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    let plan = plan(&model, &start, "(reach b10)", 1)?;
    let mut summary = format!("{}: cost {:.2}, {} replans\n", plan.task, plan.cost, plan.replans());
    for step in &plan.steps {
        summary.push_str(&format!("{:<16} {:>8.2}  asserted {:?}\n", step.action, step.cost, step.asserted));
    }
    insta::assert_snapshot!("wall_plan_summary", summary);
    Ok(())
}

#[test]
fn a_sequence_carries_each_end_state_into_the_next_task() -> Result {
    let model = model(NAMO, RANDOM)?;
    let settings = Options::default().settings;
    let start = generate(&model, 3, &settings)?;
    let mut planner = Planner::new(&model, Options::default())?;
    let (tasks, end) =
        run_sequence(&mut planner, &start, 5, 11, 2, &mut atamp_tamp::decide::myopic, |_, _| {})?;
    assert_eq!(tasks.len(), 5);
    let plans: Vec<&TampPlan> = tasks.iter().filter_map(|t| t.decision.best.as_ref()).collect();
    assert_eq!(plans.len(), 5);
    assert_eq!(plans[0].start, start.state);
    for pair in plans.windows(2) {
        assert_eq!(pair[0].end, pair[1].start);
    }
    assert_eq!(plans[4].end, end.state);
    for plan in plans {
        assert_valid(&model, plan)?;
    }
    Ok(())
}

#[test]
fn a_decision_minimises_cost_plus_the_estimate_asked_once_for_all_plans() -> Result {
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    let mut planner = Planner::new(&model, Options::default())?;
    let task = parse(&model, "(reach b10)")?;
    // A real function of each final state: 10 per metre b2 ends from where it started.
    let b2 = model.object("b2").ok_or("no b2")?;
    let was = start.state.get(model.pose, &[b2]).ok_or("no pose")?.to_vec();
    let mut calls = Vec::new();
    let mut estimate = |plans: &[TampPlan]| -> std::result::Result<Vec<f64>, atamp_tamp::TampError> {
        calls.push(plans.len());
        Ok(plans
            .iter()
            .map(|p| {
                p.end.get(model.pose, &[b2]).map_or(0.0, |q| 10.0 * (q[0] - was[0]).hypot(q[1] - was[1]))
            })
            .collect())
    };
    let decision = atamp_tamp::decide::decide(&mut planner, &start, &task, 4, 6, &mut estimate)?;
    let solved = decision.costs.iter().filter(|c| c.is_some()).count();
    assert_eq!(calls.len(), 1, "one batch for every plan found");
    assert!(calls[0] >= 1 && calls[0] <= solved, "{calls:?} of {solved}");
    let totals: Vec<f64> =
        decision.costs.iter().zip(&decision.estimates).filter_map(|(c, e)| Some((*c)? + (*e)?)).collect();
    let best = totals.iter().copied().fold(f64::INFINITY, f64::min);
    let chosen = decision.chosen.ok_or("nothing chosen")?;
    let plan = decision.best.as_ref().ok_or("no plan")?;
    assert_eq!(decision.costs[chosen], Some(plan.cost));
    assert!((plan.cost + decision.estimates[chosen].ok_or("no estimate")? - best).abs() < 1e-9);
    // Without an estimate the same candidates give the cheapest.
    let myopic = best_of(&mut planner, &start, &task, 4, 6)?;
    let cheapest = decision.costs.iter().flatten().copied().fold(f64::INFINITY, f64::min);
    assert_eq!(myopic.best.map(|p| p.cost), Some(cheapest));
    Ok(())
}

#[test]
fn preparation_anneals_to_a_better_state_without_overlaps_and_leaves_the_robot() -> Result {
    use atamp_tamp::prepare::{prepare, scene_text, AnnealOptions};
    let model = model(NAMO, RANDOM)?;
    let settings = Options::default().settings;
    let start = generate(&model, 5, &settings)?;
    // A real function of the state: the blocks' summed distance to the far corner (5, 5).
    let objective = |situation: &Situation| -> std::result::Result<f64, atamp_tamp::TampError> {
        Ok((1..=10)
            .filter_map(|b| model.object(&format!("b{b}")))
            .filter_map(|o| situation.state.get(model.pose, &[o]).map(|p| (5.0 - p[0]).hypot(5.0 - p[1])))
            .sum())
    };
    let options = AnnealOptions { iterations: 300, ..AnnealOptions::default() };
    let run = |seed| prepare(&model, &start, &options, seed, &mut |s: &Situation| objective(s));
    let prepared = run(1)?;
    assert!(prepared.value < prepared.start_value - 1.0, "{} → {}", prepared.start_value, prepared.value);
    assert!(prepared.best_trace.windows(2).all(|w| w[1] <= w[0]));
    assert_eq!(prepared.best_trace.len(), 300);
    let robot = model.robot();
    assert_eq!(prepared.state.get(model.pose, &[robot]), start.state.get(model.pose, &[robot]));
    let situation = Situation::new(&model, prepared.state.clone(), &settings)?;
    assert!(situation.overlaps()?.is_empty());
    // Pulled towards the corner, the blocks stay where the generator puts them: in the floor
    // region (0.4 … 4.6), not against the walls, where the estimator never saw a block.
    let farthest = (1..=10)
        .filter_map(|b| model.object(&format!("b{b}")))
        .filter_map(|o| prepared.state.get(model.pose, &[o]).map(|p| p[0].max(p[1])))
        .fold(0.0, f64::max);
    assert!(farthest > 4.3 && farthest <= 4.6, "the farthest block's coordinate is {farthest}");
    assert_eq!(run(1)?.state, prepared.state, "the seed decides the result");
    assert_ne!(run(2)?.state, prepared.state);
    // The prepared state as a scene file reads back into the same state.
    let text = scene_text(&model, &prepared.state, "namo-prepared", &["a test".into()]);
    let program = atamp_tamp::load::compile_text(&[("namo.atamp", NAMO), ("prepared.atamp", &text)])?;
    let reread = Model::new(&program, program.scenes.len() - 1)?;
    let state = atamp_tamp::ContinuousState::from_scene(&reread.scene, &reread.domain);
    assert_eq!(state.named(&reread), prepared.state.named(&model));
    Ok(())
}
