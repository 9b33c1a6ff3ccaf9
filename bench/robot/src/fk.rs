//! Forward kinematics and the Jacobian: the gripper's pose in `base_link`'s frame at random
//! configurations (limits as the URDF's, continuous joints in [−π, π)), written for Pinocchio
//! to compare, and atamp's time per call.

use atamp_geometry::Pose3;
use atamp_robot::ik::random_configuration;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};

use crate::fetch::{Error, Fetch};
use crate::stats::micros_per_call;

/// A pose as x, y, z and the quaternion's x, y, z, w.
pub fn pose_json(pose: &Pose3) -> [f64; 7] {
    let (t, q) = (pose.translation.vector, pose.rotation.quaternion());
    [t.x, t.y, t.z, q.i, q.j, q.k, q.w]
}

/// How many configurations carry their Jacobian in the file (the peer compares them all).
const JACOBIANS: usize = 1000;

/// The section's problem and atamp's answers and times.
pub fn run(fetch: &Fetch, count: usize, rng: &mut ChaCha8Rng) -> Result<Value, Error> {
    let limits = fetch.limits();
    let configurations: Vec<Vec<f64>> = (0..count).map(|_| random_configuration(&limits, rng)).collect();
    let mut tips = Vec::with_capacity(count);
    let mut jacobians = Vec::with_capacity(JACOBIANS.min(count));
    for (index, q) in configurations.iter().enumerate() {
        let frames = fetch.chain.frames(&fetch.model, q)?;
        tips.push(pose_json(&frames.tip));
        if index < JACOBIANS {
            let jacobian = fetch.chain.jacobian(&frames);
            // Row-major, 6 rows (linear, then angular velocity) by the chain's coordinates.
            jacobians.push(
                (0..6)
                    .flat_map(|r| (0..jacobian.ncols()).map(move |c| (r, c)))
                    .map(|(r, c)| jacobian[(r, c)])
                    .collect::<Vec<f64>>(),
            );
        }
    }
    let mut sink = 0.0;
    let fk_us = micros_per_call(&configurations, |q| {
        if let Ok(pose) = fetch.chain.tip_pose(&fetch.model, q) {
            sink += pose.translation.vector.x;
        }
    });
    let jacobian_us = micros_per_call(&configurations, |q| {
        if let Ok(frames) = fetch.chain.frames(&fetch.model, q) {
            sink += fetch.chain.jacobian(&frames)[(0, 0)];
        }
    });
    std::hint::black_box(sink);
    println!("## Forward kinematics ({count} configurations, {} coordinates)", fetch.chain.dof());
    println!();
    println!("| atamp | µs per call |");
    println!("|---|---|");
    println!("| gripper pose | {fk_us:.3} |");
    println!("| pose and Jacobian | {jacobian_us:.3} |");
    println!();
    Ok(json!({
        "configurations": configurations,
        "tips": tips,
        "jacobians": jacobians,
        "atamp_us": { "fk": fk_us, "jacobian": jacobian_us },
    }))
}
