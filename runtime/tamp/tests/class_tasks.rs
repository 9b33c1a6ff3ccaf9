//! Tasks over subsets of classes (`(visit ?cs - (subset-of red blue))`): one instance per
//! non-empty subset, read back from text in any order of its classes, and goals that
//! `(member-of ?b ?cs)` restricts to the subset's objects, planned and validated.

mod support;

use support::{fixed_start, Result, NAMO};

use atamp_tamp::load::compile_text;
use atamp_tamp::task::{ground_instance, instances, parse, TaskArgument};
use atamp_tamp::validate::validate;
use atamp_tamp::{Model, Options, Planner, Solve};

/// NAMO with two classes of blocks, and a task that visits every block of a set of classes.
fn classed_namo() -> Result<String> {
    let reach_task = "(:task (reach ?b - block)\n    :goal (reached ?b))";
    let visit_task = "(:task (visit ?cs - (subset-of red blue))\n    \
                      :goal (forall (?b - block) (imply (member-of ?b ?cs) (reached ?b))))";
    let text = NAMO.replace("block - movable", "red blue - block\n    block - movable");
    match text.contains(reach_task) {
        true => Ok(text.replace(reach_task, visit_task)),
        false => Err("NAMO's reach task is no longer written as this test expects".into()),
    }
}

/// Two red and two blue blocks along the walls, none in another's way.
const SCENE: &str = "(define (scene classes)
  (:domain namo)
  (:objects r1 r2 - red u1 u2 - blue)
  (:init
    (= (pose robot) (pose2 0.5 0.5 0)) (= (home robot) (pose2 0.5 0.5 0))
    (= (pose r1) (pose2 0.80 4.50 0)) (= (pose r2) (pose2 2.20 4.50 0))
    (= (pose u1) (pose2 4.50 0.90 0)) (= (pose u2) (pose2 4.50 2.30 0))))";

fn model() -> Result<Model> {
    let domain = classed_namo()?;
    let program = compile_text(&[("namo.atamp", &domain), ("classes.atamp", SCENE)])?;
    Ok(Model::new(&program, 1)?)
}

#[test]
fn a_subset_task_has_one_instance_per_non_empty_subset() -> Result {
    let model = model()?;
    let described: Vec<(String, f64)> =
        instances(&model)?.iter().map(|(instance, weight)| (instance.describe(&model), *weight)).collect();
    let expected = [("(visit (red))", 1.0), ("(visit (blue))", 1.0), ("(visit (red blue))", 1.0)];
    assert_eq!(described, expected.map(|(task, weight)| (task.to_string(), weight)));
    for (instance, _) in instances(&model)? {
        assert_eq!(parse(&model, &instance.describe(&model))?, instance, "read back as written");
        assert!(matches!(instance.arguments[..], [TaskArgument::Classes(_)]));
        assert_eq!(instance.first_object(), None);
    }
    Ok(())
}

#[test]
fn subsets_read_in_any_order_and_bad_ones_are_named() -> Result {
    let model = model()?;
    assert_eq!(parse(&model, "(visit (blue red))")?, parse(&model, "(visit (red blue))")?);
    assert_eq!(parse(&model, "visit red")?, parse(&model, "(visit (red))")?);
    let cases = [
        ("(visit (cup))", "`cup` is not one of the classes task `visit` ranges over"),
        ("(visit ())", "takes a non-empty set of classes"),
        ("(visit (red red))", "class `red` is given twice"),
        ("(visit (red)", "unbalanced parentheses"),
        ("(visit r1)", "`r1` is not one of the classes"),
    ];
    for (text, expected) in cases {
        let error = parse(&model, text).err().ok_or(format!("{text} was read"))?.to_string();
        assert!(error.contains(expected), "{text}: {error}");
    }
    Ok(())
}

#[test]
fn a_subset_task_visits_exactly_the_blocks_of_its_classes() -> Result {
    let model = model()?;
    let start = fixed_start(&model)?;
    let cases = [("(visit (red))", vec!["r1", "r2"]), ("(visit (red blue))", vec!["r1", "r2", "u1", "u2"])];
    for (task, blocks) in cases {
        let instance = parse(&model, task)?;
        let mut planner = Planner::new(&model, Options::default())?;
        let plan = match planner.solve(&start, &instance, 1)? {
            Solve::Plan(plan) => plan,
            Solve::NoPlan(report) => return Err(report.explain().join("\n").into()),
        };
        let mut reached: Vec<&str> =
            plan.steps.iter().filter_map(|step| step.action.strip_prefix("reach ")).collect();
        reached.sort_unstable();
        assert_eq!(reached, blocks, "{task}: {:?}", plan.steps.iter().map(|s| &s.action).collect::<Vec<_>>());
        let ground = ground_instance(&model, &instance)?;
        validate(&model, &ground, &plan, &Options::default().settings)?;
    }
    Ok(())
}
