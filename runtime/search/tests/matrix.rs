//! The configuration matrix: every engine with every heuristic on the fixtures (one with
//! conditional effects, one with axioms). Admissible configurations must return the known
//! optimal costs (worked out by hand below); every plan must validate independently.

use std::time::Duration;

mod support;

use support::fixture_task;

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{compile, MemorySources};

use atamp_search::heuristic::{LmCut, RelaxedCost};
use atamp_search::{Evaluator, Limits, Outcome, Plan, SearchTask};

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

/// Every engine, with `{h}` for the heuristic.
const ENGINES: &[&str] = &[
    "astar({h})",
    "wastar({h}, w=2)",
    "eager_gbfs({h})",
    "eager_gbfs({h}, preferred={h})",
    "lazy_gbfs({h})",
    "lazy_gbfs({h}, preferred={h}, boost=1000)",
    "lazy_wastar({h}, w=3)",
];

/// Every heuristic.
const HEURISTICS: &[&str] =
    &["blind()", "goalcount()", "hmax()", "hadd()", "ff()", "ff(cost_type=one)", "lmcut()", "lmcount()"];

/// The admissible heuristics: A* with them must be optimal.
const ADMISSIBLE: &[&str] = &["blind()", "hmax()", "lmcut()"];

fn run(task: &GroundTask, search: &str) -> Outcome {
    atamp_search::solve(task, search, &Limits::time(Duration::from_secs(60))).unwrap().0
}

#[test]
fn every_engine_with_every_heuristic_returns_valid_plans() {
    for (name, optimal) in OPTIMAL {
        let task = fixture_task(name);
        for engine in ENGINES {
            for heuristic in HEURISTICS {
                let search = engine.replace("{h}", heuristic);
                let plan = solved(name, &search, run(&task, &search));
                assert_eq!(valid_cost(&task, &plan), plan.cost, "{name} with {search}");
                assert!(plan.cost >= *optimal, "{name} with {search}: below the optimum");
                let optimal_search = engine.starts_with("astar") && ADMISSIBLE.contains(heuristic);
                if optimal_search {
                    assert_eq!(plan.cost, *optimal, "{name} with {search}");
                }
            }
        }
        for alias in ["lama-first", "seq-opt-lmcut", "gbfs-ff"] {
            let plan = solved(name, alias, run(&task, alias));
            assert_eq!(valid_cost(&task, &plan), plan.cost, "{name} with {alias}");
        }
        assert_eq!(solved(name, "seq-opt-lmcut", run(&task, "seq-opt-lmcut")).cost, *optimal);
    }
}

/// The states along a plan, from the initial state to the goal.
fn states_along(task: &GroundTask, plan: &Plan) -> Vec<atamp_search::State> {
    let search = SearchTask::new(task);
    let mut state = search.initial_state();
    let mut states = vec![state.clone()];
    for operator in &plan.operators {
        state = search.apply(&task.operators[*operator as usize], &state);
        states.push(state.clone());
    }
    states
}

#[test]
fn lmcut_is_admissible_and_at_least_hmax_along_optimal_plans() {
    for (name, _) in OPTIMAL {
        let task = fixture_task(name);
        let plan = solved(name, "astar(blind())", run(&task, "astar(blind())"));
        let states = states_along(&task, &plan);
        let (mut lmcut, mut hmax) =
            (LmCut::new(&task, atamp_search::CostType::Normal), RelaxedCost::hmax(&task));
        for (step, state) in states.iter().enumerate() {
            // The rest of an optimal plan is optimal from its state.
            let remaining: f64 =
                plan.operators[step..].iter().map(|o| task.operators[*o as usize].cost).sum();
            let cut = lmcut.evaluate(state, step, None).unwrap();
            let max = hmax.evaluate(state, step, None).unwrap();
            assert!(cut <= remaining, "{name} step {step}: LM-cut {cut} > optimal {remaining}");
            assert!(cut >= max, "{name} step {step}: LM-cut {cut} < h_max {max}");
        }
        let initial = lmcut.evaluate(&states[0], 0, None).unwrap();
        assert!(initial > 0.0, "{name}: LM-cut is 0 off the goal");
    }
}

#[test]
fn lmcut_counts_each_operator_once_across_its_conditional_effects() {
    // One operator with two conditional effects, each needed by the goal: a naive cut over
    // unary actions would charge `press` twice (4), but one application achieves both (2).
    let mut sources = MemorySources::new();
    let roots = [
        sources.add(
            "domain.pddl",
            "(define (domain d) (:requirements :conditional-effects :action-costs)
               (:predicates (a) (b) (ready)) (:functions (total-cost))
               (:action press :precondition (ready)
                 :effect (and (when (ready) (a)) (when (ready) (b)) (increase (total-cost) 2))))",
        ),
        sources.add(
            "problem.pddl",
            "(define (problem p) (:domain d) (:init (ready) (= (total-cost) 0)) (:goal (and (a) (b)))
               (:metric minimize (total-cost)))",
        ),
    ];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    let task = ground(&compiled.program.domains[0], &compiled.program.problems[0]);
    let initial = SearchTask::new(&task).initial_state();
    let value = LmCut::new(&task, atamp_search::CostType::Normal).evaluate(&initial, 0, None);
    assert_eq!(value, Some(2.0));
    assert_eq!(solved("press", "astar(lmcut())", run(&task, "astar(lmcut())")).cost, 2.0);
}

#[test]
fn astar_is_deterministic() {
    let task = fixture_task("delivery");
    let first = atamp_search::solve(&task, "astar(lmcut())", &Limits::time(Duration::from_secs(60))).unwrap();
    for _ in 0..3 {
        let again =
            atamp_search::solve(&task, "astar(lmcut())", &Limits::time(Duration::from_secs(60))).unwrap();
        assert_eq!(again, first);
    }
}
