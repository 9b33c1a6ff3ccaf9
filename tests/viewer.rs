//! The 3-D viewer's page in headless Chromium (Debian's `chromium`, driven by `playwright-core`
//! from `viewer/`, both installed by `make viewer` and `scripts/install-viewer.sh`): it loads
//! offline, fetching nothing, says it is ready, and at the plan's start and end its gripper,
//! placed by urdf-loader's kinematics from the shipped URDF, stands within 1 mm of where atamp's
//! own forward kinematics puts it for the same joints; the picture changes between the two.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;

use atamp_geometry::pose3;
use atamp_robot::{load_urdf, Chain, PackageMap};
use serde_json::Value;
use support::cli::{atamp, cabinet, fetch, scratch, text};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// What `viewer/test/probe.mjs` saw of `page`, screenshots written under `out`.
fn probe(page: &Path, out: &Path) -> Value {
    let probe = root().join("viewer/test/probe.mjs");
    assert!(
        root().join("viewer/node_modules/playwright-core").is_dir(),
        "the viewer's npm packages are missing: run `make viewer` (Node 20 and npm), and install \
         Chromium with `scripts/install-viewer.sh`"
    );
    let output = Command::new("node").arg(&probe).arg(page).arg(out).output().expect("node runs");
    assert!(output.status.success(), "the probe failed:\n{}{}", text(&output.stdout), text(&output.stderr));
    serde_json::from_str(text(&output.stdout).trim()).unwrap()
}

/// Atamp's forward kinematics of the gripper frame: the base at `base` (x, y, yaw), the arm's
/// joints as the trajectory names them.
fn gripper_position(base: [f64; 3], names: &[&str], positions: &[f64]) -> [f64; 3] {
    let model = load_urdf(&root().join("domains/fetch/fetch.urdf"), &PackageMap::default()).unwrap();
    let chain = Chain::new(&model, "base_link", "gripper_link").unwrap();
    let q: Vec<f64> = chain
        .joint_names(&model)
        .iter()
        .map(|joint| positions[names.iter().position(|n| n == joint).unwrap()])
        .collect();
    let tip = pose3(base[0], base[1], 0.0, 0.0, 0.0, base[2]) * chain.tip_pose(&model, &q).unwrap();
    let t = tip.translation.vector;
    [t.x, t.y, t.z]
}

