//! NAMO's moves as the paper has them: a moved block ends within 1.5 m of where it was, clear
//! of every body; its move costs 200 plus the drive and the carry; a drive whose sampling budget
//! runs out follows a grid route instead of moving a block; and the geometric question of
//! whether a task needs a block moved at all; and candidates that move different blocks where
//! more than one set clears the way.

mod support;

use std::collections::BTreeSet;

use support::{fixed_start, model, Result, NAMO, OPEN, WALL};

use atamp_tamp::geometric_need::needs_block_moved;
use atamp_tamp::load::compile_text;
use atamp_tamp::task::{ground_instance, parse};
use atamp_tamp::validate::validate;
use atamp_tamp::{Model, Options, Planner, Situation, Solve, TampPlan};

fn plan_with(model: &Model, start: &Situation, task: &str, seed: u64, options: Options) -> Result<TampPlan> {
    let mut planner = Planner::new(model, options.clone())?;
    match planner.solve(start, &parse(model, task)?, seed)? {
        Solve::Plan(plan) => {
            let ground = ground_instance(model, &parse(model, task)?)?;
            validate(model, &ground, &plan, &options.settings)?;
            Ok(plan)
        }
        Solve::NoPlan(report) => Err(report.explain().join("\n").into()),
    }
}

fn pose_of(model: &Model, state: &atamp_tamp::ContinuousState, name: &str) -> Result<Vec<f64>> {
    let object = model.object(name).ok_or("no such object")?;
    Ok(state.get(model.pose, &[object]).ok_or("no pose")?.to_vec())
}

#[test]
fn a_moved_block_is_carried_at_most_1_5_m_and_its_move_costs_the_carry() -> Result {
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    for seed in [1, 2, 3] {
        let plan = plan_with(&model, &start, "(reach b10)", seed, Options::default())?;
        let mut situation = start.clone();
        let mut moves = 0;
        for step in &plan.steps {
            let motion = step.motion.as_ref().ok_or("a step without motion")?;
            let Some(block) =
                step.action.strip_prefix("move-aside ").and_then(|r| r.split_whitespace().next())
            else {
                situation = advance(&model, &situation, step)?;
                continue;
            };
            moves += 1;
            let before = pose_of(&model, &situation.state, block)?;
            situation = advance(&model, &situation, step)?;
            let after = pose_of(&model, &situation.state, block)?;
            let carried = (after[0] - before[0]).hypot(after[1] - before[1]);
            assert!(carried <= 1.5 + 1e-9, "{block} carried {carried} m");
            // The motion drives to beside the block where it was and carries it on to beside
            // where it ends: its length counts both.
            let beside = |q: &[f64], p: &[f64]| (q[0] - p[0]).hypot(q[1] - p[1]) <= 0.39 + 0.35 + 0.15 + 1e-9;
            let end = motion.path.last().ok_or("an empty motion")?;
            assert!(beside(end, &after), "the carry ends beside the spot: {step:?}");
            let hold = motion.path.iter().position(|q| beside(q, &before));
            let hold = hold.ok_or_else(|| format!("no waypoint beside {block} where it was: {step:?}"))?;
            let carry: f64 =
                motion.path[hold..].windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
            assert!(carry > 0.0 && motion.length >= carry - 1e-9, "{step:?}");
            // 200 for the block plus the whole motion: the drive to it and the carry.
            assert!((step.cost - 200.0 - motion.length).abs() < 1e-9, "{step:?}");
            assert!(motion.length >= carried);
            // Clear of every body where it ends.
            assert!(situation.overlaps()?.is_empty(), "{:?}", situation.overlaps()?);
        }
        assert!(moves >= 2, "seed {seed}: {moves} moves");
    }
    Ok(())
}

/// The situation after a step: the robot where its motion ends, the step's sampled pose for the
/// block it moved.
fn advance(model: &Model, situation: &Situation, step: &atamp_tamp::Step) -> Result<Situation> {
    let mut next = situation.clone();
    if let Some(motion) = &step.motion {
        let body = model.object(&motion.body).ok_or("no such body")?;
        if let Some(last) = motion.path.last() {
            next.assign(model, model.pose, &[body], last.clone())?;
        }
    }
    if let Some(block) = step.action.strip_prefix("move-aside ").and_then(|r| r.split_whitespace().next()) {
        let (_, spot) = step
            .values
            .iter()
            .find(|(name, _)| name.trim_start_matches('?') == "p")
            .ok_or("no sampled spot")?;
        next.assign(model, model.pose, &[model.object(block).ok_or("no block")?], spot.clone())?;
    }
    Ok(next)
}

