//! Costs that come out negative or not finite are refused, by `plan` once grounding computes
//! them and by `run` once refinement does, with a coded error naming the action and the value;
//! no plan is printed with a cost of −3, `NaN` or `inf`.

mod support;

use support::cli::{atamp, scratch, text};

const DOMAIN: &str = "(define (domain d)
  (:requirements :strips :action-costs)
  (:predicates (p) (q))
  (:functions (total-cost) - number (w))
  (:action a :parameters () :precondition (p) :effect (and (q) (increase (total-cost) COST))))
";

const PROBLEM: &str = "(define (problem p) (:domain d)
  (:init (p) (= (total-cost) 0) (= (w) WEIGHT))
  (:goal (q)) (:metric minimize (total-cost)))
";

fn plan(test: &str, cost: &str, weight: &str) -> (Option<i32>, String, String) {
    let dir = scratch("costs", test);
    std::fs::write(dir.join("d.pddl"), DOMAIN.replace("COST", cost)).unwrap();
    std::fs::write(dir.join("p.pddl"), PROBLEM.replace("WEIGHT", weight)).unwrap();
    let output = atamp(&["plan", dir.join("d.pddl").to_str().unwrap(), dir.join("p.pddl").to_str().unwrap()]);
    (output.status.code(), text(&output.stdout), text(&output.stderr))
}

#[test]
fn plan_refuses_a_negative_cost_from_the_initial_values() {
    let (code, stdout, stderr) = plan("negative", "(w)", "-3");
    assert_eq!(code, Some(30), "{stdout}{stderr}");
    assert!(stderr.contains("error[atamp::plan::bad_cost]: `a` costs -3"), "{stderr}");
    assert!(!stdout.contains("(a)"), "a plan was printed: {stdout}");
}

#[test]
fn plan_refuses_infinite_costs_from_overflow_and_division_by_zero() {
    for (test, cost, weight) in [("overflow", "(* (w) 10)", "1e308"), ("division", "(/ 1 0)", "1")] {
        let (code, stdout, stderr) = plan(test, cost, weight);
        assert_eq!(code, Some(30), "{test}: {stdout}{stderr}");
        assert!(stderr.contains("error[atamp::plan::bad_cost]: `a` costs inf"), "{test}: {stderr}");
    }
    // A well-behaved cost still plans.
    let (code, stdout, _) = plan("fine", "(w)", "2");
    assert_eq!(code, Some(0));
    assert!(stdout.contains("cost = 2"), "{stdout}");
}

#[test]
fn run_refuses_a_cost_that_refinement_computes_below_zero() {
    let dir = scratch("costs", "run");
    let namo = std::fs::read_to_string(support::cli::namo() + "/namo.atamp").unwrap();
    let reach = "    :motion (std/base-visit robot ?b (home robot))\n    :cost (std/path-length)))";
    assert!(namo.contains(reach));
    let negative = namo.replace(reach, &reach.replace("(std/path-length)", "(- (std/path-length) 100)"));
    std::fs::write(dir.join("namo.atamp"), negative).unwrap();
    let output =
        atamp(&["run", dir.join("namo.atamp").to_str().unwrap(), "--task", "(reach b1)", "--seed", "1"]);
    let stderr = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{stderr}");
    assert!(stderr.contains("error[atamp::run::bad_cost]: `reach b1` costs -"), "{stderr}");
    assert!(stderr.contains("help: check the action's `:cost`"), "{stderr}");
}
