//! `atamp run` end to end: NAMO tasks and sequences, plan files byte-identical per seed, the SVG,
//! and the exit codes and reports of bad input and of tasks without a plan.

mod support;

use std::path::Path;

use support::cli::{atamp, cabinet, namo, namo_wall, text};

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

#[test]
fn the_cabinet_moves_the_item_in_front_before_picking_the_one_behind() {
    let scene = Path::new(&cabinet()).join("front-and-back.atamp").display().to_string();
    let output = atamp(&[
        "run",
        &cabinet(),
        "--scene",
        &scene,
        "--task",
        "(unload (mug))",
        "--seed",
        "1",
        "--candidates",
        "4",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let out = text(&output.stdout);
    let step = |action: &str| out.find(action).unwrap_or_else(|| panic!("no `{action}` in:\n{out}"));
    assert!(out.contains("refinement found (obstructs bowl1 mug1)"), "{out}");
    // The bowl, in front of the mug, is picked and set down elsewhere before the mug is picked.
    assert!(
        step("pick bowl1 cabinet") < step("place bowl1") && step("place bowl1") < step("pick mug1 cabinet"),
        "{out}"
    );
    assert!(step("pick mug1 cabinet") < step("place mug1 table"), "{out}");
    assert!(out.contains("4 of 4 candidates found a plan"), "{out}");
    // The whole plan, values and all: any change to what the cabinet plans shows here.
    insta::assert_snapshot!("cabinet_front_and_back_plan", out);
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
