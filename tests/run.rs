//! `atamp run` end to end: NAMO tasks and sequences, plan files byte-identical per seed, the SVG,
//! and the exit codes and reports of bad input and of tasks without a plan.

mod support;

use std::path::Path;

use support::cli::{atamp, cabinet, fetch, namo, namo_wall, text};

fn scratch(test: &str) -> std::path::PathBuf {
    support::cli::scratch("run", test)
}

#[test]
fn a_task_prints_its_plan_and_writes_the_same_bytes_for_the_same_seeds() {
    let dir = scratch("same_bytes");
    let run = |name: &str, seed: &str| {
        let plan = dir.join(name);
        let svg = dir.join(format!("{name}.svg"));
        let output = atamp(&[
            "run",
            &namo(),
            "--task",
            "(reach b10)",
            "--scene",
            &namo_wall(),
            "--seed",
            seed,
            "--candidates",
            "4",
            "--plan-file",
            plan.to_str().unwrap(),
            "--render",
            svg.to_str().unwrap(),
        ]);
        assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
        (text(&output.stdout), std::fs::read_to_string(plan).unwrap(), std::fs::read_to_string(svg).unwrap())
    };
    let (out, a, svg) = run("a.ron", "5");
    let (_, b, _) = run("b.ron", "5");
    let (_, c, _) = run("c.ron", "6");
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert!(out.starts_with("(reach b10): cost "), "{out}");
    assert!(out.contains("refinement found (in-way "), "{out}");
    assert!(out.contains("move-aside") && out.contains("4 of 4 candidates"), "{out}");
    assert!(a.starts_with("(\n  version: 3,"), "{a}");
    assert!(svg.starts_with("<svg") && svg.contains("polyline") && svg.contains(">b10<"), "{svg}");
}

