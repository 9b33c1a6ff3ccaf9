//! IK against its iteration cap: on 200 targets Fetch can reach (the forward kinematics of
//! random configurations), how many each cap solves within 32 starts, and how long they take.
//! `cargo run --release -p atamp-robot --example ik_iterations`.
use std::path::Path;
use std::time::Instant;

use atamp_robot::ik::random_configuration;
use atamp_robot::{load_urdf, solve_ik, Chain, IkOptions, IkTarget, PackageMap};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let robot = load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?;
    let chain = Chain::new(&robot, "base_link", "gripper_link")?;
    let limits = chain.limits(&robot);
    let carry = vec![0.1, 0.0, -1.2, 0.0, -1.49, 0.0, -0.85, 0.0];
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut targets = Vec::with_capacity(200);
    for _ in 0..200 {
        let q = random_configuration(&limits, &mut rng);
        targets.push(IkTarget::pose(&chain.frames(&robot, &q)?.tip));
    }
    for iterations in [20, 30, 50, 80, 150] {
        let options = IkOptions { max_iterations: iterations, restarts: 0, ..IkOptions::default() };
        let began = Instant::now();
        let (mut solved, mut starts) = (0, 0);
        for target in &targets {
            for attempt in 0..32 {
                starts += 1;
                let initial =
                    if attempt == 0 { carry.clone() } else { random_configuration(&limits, &mut rng) };
                if solve_ik(&robot, &chain, target, &initial, &options, &mut rng)?.is_some() {
                    solved += 1;
                    break;
                }
            }
        }
        let ms = began.elapsed().as_secs_f64() * 1000.0;
        println!(
            "cap {iterations:3}: {solved}/200 solved, {starts} starts, {ms:.1} ms, {:.1} us/start",
            ms * 1000.0 / starts as f64
        );
    }
    Ok(())
}
