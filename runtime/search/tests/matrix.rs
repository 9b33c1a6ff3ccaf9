//! The configuration matrix: every engine with every heuristic on the fixtures. Admissible
//! configurations must return the known optimal costs (worked out by hand below); every plan
//! must validate independently.

use std::time::Duration;

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{compile, MemorySources};
use atamp_search::heuristic::{Blind, FfHeuristic, GoalCount, HMax, Heuristic};
use atamp_search::{astar, greedy_best_first, lazy_greedy_best_first, Outcome, Plan};

fn fixture_task(name: &str) -> GroundTask {
    let read = |file: &str| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/fixtures/pddl")
            .join(name)
            .join(file);
        std::fs::read_to_string(path).unwrap()
    };
    let mut sources = MemorySources::new();
    let roots =
        [sources.add("domain.pddl", &read("domain.pddl")), sources.add("p01.pddl", &read("p01.pddl"))];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    ground(&compiled.program.domains[0], &compiled.program.problems[0])
}

/// Optimal costs: delivery, drive hq-a (4), load p1, drive a-b (2), load p2, drive b-hq (5), two
/// unloads = 15; elevator, three stops (origins and destinations) and two moves = 5; towers,
/// unstack b, put it down, pick up a, stack it on c = 4.
const OPTIMAL: &[(&str, f64)] = &[("delivery", 15.0), ("elevator-adl", 5.0), ("towers", 4.0)];

fn solved(name: &str, config: &str, outcome: Outcome) -> Plan {
    match outcome {
        Outcome::Solved(plan) => plan,
        other => panic!("{name} with {config}: {other:?}"),
    }
}

fn valid_cost(task: &GroundTask, plan: &Plan) -> f64 {
    atamp_validate::validate(task, &atamp_validate::parse_plan(&plan.ipc_text(task)).unwrap()).unwrap().cost
}

#[test]
fn admissible_configurations_find_optimal_costs() {
    let limit = Duration::from_secs(60);
    for (name, optimal) in OPTIMAL {
        let task = fixture_task(name);
        let heuristics: [(&str, Box<dyn Heuristic>); 2] =
            [("astar(blind())", Box::new(Blind)), ("astar(hmax())", Box::new(HMax::new(&task)))];
        for (config, heuristic) in heuristics {
            let plan = solved(name, config, astar(&task, heuristic.as_ref(), limit).0);
            assert_eq!(plan.cost, *optimal, "{name} with {config}");
            assert_eq!(valid_cost(&task, &plan), plan.cost, "{name} with {config}");
        }
    }
}

#[test]
fn h_max_never_overestimates_at_the_initial_state() {
    for (name, optimal) in OPTIMAL {
        let task = fixture_task(name);
        let search = atamp_search::SearchTask::new(&task);
        let h = HMax::new(&task).value(&search.initial_state()).unwrap();
        assert!(h <= *optimal, "{name}: h_max {h} > optimal {optimal}");
        assert!(h > 0.0, "{name}: h_max is 0 off the goal");
    }
}

#[test]
fn every_engine_and_heuristic_returns_valid_plans() {
    let limit = Duration::from_secs(60);
    for (name, optimal) in OPTIMAL {
        let task = fixture_task(name);
        let heuristics: [(&str, Box<dyn Heuristic>); 3] = [
            ("goal_count()", Box::new(GoalCount::new(&task))),
            ("hmax()", Box::new(HMax::new(&task))),
            ("ff()", Box::new(FfHeuristic::new(&task))),
        ];
        for (config, heuristic) in heuristics {
            // A* with an inadmissible heuristic still returns a valid plan, at least optimal cost.
            let plan = solved(name, config, astar(&task, heuristic.as_ref(), limit).0);
            assert!(plan.cost >= *optimal, "{name} with astar({config})");
            assert_eq!(valid_cost(&task, &plan), plan.cost, "{name} with astar({config})");
        }
        for (config, outcome) in [
            ("eager_gbfs(ff())", greedy_best_first(&task, limit).0),
            ("lazy_gbfs(ff())", lazy_greedy_best_first(&task, limit).0),
        ] {
            let plan = solved(name, config, outcome);
            assert!(plan.cost >= *optimal, "{name} with {config}");
            assert_eq!(valid_cost(&task, &plan), plan.cost, "{name} with {config}");
        }
    }
}

#[test]
fn astar_is_deterministic() {
    let task = fixture_task("delivery");
    let heuristic = HMax::new(&task);
    let first = astar(&task, &heuristic, Duration::from_secs(60));
    for _ in 0..3 {
        assert_eq!(astar(&task, &heuristic, Duration::from_secs(60)), first);
    }
}