#[test]
fn a_cabinet_sequence_plans_in_3_d_and_its_plan_file_validates() {
    let dir = scratch("cabinet_sequence");
    let (plan, svg) = (dir.join("plan.ron"), dir.join("plan.svg"));
    let run = atamp(&[
        "run",
        &cabinet(),
        "--sequence",
        "3",
        "--scene-seed",
        "3",
        "--seed",
        "1",
        "--candidates",
        "5",
        "--plan-file",
        plan.to_str().unwrap(),
        "--render",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    let out = text(&run.stdout);
    // Three tasks, each with a plan: loading and unloading moves items between the cabinet
    // and the table; a task whose items are where it wants them already costs nothing.
    let costs: Vec<&str> =
        out.lines().filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit())).collect();
    assert_eq!(costs.len(), 3, "{out}");
    assert!(
        !out.contains("no plan") && out.contains("average cost per task: ") && out.contains("over 3 tasks"),
        "{out}"
    );
    let written = std::fs::read_to_string(&plan).unwrap();
    assert!(
        written.contains("kind: Arm") && written.contains("pick ") && written.contains("place "),
        "{written}"
    );
    let drawn = std::fs::read_to_string(&svg).unwrap();
    assert!(drawn.starts_with("<svg") && drawn.contains(">cabinet<") && drawn.contains(">bowl1<"), "{drawn}");
    // Below the room, the cabinet and the table seen from it, items in their classes' colours
    // (mugs blue, bottles red, bowls green), the moved ones outlined in orange.
    assert!(drawn.contains(">cabinet from the room<") && drawn.contains(">table from the room<"), "{drawn}");
    for colour in ["#3b6fd8", "#d8443b", "#3ba55c"] {
        assert!(drawn.contains(&format!("fill=\"{colour}\"")), "no {colour} in {drawn}");
    }
    assert!(drawn.contains(r##"stroke="#e07b00" stroke-width="2.5""##), "{drawn}");
    // The plan file checks from nothing but the domain and the file, every motion in 3-D.
    let check = atamp(&["validate", &cabinet(), plan.to_str().unwrap()]);
    assert_eq!(check.status.code(), Some(0), "{}", text(&check.stderr));
    assert!(
        text(&check.stderr).contains("plan file valid: 3 tasks")
            || text(&check.stdout).contains("plan file valid: 3 tasks")
    );
}

/// `atamp run` of `tasks` in turn on the fixed scene in `domain`'s file `scene`, with `seed`,
/// `candidates` and `more`.
fn run_on_scene(
    domain: &str,
    scene: &str,
    tasks: &[&str],
    seed: &str,
    candidates: &str,
    more: &[&str],
) -> std::process::Output {
    let scene = Path::new(domain).join(scene).display().to_string();
    let mut arguments = vec!["run", domain, "--scene", &scene, "--seed", seed, "--candidates", candidates];
    tasks.iter().for_each(|task| arguments.extend_from_slice(&["--task", task]));
    arguments.extend_from_slice(more);
    atamp(&arguments)
}

/// `atamp run` of `task` on the cabinet's fixed front-and-back scene, seed 1, with `more`.
fn run_front_and_back(task: &str, candidates: &str, more: &[&str]) -> std::process::Output {
    run_on_scene(&cabinet(), "front-and-back.atamp", &[task], "1", candidates, more)
}

#[test]
fn the_cabinet_moves_the_item_in_front_before_picking_the_one_behind() {
    let output = run_front_and_back("(unload (mug))", "4", &[]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let out = text(&output.stdout);
    let step = |action: &str| out.find(action).unwrap_or_else(|| panic!("no `{action}` in:\n{out}"));
    assert!(out.contains("refinement found (obstructs bowl1 mug1 cabinet)"), "{out}");
    // The bowl, in front of the mug, is picked and set down elsewhere before the mug is picked.
    assert!(
        step("pick bowl1 cabinet") < step("place bowl1") && step("place bowl1") < step("pick mug1 cabinet"),
        "{out}"
    );
    assert!(step("pick mug1 cabinet") < step("place mug1 table"), "{out}");
    // Some candidates set the bowl down again where it blocks the mug, and run out of skeletons.
    assert!(out.contains("of 4 candidates found a plan") && !out.contains(" 0 of 4"), "{out}");
    // The whole plan, values and all: any change to what the cabinet plans shows here.
    insta::assert_snapshot!("cabinet_front_and_back_plan", out);
}

/// The spot a `place ITEM CONTAINER` step of `out` set the item down at, as printed.
fn placed_at(out: &str, item: &str, container: &str) -> Vec<f64> {
    let line = out.lines().find(|line| line.contains(&format!("place {item} {container}"))).unwrap();
    let values = &line[line.find("?p = (").unwrap() + 6..];
    values[..values.find(')').unwrap()].split(", ").map(|v| v.parse().unwrap()).collect()
}

#[test]
fn the_fetch_demonstration_loads_onto_the_shelf_where_the_back_red_stands() {
    // The demo's two tasks in turn, each plan validated: the upper shelf is full at its front,
    // so both cylinders loaded go onto the lower shelf (floor 0.42 m: a 15 cm cylinder's origin
    // 0.496 m up), where red2 stands at the back; then both reds go to the table.
    let dir = scratch("fetch_demo");
    let plan = dir.join("demo.ron");
    let output = run_fetch_demo("1", "2", &["--plan-file", plan.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let out = text(&output.stdout);
    assert!(out.contains("total cost over 2 tasks"), "{out}");
    for item in ["red1", "blue1"] {
        let spot = placed_at(&out, item, "cabinet");
        assert!((spot[2] - 0.496).abs() < 1e-3, "{item} at {spot:?}:\n{out}");
    }
    for item in ["red1", "red2"] {
        assert!(placed_at(&out, item, "table")[0] < -0.9, "{out}");
    }
    let check = atamp(&["validate", &fetch(), plan.to_str().unwrap()]);
    assert_eq!(check.status.code(), Some(0), "{}", text(&check.stderr));
}

/// `atamp run` of the Fetch demonstration's two tasks on its scene, with `seed`, `candidates` and
/// `more`.
fn run_fetch_demo(seed: &str, candidates: &str, more: &[&str]) -> std::process::Output {
    run_on_scene(&fetch(), "demo.atamp", &["(load (red blue))", "(unload (red))"], seed, candidates, more)
}

/// The demo's two tasks, seed 7, 20 candidates each, with `more`: the actions over both tasks
/// (every plan's steps) and the total cost.
fn fetch_demo(more: &[&str]) -> (usize, f64) {
    let output = run_fetch_demo("7", "20", more);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let out = text(&output.stdout);
    let actions = out
        .lines()
        .filter_map(|line| {
            line.split(", ").nth(1)?.strip_suffix(" steps").map(|n| n.parse::<usize>().unwrap())
        })
        .sum();
    let total = out.lines().find_map(|line| line.strip_prefix("total cost over 2 tasks: ")).unwrap();
    (actions, total.parse().unwrap())
}

#[test]
fn on_the_fetch_demonstration_anticipation_takes_fewer_actions_and_less_cost() {
    // With seed 7, Myopic's cheapest load sets blue1 down in front of red2, and unloading the
    // reds moves it first; with the committed estimator (`make fetch-model`), AntTAMP's load
    // leaves red2 clear.
    let model = Path::new(&fetch()).join("results/model.safetensors").display().to_string();
    let (myopic_actions, myopic_cost) = fetch_demo(&[]);
    let (anticipatory_actions, anticipatory_cost) = fetch_demo(&["--anticipatory", &model]);
    assert_eq!(myopic_actions, 18);
    assert!(anticipatory_actions < myopic_actions, "{anticipatory_actions} of {myopic_actions}");
    assert!(anticipatory_cost < myopic_cost - 30.0, "{anticipatory_cost} against {myopic_cost}");
}

/// The seconds of a ROS `Duration` or `Time` in a trajectory file: `{"sec", "nanosec"}`.
fn stamp_seconds(stamp: &serde_json::Value) -> f64 {
    stamp["sec"].as_f64().unwrap() + stamp["nanosec"].as_f64().unwrap() * 1e-9
}

#[test]
fn the_committed_fetch_results_hold_the_rows_the_issue_names_and_agree_with_their_trajectories() {
    // `make fetch-results` writes them; this reads what it committed.
    let domain = Path::new(&fetch()).to_path_buf();
    let report = std::fs::read_to_string(domain.join("RESULTS.md")).unwrap();
    let table =
        report.split("\n\n").find(|b| b.starts_with("| planner | actions | cost | execution s |\n")).unwrap();
    let rows: Vec<Vec<&str>> =
        table.lines().skip(2).map(|row| row.trim_matches('|').split('|').map(str::trim).collect()).collect();
    assert_eq!(rows.iter().map(|r| r[0]).collect::<Vec<_>>(), ["Myopic", "AntTAMP"], "{table}");
    for (row, slug) in rows.iter().zip(["myopic", "antamp"]) {
        let (cost, seconds) = (row[2], row[3]);
        assert!(cost.split('.').nth(1).is_some_and(|d| d.len() == 2), "{table}");
        assert!(seconds.split('.').nth(1).is_some_and(|d| d.len() == 1), "{table}");
        // The row's execution time is the trajectories' own: every task's last action's end.
        let file: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(domain.join(format!("results/{slug}.json"))).unwrap(),
        )
        .unwrap();
        assert_eq!(file["planner"], row[0]);
        let mut total = 0.0;
        let mut actions = 0;
        for task in file["tasks"].as_array().unwrap() {
            let list = task["actions"].as_array().unwrap();
            actions += list.len();
            let last = &list[list.len() - 1];
            let arm = last["arm"]["points"]
                .as_array()
                .and_then(|p| p.last())
                .map(|p| stamp_seconds(&p["time_from_start"]));
            let base = last["base"]["poses"]
                .as_array()
                .and_then(|p| p.last())
                .map(|p| stamp_seconds(&p["header"]["stamp"]));
            total += last["start"].as_f64().unwrap() + arm.or(base).unwrap_or(0.0);
        }
        assert_eq!(format!("{total:.1}"), seconds, "{slug}");
        assert_eq!(actions.to_string(), row[1], "{slug}");
        let page = std::fs::read_to_string(domain.join(format!("results/{slug}.html"))).unwrap();
        assert!(
            page.contains("id=\"atamp-plan\"") && !page.contains("The viewer bundle is missing"),
            "{slug}"
        );
    }
    let number = |r: usize, c: usize| rows[r][c].parse::<f64>().unwrap();
    for column in 1..=3 {
        assert!(
            number(1, column) < number(0, column),
            "AntTAMP not below Myopic in column {column}: {table}"
        );
    }
}

#[test]
fn a_trajectory_file_times_every_motion_within_the_urdf_limits_in_ros_shapes() {
    let dir = scratch("trajectory");
    let (json, plan) = (dir.join("plan.json"), dir.join("plan.ron"));
    let output = run_front_and_back(
        "(unload (bottle))",
        "2",
        &["--trajectory", json.to_str().unwrap(), "--plan-file", plan.to_str().unwrap()],
    );
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    // The plan's motions check collision-free at the validator's 1 cm, and the trajectories are
    // those motions' configurations, in order: consecutive points are the validated edges.
    let check = atamp(&["validate", &cabinet(), plan.to_str().unwrap()]);
    assert_eq!(check.status.code(), Some(0), "{}", text(&check.stderr));
    let planned =
        atamp_tamp::plan_file::PlanFile::from_ron(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    assert!(text(&output.stdout).contains("\nexecution "), "{}", text(&output.stdout));
    let file: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let keys = |value: &serde_json::Value| -> Vec<String> {
        value.as_object().unwrap().keys().cloned().collect::<Vec<_>>()
    };
    assert_eq!(file["planner"], "Myopic");
    let task = &file["tasks"][0];
    assert_eq!(task["task"], "(unload (bottle))");
    let actions = task["actions"].as_array().unwrap();
    let names: Vec<&str> = actions.iter().map(|a| a["action"].as_str().unwrap()).collect();
    assert_eq!(
        names,
        ["(move-to cabinet)", "(pick bottle1 cabinet)", "(move-to table)", "(place bottle1 table)"]
    );
    // Fetch's URDF velocity limits, by joint name.
    let urdf = std::fs::read_to_string(Path::new(&cabinet()).join("../fetch/fetch.urdf")).unwrap();
    let limit_attribute = |joint: &str, attribute: &str| -> Option<f64> {
        let at = urdf.find(&format!("<joint name=\"{joint}\"")).unwrap();
        let element = &urdf[at..at + urdf[at..].find("</joint>").unwrap()];
        let key = format!("{attribute}=\"");
        let value = &element[element.find("<limit")?..];
        let value = &value[value.find(&key)? + key.len()..];
        Some(value[..value.find('"').unwrap()].parse().unwrap())
    };
    let velocity_limit = |joint: &str| limit_attribute(joint, "velocity").unwrap();
    let mut previous_start = -1.0;
    for action in actions {
        let mut sorted = keys(action);
        sorted.sort();
        assert_eq!(sorted, ["action", "arm", "base", "start"]);
        let start = action["start"].as_f64().unwrap();
        assert!(start > previous_start, "{names:?}");
        previous_start = start;
        if let Some(base) = action["base"].as_object() {
            assert_eq!(base["header"]["frame_id"], "map");
            let poses = base["poses"].as_array().unwrap();
            assert!(poses.len() >= 2);
            for pose in poses {
                let q = &pose["pose"]["orientation"];
                let norm = ["x", "y", "z", "w"].iter().map(|k| q[k].as_f64().unwrap().powi(2)).sum::<f64>();
                assert!((norm - 1.0).abs() < 1e-9 && pose["pose"]["position"]["z"] == 0.0);
            }
            assert!(action["arm"].is_null());
            continue;
        }
        let arm = &action["arm"];
        assert_eq!(arm["header"]["frame_id"], "base_link");
        let joints: Vec<&str> =
            arm["joint_names"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        // The torso and the seven arm joints, then the fingers: a pick and a place both handle the bottle.
        assert_eq!(joints[0], "torso_lift_joint");
        assert_eq!(joints.len(), 10, "{joints:?}");
        assert!(joints[8..].iter().all(|j| j.contains("finger")), "{joints:?}");
        let points = arm["points"].as_array().unwrap();
        let mut last = -1.0;
        for point in points {
            let time = stamp_seconds(&point["time_from_start"]);
            assert!(time > last || (last < 0.0 && time == 0.0), "times must increase: {last} then {time}");
            last = time;
            for (joint, v) in joints.iter().zip(point["velocities"].as_array().unwrap()) {
                assert!(v.as_f64().unwrap().abs() <= velocity_limit(joint) + 1e-9, "{joint} at {v}");
            }
            // Within the URDF's position limits (continuous joints have none).
            for (joint, q) in joints.iter().zip(point["positions"].as_array().unwrap()) {
                let q = q.as_f64().unwrap();
                if let (Some(lower), Some(upper)) =
                    (limit_attribute(joint, "lower"), limit_attribute(joint, "upper"))
                {
                    assert!(
                        q >= lower - 1e-9 && q <= upper + 1e-9,
                        "{joint} at {q}, limits {lower}..{upper}"
                    );
                }
            }
        }
        // Each point lies on the plan's edges, in order (continuous joints the short way round).
        let step =
            planned.tasks[0].steps.iter().find(|s| format!("({})", s.action) == action["action"]).unwrap();
        let path = &step.motion.as_ref().unwrap().path;
        let wraps: Vec<bool> =
            joints[..path[0].len()].iter().map(|j| limit_attribute(j, "lower").is_none()).collect();
        let delta = |a: &[f64], b: &[f64]| -> Vec<f64> {
            let d = a.iter().zip(b).map(|(a, b)| b - a);
            d.zip(&wraps).map(|(d, w)| if *w { d.sin().atan2(d.cos()) } else { d }).collect()
        };
        let dot = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(a, b)| a * b).sum::<f64>();
        let mut edge = 0;
        for point in points {
            let q: Vec<f64> = point["positions"].as_array().unwrap()[..path[0].len()]
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            loop {
                let (a, b) = (&path[edge], &path[(edge + 1).min(path.len() - 1)]);
                let (along, whole) = (delta(a, &q), delta(a, b));
                let t =
                    if dot(&whole, &whole) > 0.0 { dot(&along, &whole) / dot(&whole, &whole) } else { 0.0 };
                let off: f64 = along.iter().zip(&whole).map(|(d, e)| (d - t * e).powi(2)).sum::<f64>().sqrt();
                if off < 1e-6 && (-1e-9..=1.0 + 1e-9).contains(&t) {
                    break;
                }
                edge += 1;
                assert!(edge < path.len(), "{}: a point off the plan's edges: {q:?}", action["action"]);
            }
        }
        assert!(
            edge + 2 >= path.len(),
            "{}: the trajectory stops at edge {edge} of {}",
            action["action"],
            path.len() - 1
        );
        // The fingers open and close once: at the grasp.
        let fingers: Vec<f64> = points.iter().map(|p| p["positions"][8].as_f64().unwrap()).collect();
        let changes = fingers.windows(2).filter(|w| w[0] != w[1]).count();
        assert_eq!(changes, 1, "{fingers:?}");
        let opens = fingers.first() < fingers.last();
        assert_eq!(opens, action["action"].as_str().unwrap().starts_with("(place"), "{fingers:?}");
        // Rest at both ends.
        for end in [&points[0], &points[points.len() - 1]] {
            assert!(end["velocities"].as_array().unwrap().iter().all(|v| v == 0.0));
        }
    }
}

#[test]
fn a_sequence_prints_each_task_and_the_average() {
    let output =
        atamp(&["run", &namo(), "--sequence", "4", "--scene-seed", "2", "--seed", "1", "--candidates", "3"]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let out = text(&output.stdout);
    let tasks = out.lines().filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit())).count();
    assert_eq!(tasks, 4, "{out}");
    assert!(out.contains("average cost per task: "), "{out}");
}

#[test]
fn given_tasks_are_solved_in_order_each_from_where_the_last_ended() {
    let dir = scratch("given_tasks");
    let plan = dir.join("plan.ron");
    let run = |tasks: &[&str], plan: &Path| {
        let mut arguments = vec!["run".to_string(), namo(), "--scene".to_string(), namo_wall()];
        for task in tasks {
            arguments.extend(["--task".to_string(), task.to_string()]);
        }
        arguments.extend(
            ["--seed", "5", "--candidates", "3", "--plan-file", plan.to_str().unwrap()].map(String::from),
        );
        atamp(&arguments.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let output = run(&["(reach b10)", "(reach b3)"], &plan);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let out = text(&output.stdout);
    let (first, second) = (out.find("(reach b10): cost ").unwrap(), out.find("(reach b3): cost ").unwrap());
    assert!(first < second && out.contains("total cost over 2 tasks: "), "{out}");
    // The second task starts where the first one's plan left the scene.
    let file = atamp_tamp::plan_file::PlanFile::from_ron(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    assert_eq!(file.tasks.len(), 2);
    assert_eq!(file.tasks[1].start, file.tasks[0].end);
    assert_ne!(file.tasks[0].start, file.tasks[0].end, "the first task moves blocks out of the wall");
    // The first task alone plans as a lone `--task` does, with the same seed.
    let alone = dir.join("alone.ron");
    assert_eq!(run(&["(reach b10)"], &alone).status.code(), Some(0));
    let alone = atamp_tamp::plan_file::PlanFile::from_ron(&std::fs::read_to_string(&alone).unwrap()).unwrap();
    assert_eq!(alone.tasks[0], file.tasks[0]);
    // Every task is read before any is solved: a bad second one fails before the first plans.
    let output = run(&["(reach b10)", "(reach b11)"], &dir.join("bad.ron"));
    assert_eq!(output.status.code(), Some(30));
    assert!(text(&output.stdout).is_empty(), "{}", text(&output.stdout));
    assert!(text(&output.stderr).contains("no object `b11`"), "{}", text(&output.stderr));
}

#[test]
fn bad_tasks_and_scenes_exit_thirty_with_a_help_line() {
    for (task, expected) in
        [("(reach b11)", "no object `b11`"), ("(fly b1)", "no task `fly`"), ("(reach)", "takes 1 arguments")]
    {
        let output = atamp(&["run", &namo(), "--task", task]);
        assert_eq!(output.status.code(), Some(30), "{task}");
        let err = text(&output.stderr);
        assert!(
            err.contains("error[atamp::run::task]") && err.contains(expected) && err.contains("help: "),
            "{err}"
        );
    }
    let dir = scratch("overlap");
    let scene = dir.join("overlap.atamp");
    std::fs::write(
        &scene,
        "(define (scene stacked) (:domain namo) (:objects b1 b2 - block)\n  (:init (= (pose robot) (pose2 0.5 0.5 0)) (= (home robot) (pose2 0.5 0.5 0))\n    (= (pose b1) (pose2 2 2 0)) (= (pose b2) (pose2 2.2 2 0))))\n",
    )
    .unwrap();
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", scene.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let err = text(&output.stderr);
    assert!(err.contains("error[atamp::run::overlap]") && err.contains("`b1` and `b2`"), "{err}");
    let output = atamp(&["run", "no/such/domain", "--task", "(reach b1)"]);
    assert_eq!(output.status.code(), Some(30));
}

#[test]
fn a_task_without_a_plan_exits_twelve_with_the_report() {
    let dir = scratch("no_plan");
    let domain = std::fs::read_to_string(Path::new(&namo()).join("namo.atamp"))
        .unwrap()
        .replace("(:region floor (rect 0.4 0.4 4.6 4.6))", "(:region floor (rect 2.45 0.5 2.55 4.5))");
    std::fs::create_dir_all(dir.join("namo")).unwrap();
    std::fs::write(dir.join("namo/namo.atamp"), domain).unwrap();
    let output =
        atamp(&["run", dir.join("namo").to_str().unwrap(), "--task", "(reach b10)", "--scene", &namo_wall()]);
    assert_eq!(output.status.code(), Some(12));
    let err = text(&output.stderr);
    assert!(err.contains("error[atamp::run::no_plan]: no plan for (reach b10)"), "{err}");
    assert!(err.contains("samplers exhausted: clear-spot") && err.contains("help: the samplers"), "{err}");
}

#[test]
fn a_scene_is_chosen_by_one_rule_with_no_silent_fallback() {
    let dir = scratch("scene_rule");
    // A file of two scenes names both and is refused.
    let two = dir.join("two.atamp");
    let open = std::fs::read_to_string(Path::new(&namo()).join("open.atamp")).unwrap();
    let wall = std::fs::read_to_string(namo_wall()).unwrap();
    std::fs::write(&two, format!("{open}\n{wall}")).unwrap();
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", two.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(30));
    let err = text(&output.stderr);
    assert!(
        err.contains("error[atamp::run::no_scene]") && err.contains("2 scenes of domain `namo`"),
        "{err}"
    );
    assert!(
        err.contains("`namo-open`, `namo-wall`")
            && err.contains("help: choose one with `--scene-name namo-open`, or keep one scene per file"),
        "{err}"
    );
    // A file with no scene of the domain says what it holds.
    let none = dir.join("none.atamp");
    std::fs::write(
        &none,
        "(define (tasks extra) (:domain namo) (:task (reach ?b - block) :goal (reached ?b)))\n",
    )
    .unwrap();
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", none.to_str().unwrap()]);
    let err = text(&output.stderr);
    assert!(err.contains("holds no scene of domain `namo`") && err.contains("tasks `extra`"), "{err}");
    // Without `--scene`, a domain of several fixed scenes and none generated is an error too.
    let domain = std::fs::read_to_string(Path::new(&namo()).join("namo.atamp")).unwrap();
    let (start, end) =
        (domain.find("(define (scene namo-random)").unwrap(), domain.find("(define (tasks").unwrap());
    let fixed = format!("{}{}\n{open}\n{wall}", &domain[..start], &domain[end..]);
    std::fs::create_dir_all(dir.join("namo")).unwrap();
    std::fs::write(dir.join("namo/namo.atamp"), fixed).unwrap();
    let output = atamp(&["run", dir.join("namo").to_str().unwrap(), "--task", "(reach b1)"]);
    assert_eq!(output.status.code(), Some(30), "{}", text(&output.stderr));
    let err = text(&output.stderr);
    assert!(err.contains("2 fixed scenes and no generated one"), "{err}");
    assert!(err.contains("help: choose one with `--scene-name namo-open`"), "{err}");
    // `--scene-name` chooses among them.
    let output = atamp(&[
        "run",
        dir.join("namo").to_str().unwrap(),
        "--task",
        "(reach b99)",
        "--scene-name",
        "NAMO-WALL",
    ]);
    let err = text(&output.stderr);
    assert!(err.contains("error[atamp::run::task]") && err.contains("no object `b99`"), "{err}");
}

/// The scene a plan file says the run started from, and its scene seed.
fn planned_scene(arguments: &[&str], plan: &Path) -> (String, String) {
    let mut all = arguments.to_vec();
    all.extend(["--task", "(reach b1)", "--plan-file", plan.to_str().unwrap()]);
    let output = atamp(&all);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let file = std::fs::read_to_string(plan).unwrap();
    let field = |name: &str| {
        let line = file.lines().find(|l| l.trim_start().starts_with(name)).unwrap();
        line.trim().trim_start_matches(name).trim_end_matches(',').trim().to_string()
    };
    (field("scene:"), field("scene_seed:"))
}

#[test]
fn scene_name_picks_a_scene_of_the_file_or_of_the_domain() {
    let dir = scratch("scene_name");
    let open = std::fs::read_to_string(Path::new(&namo()).join("open.atamp")).unwrap();
    let wall = std::fs::read_to_string(namo_wall()).unwrap();
    let two = dir.join("two.atamp");
    std::fs::write(&two, format!("{open}\n{wall}")).unwrap();
    let two = two.to_str().unwrap();
    let plan = dir.join("plan.ron");
    let scene = planned_scene(&["run", &namo(), "--scene", two, "--scene-name", "namo-open"], &plan);
    assert_eq!(scene, ("\"namo-open\"".into(), "None".into()));
    // Without `--scene`, among the domain's own scenes.
    let scene = planned_scene(&["run", &namo(), "--scene-name", "namo-random", "--scene-seed", "3"], &plan);
    assert_eq!(scene, ("\"namo-random\"".into(), "Some(3)".into()));
    // An unknown name lists the scenes there, with the nearest.
    for (arguments, listed, nearest) in [
        (vec!["--scene", two, "--scene-name", "namo-wal"], "`namo-open`, `namo-wall`", "namo-wall"),
        (vec!["--scene-name", "namo-randon"], "`namo-random`", "namo-random"),
    ] {
        let domain = namo();
        let mut all = vec!["run", domain.as_str(), "--task", "(reach b1)"];
        all.extend(arguments);
        let output = atamp(&all);
        let err = text(&output.stderr);
        assert_eq!(output.status.code(), Some(30), "{err}");
        assert!(err.contains("error[atamp::run::unknown_scene]") && err.contains(listed), "{err}");
        assert!(err.contains(&format!("help: did you mean `{nearest}`?")), "{err}");
    }
    // A name far from every scene's gets one to copy.
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", two, "--scene-name", "kitchen"]);
    let err = text(&output.stderr);
    assert!(
        err.contains("has no scene `kitchen`")
            && err.contains("help: give one of them: `--scene-name namo-open`"),
        "{err}"
    );
    // `prepare` chooses its scene the same way, before it reads the model.
    let model = dir.join("empty.safetensors");
    std::fs::write(&model, "").unwrap();
    let output = atamp(&[
        "prepare",
        &namo(),
        "--model",
        model.to_str().unwrap(),
        "--scene",
        two,
        "--scene-name",
        "namo-wal",
    ]);
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{err}");
    assert!(
        err.contains("error[atamp::prepare::unknown_scene]") && err.contains("did you mean `namo-wall`?"),
        "{err}"
    );
}

#[test]
fn a_scene_file_never_stands_for_the_domains_scene_of_the_same_name() {
    let dir = scratch("same_name");
    let open = std::fs::read_to_string(Path::new(&namo()).join("open.atamp")).unwrap();
    // Another domain's scene named like the domain's own generated one: no scene of the domain.
    let other = dir.join("other.atamp");
    std::fs::write(
        &other,
        open.replace("namo-open", "namo-random").replace("(:domain namo)", "(:domain cabinet)"),
    )
    .unwrap();
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", other.to_str().unwrap()]);
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{err}");
    assert!(
        err.contains("error[atamp::run::no_scene]")
            && err.contains("holds no scene of domain `namo`: it defines scene `namo-random`"),
        "{err}"
    );
    // A fixed scene of the domain named like its generated one: the file's is the one started from.
    let fixed = dir.join("fixed.atamp");
    std::fs::write(&fixed, open.replace("namo-open", "namo-random")).unwrap();
    let scene = planned_scene(&["run", &namo(), "--scene", fixed.to_str().unwrap()], &dir.join("plan.ron"));
    assert_eq!(scene, ("\"namo-random\"".into(), "None".into()));
}

#[test]
fn a_placement_of_zero_attempts_draws_once_and_says_so() {
    let dir = scratch("attempts");
    let scene = dir.join("stacked.atamp");
    // Every draw puts the block on the robot, so no draw certifies.
    std::fs::write(
        &scene,
        "(define (scene stacked) (:domain namo) (:objects b1 - block)\n  (:init (= (pose robot) (pose2 0.5 0.5 0)) (= (home robot) (pose2 0.5 0.5 0)))\n  (:place (?b - block) :state (pose ?b) :draw (pose2 0.5 0.5 0)\n    :certifies (std/collision-free ?b (pose ?b)) :attempts 0))\n",
    )
    .unwrap();
    let output = atamp(&["run", &namo(), "--task", "(reach b1)", "--scene", scene.to_str().unwrap()]);
    let err = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{err}");
    assert!(
        err.contains("error[atamp::run::model]: scene `stacked`: no draw for b1 certified in 1 attempt\n"),
        "{err}"
    );
}
