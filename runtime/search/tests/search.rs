//! The default search (lama-first) and eager GBFS on small tasks: plans are found, validate independently, are deterministic;
//! unsolvable tasks are proven so; derived facts and conditional effects are respected.

use std::time::Duration;

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{compile, MemorySources};
use atamp_search::{Limits, Outcome};

fn task(domain: &str, problem: &str) -> GroundTask {
    let mut sources = MemorySources::new();
    let roots = [sources.add("domain.pddl", domain), sources.add("problem.pddl", problem)];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    let program = compiled.program;
    ground(&program.domains[0], &program.problems[0])
}

fn fixture(path: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(path))
        .unwrap()
}

fn run(task: &GroundTask, search: &str) -> (Outcome, atamp_search::Statistics) {
    atamp_search::solve(task, search, &Limits::time(Duration::from_secs(30))).unwrap()
}

fn solve(task: &GroundTask) -> atamp_search::Plan {
    match run(task, "lama-first").0 {
        Outcome::Solved(plan) => plan,
        other => panic!("not solved: {other:?}"),
    }
}

fn validate(task: &GroundTask, plan: &atamp_search::Plan) -> f64 {
    let steps = atamp_validate::parse_plan(&plan.ipc_text(task)).unwrap();
    atamp_validate::validate(task, &steps).unwrap().cost
}

#[test]
fn every_fixture_is_solved_with_a_valid_plan() {
    for name in ["delivery", "elevator-adl", "towers"] {
        let task = task(
            &fixture(&format!("tests/fixtures/pddl/{name}/domain.pddl")),
            &fixture(&format!("tests/fixtures/pddl/{name}/p01.pddl")),
        );
        let plan = solve(&task);
        assert_eq!(validate(&task, &plan), plan.cost, "{name}");
        assert!(!plan.operators.is_empty(), "{name}");
    }
}

#[test]
fn search_is_deterministic() {
    let task = task(
        &fixture("tests/fixtures/pddl/delivery/domain.pddl"),
        &fixture("tests/fixtures/pddl/delivery/p01.pddl"),
    );
    for search in ["lama-first", "gbfs-ff", "astar(lmcut())"] {
        let first = run(&task, search);
        for _ in 0..3 {
            assert_eq!(run(&task, search), first, "{search}");
        }
    }
}

#[test]
fn exhausting_the_state_space_proves_unsolvability() {
    // Relaxed, p then q is reachable; really, `a` deletes p's only source.
    let task = task(
        "(define (domain d) (:predicates (s) (p) (q))
           (:action a :precondition (s) :effect (and (p) (not (s))))
           (:action b :precondition (and (s) (p)) :effect (q)))",
        "(define (problem x) (:domain d) (:init (s)) (:goal (q)))",
    );
    assert!(task.goal_relaxed_reachable);
    for search in ["lama-first", "gbfs-ff", "astar(blind())", "astar(lmcut())"] {
        assert_eq!(run(&task, search).0, Outcome::Unsolvable, "{search}");
    }
}

#[test]
fn derived_goals_are_reached_through_axioms() {
    let task = task(
        &fixture("tests/fixtures/pddl/towers/domain.pddl"),
        &fixture("tests/fixtures/pddl/towers/p01.pddl"),
    );
    let plan = solve(&task);
    // a is above c once a stands on c: 4 steps from b on a (unstack b, put b down, pick a, stack a on c).
    assert_eq!(plan.operators.len(), 4);
}

#[test]
fn conditional_effects_apply_only_when_their_condition_holds() {
    let task = task(
        "(define (domain d) (:predicates (on) (lit) (done))
           (:action switch :effect (on))
           (:action press :effect (when (on) (lit)))
           (:action finish :precondition (lit) :effect (done)))",
        "(define (problem x) (:domain d) (:goal (done)))",
    );
    let plan = solve(&task);
    let names: Vec<&str> = plan.operators.iter().map(|o| task.operators[*o as usize].name.as_str()).collect();
    assert_eq!(names, ["switch", "press", "finish"]);
}

#[test]
fn lazy_search_solves_the_fixtures_deterministically() {
    for name in ["delivery", "elevator-adl", "towers"] {
        let task = task(
            &fixture(&format!("tests/fixtures/pddl/{name}/domain.pddl")),
            &fixture(&format!("tests/fixtures/pddl/{name}/p01.pddl")),
        );
        let lazy = || run(&task, "lazy_gbfs(ff(), preferred=ff())");
        let (outcome, statistics) = lazy();
        let Outcome::Solved(plan) = &outcome else { panic!("{name}: {outcome:?}") };
        assert_eq!(validate(&task, plan), plan.cost, "{name}");
        // Lazy search evaluates each expanded state once, not each generated one.
        assert!(statistics.evaluated <= statistics.generated + 1, "{name}: {statistics:?}");
        assert_eq!(lazy(), (outcome, statistics), "{name}: not deterministic");
    }
}