/// The wall scene with a 1.1 m gap in it (b5 and b6 put in the west half): the straight drive
/// to b10 crosses the wall, a route through the gap exists.
const GAP: &str = "(define (scene namo-gap)
  (:domain namo)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 - block)
  (:init
    (= (pose robot) (pose2 0.5 0.5 0))
    (= (home robot) (pose2 0.5 0.5 0))
    (= (pose b1) (pose2 2.5 0.280 0))
    (= (pose b2) (pose2 2.5 0.835 0))
    (= (pose b3) (pose2 2.5 1.390 0))
    (= (pose b4) (pose2 2.5 1.945 0))
    (= (pose b5) (pose2 0.8 4.2 0))
    (= (pose b6) (pose2 1.6 4.2 0))
    (= (pose b7) (pose2 2.5 3.610 0))
    (= (pose b8) (pose2 2.5 4.165 0))
    (= (pose b9) (pose2 2.5 4.720 0))
    (= (pose b10) (pose2 4 2.5 0))))";

#[test]
fn a_route_the_sampling_budget_misses_is_driven_without_moving_a_block() -> Result {
    let program = compile_text(&[("namo.atamp", NAMO), ("gap.atamp", GAP)])?;
    let model = Model::new(&program, 1)?;
    let mut options = Options::default();
    // One RRT-Connect iteration finds no way through the gap; the grid does.
    options.settings.planner.max_iterations = 1;
    let start = Situation::new(
        &model,
        atamp_tamp::ContinuousState::from_scene(&model.scene, &model.domain),
        &options.settings,
    )?;
    let b10 = model.object("b10").ok_or("no b10")?;
    assert!(!needs_block_moved(&model, &start, b10)?, "the gap is wide enough for the robot");
    let plan = plan_with(&model, &start, "(reach b10)", 1, options)?;
    assert_eq!(plan.moved(&model), 0, "{:?}", plan.steps);
    assert_eq!(plan.replans(), 0);
    Ok(())
}

#[test]
fn whether_a_task_needs_a_block_moved_is_decided_by_geometry() -> Result {
    let open = model(NAMO, OPEN)?;
    let start = fixed_start(&open)?;
    for b in 1..=10 {
        let block = open.object(&format!("b{b}")).ok_or("no block")?;
        assert!(!needs_block_moved(&open, &start, block)?, "b{b} in the open scene");
    }
    let wall = model(NAMO, WALL)?;
    let start = fixed_start(&wall)?;
    let beyond = wall.object("b10").ok_or("no b10")?;
    assert!(needs_block_moved(&wall, &start, beyond)?, "b10 is walled off");
    let before = wall.object("b5").ok_or("no b5")?;
    assert!(!needs_block_moved(&wall, &start, before)?, "the wall's west face is open");
    Ok(())
}

/// The blocks a plan moves, sorted.
fn moved_blocks(plan: &TampPlan) -> Vec<String> {
    let moved = plan.steps.iter().filter_map(|s| s.action.strip_prefix("move-aside "));
    let mut blocks: Vec<String> =
        moved.filter_map(|rest| rest.split_whitespace().next()).map(str::to_string).collect();
    blocks.sort();
    blocks
}

#[test]
fn candidates_move_different_blocks_where_several_sets_clear_the_way() -> Result {
    // Any two neighbours of the wall's nine blocks open it: solves under different route
    // variants open it in different places, and each plan passes the check (which asks the
    // obstruction questions under the plan's variant).
    let model = model(NAMO, WALL)?;
    let start = fixed_start(&model)?;
    let sets_moved = |seeds: std::ops::Range<u64>, options: &Options| -> Result<BTreeSet<Vec<String>>> {
        let mut sets = BTreeSet::new();
        for seed in seeds {
            let blocks = moved_blocks(&plan_with(&model, &start, "(reach b10)", seed, options.clone())?);
            assert_eq!(blocks.len(), 2, "two blocks open the wall: {blocks:?}");
            sets.insert(blocks);
        }
        Ok(sets)
    };
    let sets = sets_moved(0..8, &Options::default())?;
    assert!(sets.len() >= 2, "every solve opened the wall in one place: {sets:?}");
    // With one variant, every solve names the shortest route's blocks.
    let only = sets_moved(0..4, &Options { route_variants: 1, ..Options::default() })?;
    assert_eq!(only.len(), 1, "one variant, yet the solves moved {only:?}");
    Ok(())
}
