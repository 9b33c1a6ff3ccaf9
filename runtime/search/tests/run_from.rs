//! Searching from a given state of a ground task is the same search as on a copy of the task
//! whose initial facts are that state's: same outcome, same plan, same counters. A prepared
//! search that keeps its engine between runs searches as a fresh one from every start.

use std::sync::Arc;
use std::time::Duration;

mod support;

use support::fixture_task;

use atamp_compiler::ground::GroundTask;

use atamp_search::{Limits, Outcome, PreparedSearch, SearchTask, State};

fn limits() -> Limits {
    Limits::time(Duration::from_secs(60))
}

/// The states along the plan lama-first finds, the initial state first.
fn states_along_a_plan(task: &GroundTask) -> Vec<State> {
    let search = SearchTask::new(task);
    let Outcome::Solved(plan) = atamp_search::solve(task, "lama-first", &limits()).unwrap().0 else {
        panic!("not solved")
    };
    let mut states = vec![search.initial_state()];
    for operator in &plan.operators {
        let next = search.apply(&task.operators[*operator as usize], states.last().unwrap());
        states.push(next);
    }
    states
}

#[test]
fn running_from_a_state_is_running_on_a_copy_starting_there() {
    let configs = [
        "lama-first",
        "astar(lmcut())",
        "lazy_wastar(ff(), w=3)",
        "eager_gbfs(lmcount(), preferred=lmcount())",
        "wastar(hadd(), w=2, preferred=ff())",
    ];
    for name in ["delivery", "elevator-adl", "towers"] {
        let task = fixture_task(name);
        let search = SearchTask::new(&task);
        for state in states_along_a_plan(&task) {
            let mut copy = task.clone();
            copy.initial = search.basic_facts(&state);
            for config in configs {
                let spec = atamp_search::parse_search(config).unwrap();
                let expected = atamp_search::run(&copy, &spec, &limits());
                let actual = atamp_search::run_from(&task, &state, &spec, &limits());
                assert_eq!(actual, expected, "{name} with {config}");
            }
        }
    }
}

#[test]
fn running_from_the_initial_state_is_running() {
    let task = fixture_task("delivery");
    let initial = SearchTask::new(&task).initial_state();
    let spec = atamp_search::parse_search("lama-first").unwrap();
    assert_eq!(
        atamp_search::run_from(&task, &initial, &spec, &limits()),
        atamp_search::run(&task, &spec, &limits())
    );
}

#[test]
fn a_prepared_search_runs_from_every_start_as_a_fresh_one() {
    // Heuristics the same from every start keep their engine between runs (ff, hadd, lmcut);
    // the landmark count is built again for each start. Later starts first, so a kept engine
    // has searched from elsewhere before.
    let configs = ["lazy_gbfs(ff(), preferred=ff())", "astar(lmcut())", "wastar(hadd(), w=2)", "lama-first"];
    for name in ["delivery", "elevator-adl", "towers"] {
        let task = fixture_task(name);
        let mut states = states_along_a_plan(&task);
        states.reverse();
        for config in configs {
            let spec = atamp_search::parse_search(config).unwrap();
            let mut prepared = PreparedSearch::new(Arc::new(task.clone()), spec.clone());
            for state in &states {
                let expected = atamp_search::run_from(&task, state, &spec, &limits());
                assert_eq!(prepared.run_from(state, &limits()), expected, "{name} with {config}");
            }
        }
    }
}

#[test]
fn only_heuristics_built_for_no_start_in_particular_are_kept() {
    let kept = |text: &str| atamp_search::parse_search(text).unwrap().same_from_every_start();
    assert!(kept("lazy_gbfs(ff(), preferred=ff())"));
    assert!(kept("astar(lmcut())"));
    assert!(kept("eager_gbfs(goalcount())"));
    assert!(!kept("lama-first"));
    assert!(!kept("eager_gbfs(ff(), preferred=lmcount())"));
}
