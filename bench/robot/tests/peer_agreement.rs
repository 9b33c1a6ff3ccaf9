//! atamp's forward kinematics, Jacobian and collision verdicts on a fixed sample agree with
//! Pinocchio's, PyBullet's and coal's: the bench's problems for 1,000 configurations and 400
//! arm configurations among two cabinet scenes, judged by `bench/robot/peer.py --check` in the
//! venv `scripts/install-robot-peers.sh` fills (`make test` and CI run it first). Without the
//! peers the test fails, saying how to install them.

use std::process::Command;

use atamp_robot_bench::{collision, fetch, fk};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

#[test]
fn kinematics_and_collision_verdicts_agree_with_pinocchio_pybullet_and_coal() -> Result {
    let fetch = fetch::Fetch::load()?;
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut problem = fetch::problem_file(&fetch);
    let object = problem.as_object_mut().ok_or("the problem file is not an object")?;
    object.insert("fk".into(), fk::run(&fetch, 1000, &mut rng)?);
    object.insert("collision".into(), collision::run(&fetch, 400, &mut rng)?);
    let folder = std::env::temp_dir().join(format!("atamp-peer-agreement-{}", std::process::id()));
    std::fs::create_dir_all(&folder)?;
    let file = folder.join("robot.json");
    std::fs::write(&file, serde_json::to_string(&problem)?)?;

    let root = fetch::root();
    let python = root.join(".venv/bin/python");
    if !python.exists() {
        return Err(format!(
            "{} is missing: run `bash scripts/setup-torch.sh && bash scripts/install-robot-peers.sh`",
            python.display()
        )
        .into());
    }
    let output = Command::new(&python)
        .arg(root.join("bench/robot/peer.py"))
        .args(["--only", "fk,collision", "--check", "--problems"])
        .arg(&file)
        .current_dir(&root)
        .output()?;
    let _ = std::fs::remove_dir_all(&folder);
    let (stdout, stderr) = (String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr));
    assert!(output.status.success(), "peer.py --check failed:\n{stdout}\n{stderr}");
    // It compared what it says it compared.
    for expected in [
        "Forward kinematics against Pinocchio",
        "| Fetch at the cabinet | PyBullet | 200 | 0 |",
        "| Fetch at the table | coal | 200 | 0 |",
        "agreement: every check passed",
    ] {
        assert!(stdout.contains(expected), "no `{expected}` in:\n{stdout}");
    }
    Ok(())
}
