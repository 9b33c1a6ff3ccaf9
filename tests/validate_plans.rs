//! `atamp validate DOMAIN PLAN.ron`: a plan file of `atamp run` is re-checked from the domain and
//! the file alone (the recorded scene rebuilt, every task replayed), and a plan file tampered
//! with — a cost, a sampled pose, a start — is refused with the task and what is wrong.

mod support;

use std::path::Path;

use support::cli::{atamp, namo, namo_wall, scratch, text};

/// Plans `arguments` with `atamp run … --plan-file DIR/plan.ron` and returns the file's text.
fn planned(dir: &Path, arguments: &[&str]) -> String {
    let plan = dir.join("plan.ron");
    let mut all = vec!["run", "--plan-file", plan.to_str().unwrap()];
    all.extend_from_slice(arguments);
    let output = atamp(&all);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    std::fs::read_to_string(plan).unwrap()
}

fn validate(dir: &Path, name: &str, contents: &str) -> (Option<i32>, String, String) {
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    let output = atamp(&["validate", &namo(), path.to_str().unwrap()]);
    (output.status.code(), text(&output.stdout), text(&output.stderr))
}

#[test]
fn a_sequence_in_a_random_scene_validates_from_its_seed() {
    let dir = scratch("validate_plans", "random");
    let plans =
        planned(&dir, &[&namo(), "--sequence", "3", "--scene-seed", "3", "--seed", "1", "--candidates", "3"]);
    assert!(plans.contains("scene_seed: Some(3)"), "{plans}");
    let (code, stdout, stderr) = validate(&dir, "same.ron", &plans);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.starts_with("plan file valid: 3 tasks, cost "), "{stdout}");
    // Another scene seed: the first task no longer starts where the scene does.
    let moved = plans.replace("scene_seed: Some(3)", "scene_seed: Some(4)");
    let (code, _, stderr) = validate(&dir, "other-seed.ron", &moved);
    assert_eq!(code, Some(31), "{stderr}");
    assert!(
        stderr.contains("error[atamp::plan::invalid]: task 1")
            && stderr.contains("does not start where the scene starts"),
        "{stderr}"
    );
}

#[test]
fn a_fixed_scene_file_is_rebuilt_from_its_recorded_path() {
    let dir = scratch("validate_plans", "wall");
    let wall = namo_wall();
    let plans = planned(
        &dir,
        &[&namo(), "--task", "(reach b10)", "--scene", &wall, "--seed", "5", "--candidates", "4"],
    );
    assert!(plans.contains(&format!("scene_file: Some(\"{wall}\")")), "{plans}");
    let (code, stdout, stderr) = validate(&dir, "wall.ron", &plans);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("1 task, cost "), "{stdout}");

    // The task's cost written lower than its steps cost.
    let written = plans.lines().find(|l| l.trim_start().starts_with("cost: ")).unwrap();
    let indent = written.split("cost: ").next().unwrap();
    let cheaper = plans.replacen(written, &format!("{indent}cost: 1.0,"), 1);
    let (code, _, stderr) = validate(&dir, "cheaper.ron", &cheaper);
    assert_eq!(code, Some(31), "{stderr}");
    assert!(
        stderr.contains("error[atamp::plan::invalid]: task 1 `(reach b10)`: the steps cost 4")
            && stderr.contains("the plan says 1.000000"),
        "{stderr}"
    );

    // A block set down in the room's corner, inside the wall, not where the plan sampled it:
    // the replay re-certifies the sample and refuses it.
    let sampled = plans.lines().find(|l| l.contains("values: [(\"p\", [")).unwrap();
    let indent = sampled.split("values").next().unwrap();
    let cornered = plans.replacen(sampled, &format!("{indent}values: [(\"p\", [0.1, 0.1, 0.0])],"), 1);
    let (code, _, stderr) = validate(&dir, "cornered.ron", &cornered);
    assert_eq!(code, Some(31), "{stderr}");
    assert!(stderr.contains("error[atamp::plan::invalid]: task 1 `(reach b10)`"), "{stderr}");
}

#[test]
fn a_plan_file_of_another_version_or_not_a_plan_file_is_a_coded_error() {
    let dir = scratch("validate_plans", "version");
    let plans = planned(&dir, &[&namo(), "--task", "(reach b1)", "--scene-seed", "1", "--seed", "1"]);
    let old = plans.replacen("version: 3", "version: 2", 1);
    let (code, _, stderr) = validate(&dir, "old.ron", &old);
    assert_eq!(code, Some(30), "{stderr}");
    assert!(stderr.contains("error[atamp::validate::plan_file]") && stderr.contains("version 2"), "{stderr}");
    let (code, _, stderr) = validate(&dir, "junk.ron", "(not a plan file)");
    assert_eq!(code, Some(30), "{stderr}");
    assert!(stderr.contains("error[atamp::validate::plan_file]"), "{stderr}");
    // Two files that are not DOMAIN PLAN.ron: a usage error.
    let output = atamp(&["validate", &namo(), dir.join("plan.txt").to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output.stderr));
    assert!(text(&output.stderr).contains("atamp::validate::arguments"));
}
