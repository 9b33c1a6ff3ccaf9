//! The delete relaxation's negative conditions: h_add, h_max and h_FF charge the operator that
//! makes a needed fact false, and h_FF prefers it, as Fast Downward's relaxation over
//! finite-domain variables does.

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{compile, MemorySources};

use atamp_search::heuristic::{FfHeuristic, LmCut, RelaxedCost};
use atamp_search::{CostType, Evaluator, SearchTask};

/// A door that opens only when unlocked; `unlock` deletes `locked`, `lock` adds it back, and
/// `polish` is beside the point. `init` is the problem's initial state.
fn door(init: &str) -> GroundTask {
    let mut sources = MemorySources::new();
    let roots = [
        sources.add(
            "domain.pddl",
            "(define (domain door) (:requirements :negative-preconditions)
               (:predicates (locked) (open) (shiny))
               (:action unlock :precondition (locked) :effect (not (locked)))
               (:action lock :precondition (not (locked)) :effect (locked))
               (:action polish :effect (shiny))
               (:action push :precondition (not (locked)) :effect (open)))",
        ),
        sources.add(
            "problem.pddl",
            &format!("(define (problem p) (:domain door) (:init {init}) (:goal (open)))"),
        ),
    ];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    ground(&compiled.program.domains[0], &compiled.program.problems[0])
}

fn operator_names(task: &GroundTask, operators: &[u32]) -> Vec<String> {
    operators.iter().map(|&o| task.operators[o as usize].name.clone()).collect()
}

#[test]
fn a_needed_negation_costs_the_operator_that_deletes_its_fact() {
    let task = door("(locked)");
    let initial = SearchTask::new(&task).initial_state();
    let mut hadd = RelaxedCost::hadd(&task, CostType::Normal);
    let mut hmax = RelaxedCost::hmax(&task);
    // unlock, then push: dropping the negation would say 1.
    assert_eq!(hadd.evaluate(&initial, 0, None), Some(2.0));
    assert_eq!(hmax.evaluate(&initial, 0, None), Some(2.0));
    let mut preferred = Vec::new();
    let mut ff = FfHeuristic::new(&task, CostType::Normal);
    assert_eq!(ff.evaluate(&initial, 0, Some(&mut preferred)), Some(2.0));
    let mut names = operator_names(&task, &preferred);
    names.sort();
    assert_eq!(names, ["push", "unlock"], "the relaxed plan holds the deleter");
}

#[test]
fn a_negation_that_holds_costs_nothing_and_one_no_operator_reaches_is_a_dead_end() {
    let task = door("");
    let initial = SearchTask::new(&task).initial_state();
    assert_eq!(RelaxedCost::hadd(&task, CostType::Normal).evaluate(&initial, 0, None), Some(1.0));

    // Nothing deletes `jammed` (`jam` only adds it, so it is no static fact), so a door that
    // needs it false can never open once it holds.
    let mut sources = MemorySources::new();
    let roots = [
        sources.add(
            "domain.pddl",
            "(define (domain jam) (:requirements :negative-preconditions)
               (:predicates (jammed) (open))
               (:action jam :effect (jammed))
               (:action push :precondition (not (jammed)) :effect (open)))",
        ),
        sources.add("problem.pddl", "(define (problem p) (:domain jam) (:init (jammed)) (:goal (open)))"),
    ];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    let task = ground(&compiled.program.domains[0], &compiled.program.problems[0]);
    let initial = SearchTask::new(&task).initial_state();
    assert_eq!(FfHeuristic::new(&task, CostType::Normal).evaluate(&initial, 0, None), None);
}

#[test]
fn lm_cut_charges_the_deleter_too_and_stays_admissible() {
    let task = door("(locked)");
    let initial = SearchTask::new(&task).initial_state();
    // unlock, then push, each a landmark of its own: 2, the optimal cost, and h_max's value.
    assert_eq!(LmCut::new(&task, CostType::Normal).evaluate(&initial, 0, None), Some(2.0));
    assert_eq!(LmCut::with(&task, CostType::Normal, false).evaluate(&initial, 0, None), Some(1.0));
    let limits = atamp_search::Limits::time(std::time::Duration::from_secs(60));
    let plan = atamp_search::solve(&task, "astar(lmcut())", &limits).unwrap().0;
    let atamp_search::Outcome::Solved(plan) = plan else { panic!("{plan:?}") };
    assert_eq!(plan.cost, 2.0);
}
