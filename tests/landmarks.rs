//! The landmark factory is sound on the tier-1 corpus: along a valid plan of every problem (one
//! `lama-first` finds), every landmark holds in some state, every goal landmark holds at the
//! end, every landmark ordered greedy-necessarily before another holds in the state right
//! before the other first becomes true, and every landmark ordered naturally before another
//! holds at some state before the other first does.

mod support;

use atamp_compiler::ground::GroundTask;
use atamp_search::heuristic::landmarks::LandmarkGraph;
use atamp_search::{SearchTask, State};
use support::corpus;

/// What the landmarks of `task` get wrong along the plan `operators`, in words.
fn unsound(task: &GroundTask, operators: &[u32]) -> Vec<String> {
    let search = SearchTask::new(task);
    let mut states: Vec<State> = vec![search.initial_state()];
    for &operator in operators {
        let next = search.apply(&task.operators[operator as usize], states.last().unwrap());
        states.push(next);
    }
    let graph = LandmarkGraph::generate(task, &task.initial);
    let first = |landmark: usize| states.iter().position(|s| graph.landmarks[landmark].holds_in(s));
    let mut problems = Vec::new();
    for (index, landmark) in graph.landmarks.iter().enumerate() {
        let Some(at) = first(index) else {
            problems.push(format!("landmark {index} {:?} never holds", landmark.facts));
            continue;
        };
        if landmark.is_goal && !landmark.holds_in(states.last().unwrap()) {
            problems.push(format!("goal landmark {index} does not hold at the end"));
        }
        for &parent in landmark.natural_parents.iter().filter(|_| at > 0) {
            if first(parent as usize).is_none_or(|p| p >= at) {
                problems.push(format!(
                    "landmark {parent} is ordered naturally before {index} but does not hold before it"
                ));
            }
        }
        for &parent in landmark.parents.iter().filter(|_| at > 0) {
            if !graph.landmarks[parent as usize].holds_in(&states[at - 1]) {
                problems.push(format!(
                    "landmark {parent} is ordered before {index} but does not hold right before it"
                ));
            }
        }
    }
    problems
}

#[test]
fn landmarks_hold_along_a_plan_of_every_tier1_problem() {
    let Some(root) = corpus::require("landmarks_hold_along_a_plan_of_every_tier1_problem") else { return };
    let lama = atamp_search::parse_search("lama-first").unwrap();
    let mut failures = Vec::new();
    let mut checked = 0;
    for dir in corpus::domain_folders(&root.join("ipc")) {
        let files = corpus::pddl_files(&dir);
        let parsed: Vec<_> =
            files.iter().map(|p| atamp_lang::parse(&std::fs::read_to_string(p).unwrap())).collect();
        let with_ids: Vec<_> =
            parsed.iter().enumerate().map(|(i, p)| (atamp_compiler::FileId(i), &p.file)).collect();
        let program = atamp_compiler::check_files(&with_ids).program;
        for problem in &program.problems {
            let task = atamp_compiler::ground::ground(&program.domains[problem.domain as usize], problem);
            let limits = atamp_search::Limits::time(std::time::Duration::from_secs(60));
            let atamp_search::Outcome::Solved(plan) = atamp_search::run(&task, &lama, &limits).0 else {
                failures.push(format!("{}/{}: not solved", dir.display(), problem.name));
                continue;
            };
            checked += 1;
            for problem_text in unsound(&task, &plan.operators) {
                failures.push(format!("{}/{}: {problem_text}", dir.display(), problem.name));
            }
        }
    }
    assert!(checked >= 80, "only {checked} problems checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// On freecell two mutex groups of equal size compete for each card: where it lies, and what
/// lies on it. Fast Downward's translator breaks the tie by atom name and takes "what lies on
/// it", on which `clear` is a value every path home passes; atamp's cover breaks it the same
/// way, so its variables have FD's sizes (its translator's `output.sas` for the wide tier's
/// w02) and its graph FD's 60 landmarks (with the other choice it had 44).
#[test]
fn freecell_variables_and_landmarks_are_fast_downwards() {
    let Some(root) = corpus::require("freecell_variables_and_landmarks_are_fast_downwards") else { return };
    let dir = root.join("ipc-wide/freecell");
    let files = [dir.join("domain.pddl"), dir.join("w02.pddl")];
    let parsed: Vec<_> =
        files.iter().map(|p| atamp_lang::parse(&std::fs::read_to_string(p).unwrap())).collect();
    let with_ids: Vec<_> =
        parsed.iter().enumerate().map(|(i, p)| (atamp_compiler::FileId(i), &p.file)).collect();
    let program = atamp_compiler::check_files(&with_ids).program;
    let task = atamp_compiler::ground::ground(&program.domains[0], &program.problems[0]);
    let mut sizes: Vec<usize> = task.finite_domain.variables.iter().map(|v| v.size()).collect();
    sizes.sort_unstable_by(|a, b| b.cmp(a));
    let fd: Vec<usize> = [(14, 2), (7, 8), (6, 7), (5, 1), (4, 5), (3, 1), (2, 22)]
        .iter()
        .flat_map(|&(size, count)| std::iter::repeat_n(size, count))
        .collect();
    assert_eq!(sizes, fd);
    assert_eq!(LandmarkGraph::generate(&task, &task.initial).landmarks.len(), 60);
}
