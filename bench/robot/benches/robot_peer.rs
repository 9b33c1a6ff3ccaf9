//! The robot peer bench: atamp's forward kinematics, Jacobian, inverse kinematics, 3-D collision
//! checking and arm planning on Fetch and the cabinet's scenes. It prints atamp's figures and the
//! `rrt` crate's (planned beside atamp's in this process) and writes every problem with atamp's
//! answers to `robot.json`, which `bench/robot/peer.py` reads to run Pinocchio, TRAC-IK, PyBullet
//! and coal on the same inputs and print the agreement and their figures.
//!
//! `cargo bench -p atamp-robot-bench --bench robot_peer -- [--out DIR] [--quick]`

use std::path::PathBuf;

use atamp_robot_bench::{arm, collision, fetch, fk, ik, plans};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// How much each section measures: the counts, or a quick pass for trying the scripts.
struct Sizes {
    fk: usize,
    ik_random: usize,
    ik_grasps: usize,
    collision: usize,
    plan_seeds: u64,
}

const FULL: Sizes = Sizes { fk: 10_000, ik_random: 900, ik_grasps: 100, collision: 10_000, plan_seeds: 20 };
const QUICK: Sizes = Sizes { fk: 500, ik_random: 90, ik_grasps: 10, collision: 500, plan_seeds: 3 };

fn main() -> Result<(), fetch::Error> {
    let args: Vec<String> = std::env::args().collect();
    let value_of = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1)).cloned();
    let sizes = if args.iter().any(|a| a == "--quick") { QUICK } else { FULL };
    let out =
        value_of("--out").map(PathBuf::from).unwrap_or_else(|| fetch::root().join("target/robot-bench"));
    let only = value_of("--only");
    let wanted = |section: &str| only.as_deref().is_none_or(|o| o.split(',').any(|s| s == section));
    std::fs::create_dir_all(&out)?;
    let fetch = fetch::Fetch::load()?;
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut problem = fetch::problem_file(&fetch);
    let mut sections = Vec::new();
    if wanted("fk") {
        sections.push(("fk", fk::run(&fetch, sizes.fk, &mut rng)?));
    }
    if wanted("ik") {
        let grasps = plans::grasp_configurations(&fetch::cabinet_model()?, sizes.ik_grasps)?;
        sections.push(("ik", ik::run(&fetch, sizes.ik_random, &grasps, &mut rng)?));
    }
    if wanted("collision") {
        sections.push(("collision", collision::run(&fetch, sizes.collision, &mut rng)?));
    }
    if wanted("plan") {
        sections.push(("plan", arm::run(&fetch, sizes.plan_seeds)?));
    }
    if let Some(object) = problem.as_object_mut() {
        for (name, section) in sections {
            object.insert(name.to_string(), section);
        }
    }
    let path = out.join("robot.json");
    std::fs::write(&path, serde_json::to_string(&problem)?)?;
    println!("problems written to {}", path.display());
    Ok(())
}