/// The base's pose and the arm's joints the trajectory file gives at the plan's start (`first`)
/// or end: the first or last pose of the first or last base motion, and the first or last point
/// of the first or last arm motion.
fn configuration(file: &Value, first: bool) -> ([f64; 3], Vec<String>, Vec<f64>) {
    let mut actions: Vec<&Value> =
        file["tasks"].as_array().unwrap().iter().flat_map(|t| t["actions"].as_array().unwrap()).collect();
    if !first {
        actions.reverse();
    }
    let pick = |list: &Vec<Value>| if first { list[0].clone() } else { list[list.len() - 1].clone() };
    let base = actions.iter().find_map(|a| a["base"]["poses"].as_array()).map(pick).unwrap();
    let (p, o) = (&base["pose"]["position"], &base["pose"]["orientation"]);
    let yaw = 2.0 * o["z"].as_f64().unwrap().atan2(o["w"].as_f64().unwrap());
    let arm = actions.iter().find(|a| a["arm"].is_object()).unwrap();
    let names = arm["arm"]["joint_names"].as_array().unwrap().iter().map(|n| n.as_str().unwrap().to_string());
    let point = pick(arm["arm"]["points"].as_array().unwrap());
    let positions = point["positions"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    ([p["x"].as_f64().unwrap(), p["y"].as_f64().unwrap(), yaw], names.collect(), positions)
}

/// Plans `tasks` on `scene` of `domain` (seed 7, 4 candidates a task), writes the page and the
/// trajectories into `dir`, opens the page and checks it: loaded offline, fetching nothing, no
/// page error; the gripper at the start and end where atamp's kinematics put it; the first and
/// last actions shown; two different pictures. Returns what the probe saw.
fn play_and_check(dir: &Path, domain: &str, scene: &str, tasks: &[&str]) -> Value {
    let (page, json) = (dir.join("plan.html"), dir.join("plan.json"));
    let scene = Path::new(domain).join(scene).display().to_string();
    let mut arguments = vec!["run", domain, "--scene", &scene, "--seed", "7", "--candidates", "4"];
    tasks.iter().for_each(|task| arguments.extend_from_slice(&["--task", task]));
    arguments.extend_from_slice(&[
        "--render",
        page.to_str().unwrap(),
        "--trajectory",
        json.to_str().unwrap(),
    ]);
    let output = atamp(&arguments);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(!html.contains("The viewer bundle is missing"), "atamp was built before `make viewer`");
    assert!(html.contains(r#"<robot name=\"fetch\">"#), "the page holds no URDF");

    let seen = probe(&page, dir);
    assert_eq!(seen["errors"], Value::Array(vec![]), "{seen}");
    assert_eq!(seen["requests"], Value::Array(vec![]), "the page fetched files: {seen}");
    let file: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    for (which, first) in [("start", true), ("end", false)] {
        let (base, names, positions) = configuration(&file, first);
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let expected = gripper_position(base, &names, &positions);
        let shown: Vec<f64> =
            seen[which]["tip"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        let error = (0..3).map(|k| (shown[k] - expected[k]).powi(2)).sum::<f64>().sqrt();
        assert!(
            error < 1e-3,
            "{which}: the page's gripper at {shown:?}, atamp's at {expected:?} ({error} m)"
        );
    }
    let actions: Vec<&Value> =
        file["tasks"].as_array().unwrap().iter().flat_map(|t| t["actions"].as_array().unwrap()).collect();
    assert_eq!(seen["start"]["action"], actions[0]["action"], "{seen}");
    assert_eq!(seen["end"]["action"], actions[actions.len() - 1]["action"], "{seen}");
    let last_task = tasks[tasks.len() - 1];
    assert!(seen["end"]["label"].as_str().unwrap().contains(last_task), "{seen}");

    let start = std::fs::read(dir.join("start.png")).unwrap();
    let end = std::fs::read(dir.join("end.png")).unwrap();
    assert!(start.starts_with(b"\x89PNG") && end.starts_with(b"\x89PNG"));
    assert_ne!(start, end, "the picture is the same at the start and the end");
    seen
}

#[test]
fn the_viewer_plays_the_fetch_demonstration_where_atamps_kinematics_put_the_gripper() {
    let dir = scratch("viewer", "fetch");
    let seen = play_and_check(&dir, &fetch(), "demo.atamp", &["(load (red blue))", "(unload (red))"]);
    assert_eq!(seen["start"]["action"], "(move-to table)", "{seen}");
    assert!(seen["duration"].as_f64().unwrap() > 60.0, "{seen}");
    // `make viewer-screenshot` keeps the book's picture of the viewer the one this test takes.
    if let Some(path) = std::env::var_os("ATAMP_VIEWER_SCREENSHOT") {
        std::fs::copy(dir.join("end.png"), root().join(path)).unwrap();
    }
}

#[test]
fn the_viewer_is_generic_cabinet_plans_play_in_it_too() {
    let dir = scratch("viewer", "cabinet");
    play_and_check(&dir, &cabinet(), "front-and-back.atamp", &["(unload (bottle))", "(load (mug))"]);
}

#[test]
fn a_planar_domain_is_drawn_from_above_not_played() {
    let dir = scratch("viewer", "planar");
    let page = dir.join("namo.html");
    let output =
        atamp(&["run", &support::cli::namo(), "--task", "(reach b1)", "--render", page.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30), "{}", text(&output.stderr));
    let stderr = text(&output.stderr);
    assert!(stderr.contains("atamp::run::planar_viewer") && stderr.contains("--render FILE.svg"), "{stderr}");
    assert!(!page.exists());
}

#[test]
fn every_link_of_the_shipped_urdf_is_drawn_as_the_primitive_atamp_checks() {
    // urdf-loader draws visuals, atamp checks collisions: the two must be the same primitives.
    let urdf = std::fs::read_to_string(root().join("domains/fetch/fetch.urdf")).unwrap();
    let inner = |link: &str, element: &str| -> String {
        let open = format!("<{element}>");
        let close = format!("</{element}>");
        link.find(&open)
            .map(|at| link[at + open.len()..at + link[at..].find(&close).unwrap()].to_string())
            .unwrap()
    };
    let links: Vec<&str> =
        urdf.split("<link ").skip(1).map(|l| &l[..l.find("</link>").unwrap_or(l.len())]).collect();
    assert!(links.len() >= 15, "{} links", links.len());
    for link in links.iter().filter(|l| l.contains("<collision>")) {
        assert_eq!(inner(link, "visual"), inner(link, "collision"), "in <link {link}");
    }
}
