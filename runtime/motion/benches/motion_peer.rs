//! The motion-planning peer bench: RRT-Connect on the two benchmark scenes over many seeds,
//! printing success rate, median time to first solution, median path lengths and collision
//! checks. It writes each scene as JSON first, so that `bench/motion/ompl_peer.py` runs OMPL's
//! RRTConnect on the identical problem and prints the same columns.
//!
//! `cargo bench -p atamp-motion --bench motion_peer -- [--seeds N] [--out DIR]`

use std::path::{Path, PathBuf};
use std::time::Duration;

use atamp_motion::scenes::{room_with_boxes, shelf_reach, ArmSetup};
use atamp_motion::space::ConfigurationSpace;
use atamp_motion::{plan, MotionError, Obstacles, Outcome, PlannerOptions};
use atamp_robot::{load_urdf, Chain, PackageMap, RobotModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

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
                checks: s.statistics.first_solution_checks,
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

/// Writes the scene with `probes`: random configurations and whether atamp finds each valid, so
/// that the peer can check that its collision checker agrees with parry on the same scene.
fn write_scene<S: ConfigurationSpace>(
    path: &Path,
    scene: &impl serde::Serialize,
    space: &S,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let mut probes = Vec::new();
    for _ in 0..500 {
        let q = space.sample(&mut rng);
        let valid = space.is_valid(&q)?;
        probes.push(serde_json::json!({ "q": q, "valid": valid }));
    }
    let mut value = serde_json::to_value(scene)?;
    if let Some(object) = value.as_object_mut() {
        object.insert("probes".to_string(), serde_json::Value::Array(probes));
    }
    std::fs::write(path, serde_json::to_string_pretty(&value)?)?;
    Ok(())
}

/// Fetch's seven arm joints, shoulder pan to wrist roll, on its torso at its lowest, the arm
/// swung out to the right with the elbow bent, clear of the shelf.
fn fetch_arm(robot: &RobotModel) -> Result<ArmSetup<'_>, Box<dyn std::error::Error>> {
    let mount = Chain::new(robot, "base_link", "torso_lift_link")?.tip_pose(robot, &[0.0])?;
    Ok(ArmSetup {
        robot,
        base_link: "torso_lift_link",
        tip_link: "gripper_link",
        mount,
        start: vec![-1.3, 0.0, 0.0, 1.6, 0.0, 1.0, 0.0],
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let value_of = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let seeds: u64 = value_of("--seeds").map(|s| s.parse()).transpose()?.unwrap_or(100);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let out = value_of("--out").map(PathBuf::from).unwrap_or_else(|| root.join("target/motion-bench"));
    std::fs::create_dir_all(&out)?;

    let room = room_with_boxes();
    let world = room.world()?;
    let room_space = room.space(&world, Obstacles::all())?;
    write_scene(&out.join("room.json"), &room, &room_space)?;
    let fetch = load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?;
    let (shelf, problem) = shelf_reach(&fetch_arm(&fetch)?)?;
    let shelf_space = problem.space(shelf.resolution)?;
    write_scene(&out.join("shelf.json"), &shelf, &shelf_space)?;
    println!("scenes written to {}", out.display());
    println!();
    println!("| planner | scene | solved | median time to first solution (ms) | median first length | median shortcut length | median collision checks to first solution |");
    println!("|---|---|---|---|---|---|---|");

    print_row("room (SE(2), 10 boxes)", &runs(&room_space, &room.start, &room.goal, room.step_size, seeds)?);
    print_row("shelf (7-DOF arm)", &runs(&shelf_space, &shelf.start, &shelf.goal, shelf.step_size, seeds)?);
    Ok(())
}
