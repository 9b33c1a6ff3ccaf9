//! Cabinet decision figures, one core: the time of one `--candidates K` decision (default 200) on
//! random cabinet scenes, split into its candidate solves (each refined but for its arm paths)
//! and the arm paths planned for the plan it keeps, with the milliseconds per candidate.
//!
//! `cargo bench -p atamp-tamp --bench cabinet_decision -- [SCENES] [CANDIDATES]` (default 10
//! scenes, 200 candidates).

use std::time::Instant;

mod common;

use common::median;

use atamp_keys::derive_seed;
use atamp_tamp::decide::best_of;
use atamp_tamp::generate::generate;
use atamp_tamp::load::compile_text;
use atamp_tamp::task::instances;
use atamp_tamp::{Model, Options, Planner, Solve};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

fn main() -> Result {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../domains/cabinet/cabinet.atamp");
    let text = std::fs::read_to_string(path)?;
    // The domain's path locates Fetch's URDF beside it.
    let program = compile_text(&[(path, &text)])?;
    let model = Model::new(&program, 0)?;
    let options = Options::default();
    let mut planner = Planner::new(&model, options.clone())?;
    let tasks = instances(&model)?;
    let numbers: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let scenes = numbers.first().copied().unwrap_or(10) as u64;
    let candidates = numbers.get(1).copied().unwrap_or(200);

    let (mut decisions, mut per_candidate, mut completions) = (Vec::new(), Vec::new(), Vec::new());
    let (mut found, mut none) = (0usize, 0usize);
    for scene_seed in 0..scenes {
        // Each pass from a scene generated afresh, so neither finds the other's memoised drives.
        let fresh = || generate(&model, 20_000 + scene_seed, &options.settings);
        let task = &tasks[(scene_seed as usize) % tasks.len()].0;
        // The candidates alone, with the seeds the decision gives them.
        let situation = fresh()?;
        let began = Instant::now();
        for index in 0..candidates as u64 {
            match planner.candidate(&situation, task, derive_seed(scene_seed, index))? {
                Solve::Plan(_) => found += 1,
                Solve::NoPlan(_) => none += 1,
            }
        }
        let candidate_ms = began.elapsed().as_secs_f64() * 1000.0;
        let situation = fresh()?;
        let began = Instant::now();
        let decision = best_of(&mut planner, &situation, task, scene_seed, candidates)?;
        let decision_ms = began.elapsed().as_secs_f64() * 1000.0;
        if decision.best.is_none() {
            eprintln!("scene {scene_seed} {}: no plan kept", task.describe(&model));
        }
        decisions.push(decision_ms);
        per_candidate.push(candidate_ms / candidates as f64);
        completions.push((decision_ms - candidate_ms).max(0.0));
    }
    println!("cabinet_decision: {scenes} random scenes, {candidates} candidates a decision, one core");
    println!("  decision: median {} (target <= 200 ms)", median(&mut decisions, "ms"));
    println!("  per candidate: median {} (budget about 1 ms)", median(&mut per_candidate, "ms"));
    println!(
        "  arm paths of the kept plan (decision - candidates): median {}",
        median(&mut completions, "ms")
    );
    println!("  candidates with a plan: {found} of {}", found + none);
    Ok(())
}
