//! NAMO refinement figures, one core: solves per second on random scenes and tasks, the time of
//! one `--candidates 100` decision, and how many tasks need a block moved, measured two ways:
//! by the plans (a plan moves a block) and by geometry alone
//! (`atamp_tamp::geometric_need::needs_block_moved`: no grid route for the robot from home to
//! any pose beside the target with every block where it is).
//!
//! `cargo bench -p atamp-tamp --bench namo_tamp -- [SCENES]` (default 40 scenes × 10 tasks).

use std::time::Instant;

mod common;

use common::median;

use atamp_tamp::decide::best_of;
use atamp_tamp::generate::generate;
use atamp_tamp::geometric_need::needs_block_moved;
use atamp_tamp::load::compile_text;
use atamp_tamp::task::{ground_instance, instances};
use atamp_tamp::validate::validate;
use atamp_tamp::{Model, Options, Planner, Solve};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

fn main() -> Result {
    let path = std::env::var("NAMO").unwrap_or_else(|_| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../domains/namo/namo.atamp").to_string()
    });
    let text = std::fs::read_to_string(path)?;
    let program = compile_text(&[("namo.atamp", &text)])?;
    let model = Model::new(&program, 0)?;
    let options = Options::default();
    let mut planner = Planner::new(&model, options.clone())?;
    let tasks = instances(&model)?;
    let scenes: u64 = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(40);

    let (mut solved, mut moved, mut failed, mut invalid, mut replans) =
        (0usize, 0usize, 0usize, 0usize, 0usize);
    let mut geometric_blocked = 0usize;
    let mut solve_seconds = 0.0;
    for scene_seed in 0..scenes {
        let situation = generate(&model, scene_seed, &options.settings)?;
        for (i, (task, _)) in tasks.iter().enumerate() {
            if let Some(target) = task.first_object() {
                if needs_block_moved(&model, &situation, target)? {
                    geometric_blocked += 1;
                }
            }
            let began = Instant::now();
            let outcome = planner.solve(&situation, task, scene_seed * 1000 + i as u64)?;
            solve_seconds += began.elapsed().as_secs_f64();
            match outcome {
                Solve::Plan(plan) => {
                    solved += 1;
                    replans += plan.replans();
                    moved += usize::from(plan.count("move-aside") > 0);
                    let ground = ground_instance(&model, task)?;
                    if let Err(problem) = validate(&model, &ground, &plan, &options.settings) {
                        invalid += 1;
                        eprintln!("scene {scene_seed} {}: INVALID: {problem}", plan.task);
                    }
                }
                Solve::NoPlan(report) => {
                    failed += 1;
                    eprintln!("scene {scene_seed} {}: no plan: {}", report.task, report.explain()[0]);
                }
            }
        }
    }
    let n = solved + failed;
    println!("namo_tamp: {scenes} random scenes x {} tasks, one core", tasks.len());
    println!(
        "  solves: {n} in {solve_seconds:.3} s = {:.0} solves/s ({:.3} ms per solve)",
        n as f64 / solve_seconds,
        1000.0 * solve_seconds / n as f64
    );
    println!("  solved {solved}, no plan {failed}, invalid {invalid}, replans {replans}");
    println!(
        "  tasks whose plan moves a block: {:.1}% ({moved}/{solved})",
        100.0 * moved as f64 / solved.max(1) as f64
    );
    println!(
        "  tasks with no route to the target without moving a block (grid, 5 cm): {:.1}% ({geometric_blocked}/{n})",
        100.0 * geometric_blocked as f64 / n.max(1) as f64
    );

    // One `--candidates 100` decision per scene (up to 40), on one task each: the median of all,
    // and of those whose chosen plan moves a block and those whose plan moves none, which differ
    // by two orders of magnitude (a moved block gives each candidate a world of its own).
    let decisions = scenes.min(40);
    let (mut all, mut moving, mut still) = (Vec::new(), Vec::new(), Vec::new());
    for scene_seed in 0..decisions {
        let situation = generate(&model, 10_000 + scene_seed, &options.settings)?;
        let began = Instant::now();
        let decision =
            best_of(&mut planner, &situation, &tasks[(scene_seed % 10) as usize].0, scene_seed, 100)?;
        let milliseconds = began.elapsed().as_secs_f64() * 1000.0;
        all.push(milliseconds);
        match &decision.best {
            Some(plan) if plan.count("move-aside") > 0 => moving.push(milliseconds),
            Some(_) => still.push(milliseconds),
            None => eprintln!("decision {scene_seed}: no candidate found a plan"),
        }
    }
    println!(
        "  100-candidate decision: median {} over {decisions} scenes (target <= 50 ms); moving a block: {}; moving none: {}",
        median(&mut all, "ms"),
        median(&mut moving, "ms"),
        median(&mut still, "ms")
    );
    Ok(())
}
