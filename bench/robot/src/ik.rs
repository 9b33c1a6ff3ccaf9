//! Inverse kinematics: reachable gripper poses (forward kinematics of random configurations, and
//! the grasps of the cabinet's plans), each solved from the same seed configuration within
//! 10 ms to 1 mm and 0.01 rad; atamp's damped least squares restarts from seeded random
//! configurations until it converges or the time is up. Success is judged by forward
//! kinematics and the joint limits, as the peer judges its solvers'.

use std::time::{Duration, Instant};

use atamp_robot::ik::random_configuration;
use atamp_robot::{solve_ik, IkOptions, IkTarget};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};

use crate::fetch::{Error, Fetch};
use crate::fk::pose_json;
use crate::stats::{median, quantile};

/// The tolerances every solver is held to.
pub const POSITION_TOLERANCE: f64 = 1e-3;
pub const ORIENTATION_TOLERANCE: f64 = 1e-2;
/// Each solver's time per target.
pub const BUDGET: Duration = Duration::from_millis(10);

/// The seed configuration every solver starts from: each joint at 0, or at its nearest limit.
pub fn seed_configuration(fetch: &Fetch) -> Vec<f64> {
    fetch.limits().iter().map(|limit| limit.map_or(0.0, |(low, high)| 0.0f64.clamp(low, high))).collect()
}

/// One target's outcome.
struct Solved {
    success: bool,
    seconds: f64,
}

/// Whether `q` is within the chain's limits and puts the tip within the tolerances of `target`.
fn meets(fetch: &Fetch, q: &[f64], target: &atamp_geometry::Pose3) -> Result<bool, Error> {
    let within =
        fetch.limits().iter().zip(q).all(|(limit, value)| {
            limit.is_none_or(|(low, high)| *value >= low - 1e-9 && *value <= high + 1e-9)
        });
    let tip = fetch.chain.tip_pose(&fetch.model, q)?;
    let position = (tip.translation.vector - target.translation.vector).norm();
    let angle = tip.rotation.angle_to(&target.rotation);
    Ok(within && position <= POSITION_TOLERANCE && angle <= ORIENTATION_TOLERANCE)
}

fn solve(fetch: &Fetch, target: &atamp_geometry::Pose3, seed: &[f64], stream: u64) -> Result<Solved, Error> {
    let options = IkOptions {
        restarts: 0,
        position_tolerance: POSITION_TOLERANCE,
        orientation_tolerance: ORIENTATION_TOLERANCE,
        ..IkOptions::default()
    };
    let limits = fetch.limits();
    let goal = IkTarget::pose(target);
    let mut rng = ChaCha8Rng::seed_from_u64(stream);
    let started = Instant::now();
    let mut start = seed.to_vec();
    loop {
        if let Some(q) = solve_ik(&fetch.model, &fetch.chain, &goal, &start, &options, &mut rng)? {
            let seconds = started.elapsed().as_secs_f64();
            return Ok(Solved { success: meets(fetch, &q, target)?, seconds });
        }
        if started.elapsed() >= BUDGET {
            return Ok(Solved { success: false, seconds: started.elapsed().as_secs_f64() });
        }
        start = random_configuration(&limits, &mut rng);
    }
}

/// The section's problem and atamp's answers: `random` targets from random configurations and
/// the `grasps` given (arm configurations of the cabinet's plans).
pub fn run(fetch: &Fetch, random: usize, grasps: &[Vec<f64>], rng: &mut ChaCha8Rng) -> Result<Value, Error> {
    let limits = fetch.limits();
    let mut targets = Vec::new();
    for _ in 0..random {
        targets.push(("random", fetch.chain.tip_pose(&fetch.model, &random_configuration(&limits, rng))?));
    }
    for q in grasps {
        targets.push(("grasp", fetch.chain.tip_pose(&fetch.model, q)?));
    }
    let seed = seed_configuration(fetch);
    let mut rows = Vec::new();
    let mut outcomes = Vec::new();
    for (index, (kind, target)) in targets.iter().enumerate() {
        let solved = solve(fetch, target, &seed, index as u64)?;
        rows.push(json!({ "kind": kind, "pose": pose_json(target), "atamp": { "success": solved.success, "seconds": solved.seconds } }));
        outcomes.push((*kind, solved));
    }
    println!(
        "## Inverse kinematics (to {POSITION_TOLERANCE} m and {ORIENTATION_TOLERANCE} rad, {} ms per target)",
        BUDGET.as_millis()
    );
    println!();
    println!("| solver | targets | solved | median ms per target | 95th percentile ms |");
    println!("|---|---|---|---|---|");
    for kind in ["random", "grasp", "all"] {
        let chosen: Vec<&Solved> =
            outcomes.iter().filter(|(k, _)| kind == "all" || *k == kind).map(|(_, s)| s).collect();
        // Times over every target: one that fails took the whole budget.
        let times: Vec<f64> = chosen.iter().map(|s| s.seconds * 1e3).collect();
        let solved = chosen.iter().filter(|s| s.success).count();
        println!(
            "| atamp DLS ({kind}) | {} | {:.1}% | {:.3} | {:.3} |",
            chosen.len(),
            100.0 * solved as f64 / chosen.len().max(1) as f64,
            median(&times),
            quantile(&times, 0.95)
        );
    }
    println!();
    Ok(json!({
        "seed": seed,
        "position_tolerance": POSITION_TOLERANCE,
        "orientation_tolerance": ORIENTATION_TOLERANCE,
        "budget_s": BUDGET.as_secs_f64(),
        "targets": rows,
    }))
}
