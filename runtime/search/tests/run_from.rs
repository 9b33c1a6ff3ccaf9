//! Searching from a given state of a ground task is the same search as on a copy of the task
//! whose initial facts are that state's: same outcome, same plan, same counters.

use std::time::Duration;

mod support;

use support::fixture_task;

use atamp_compiler::ground::GroundTask;

use atamp_search::{Limits, Outcome, SearchTask, State};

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
