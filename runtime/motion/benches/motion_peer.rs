//! The motion-planning peer bench: RRT-Connect on the two benchmark scenes over many seeds,
//! printing success rate, median time to first solution, median path lengths and collision
//! checks. It writes each scene as JSON first, so that `bench/motion/ompl_peer.py` runs OMPL's
//! RRTConnect on the identical problem and prints the same columns.
//!
//! `cargo bench -p atamp-motion --bench motion_peer -- [--seeds N] [--out DIR]`

use std::path::{Path, PathBuf};
use std::time::Duration;

use atamp_motion::scenes::{room_with_boxes, shelf_reach};
use atamp_motion::space::ConfigurationSpace;
use atamp_motion::{plan, MotionError, Obstacles, Outcome, PlannerOptions};
use atamp_robot::{load_urdf, PackageMap};

/// One run's figures.
struct Run {
    solved: bool,
    time: Duration,
    first_length: f64,
    length: f64,
    checks: u64,
}

fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) / 2.0
    }
}

fn runs<S: ConfigurationSpace>(
    space: &S,
    start: &[f64],
    goal: &[f64],
    step_size: f64,
    seeds: u64,
) -> Result<Vec<Run>, MotionError> {
    let mut runs = Vec::new();
    for seed in 0..seeds {
        let options = PlannerOptions {
            seed,
            step_size,
            time_limit: Duration::from_secs(10),
            ..PlannerOptions::default()
        };
        runs.push(match plan(space, start, goal, &options)? {
            Outcome::Solved(s) => Run {
                solved: true,
                time: s.statistics.time_to_first_solution,
                first_length: s.first_length,
                length: s.length,
                checks: s.statistics.collision_checks,
            },
            Outcome::Failed(_, statistics) => Run {
                solved: false,
                time: statistics.total_time,
                first_length: f64::NAN,
                length: f64::NAN,
                checks: statistics.collision_checks,
            },
        });
    }
    Ok(runs)
}

fn print_row(scene: &str, runs: &[Run]) {
    let solved: Vec<&Run> = runs.iter().filter(|r| r.solved).collect();
    println!(
        "| atamp RRT-Connect | {scene} | {}/{} | {:.2} | {:.2} | {:.2} | {:.0} |",
        solved.len(),
        runs.len(),
        median(solved.iter().map(|r| r.time.as_secs_f64() * 1e3).collect()),
        median(solved.iter().map(|r| r.first_length).collect()),
        median(solved.iter().map(|r| r.length).collect()),
        median(solved.iter().map(|r| r.checks as f64).collect()),
    );
}

fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::write(path, serde_json::to_string_pretty(value)?)?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let value_of = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let seeds: u64 = value_of("--seeds").map(|s| s.parse()).transpose()?.unwrap_or(100);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let out = value_of("--out").map(PathBuf::from).unwrap_or_else(|| root.join("target/motion-bench"));
    std::fs::create_dir_all(&out)?;

    let room = room_with_boxes();
    write_json(&out.join("room.json"), &room)?;
    let fetch = load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?;
    let (shelf, problem) = shelf_reach(&fetch)?;
    write_json(&out.join("shelf.json"), &shelf)?;
    println!("scenes written to {}", out.display());
    println!();
    println!("| planner | scene | solved | median time to first solution (ms) | median first length | median shortcut length | median collision checks |");
    println!("|---|---|---|---|---|---|---|");

    let world = room.world()?;
    let space = room.space(&world, Obstacles::all())?;
    print_row("room (SE(2), 10 boxes)", &runs(&space, &room.start, &room.goal, room.step_size, seeds)?);

    let space = problem.space(shelf.resolution)?;
    print_row("shelf (7-DOF arm)", &runs(&space, &shelf.start, &shelf.goal, shelf.step_size, seeds)?);
    Ok(())
}
