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

#[test]
fn equally_cheap_supporters_fall_as_in_fast_downwards_bucket_queue() {
    // Two equally cheap ways to the goal, from `at-b` or from `at-a`. Fast Downward's order
    // puts `at-b` first (both are sources of the causal graph, and the search that finds its
    // components reaches `at-a`'s first and lists it last), its exploration queues the start
    // in that order, and takes the last queued first: `at-a` goes first, and `via-a` supports
    // the goal. atamp's fact numbers run the other way here, so the tie falls by the order,
    // not by the numbers.
    let mut sources = MemorySources::new();
    let roots = [
        sources.add(
            "domain.pddl",
            "(define (domain fork)
               (:predicates (at-b) (at-a) (done))
               (:action via-a :precondition (at-a) :effect (and (done) (not (at-a))))
               (:action via-b :precondition (at-b) :effect (and (done) (not (at-b)))))",
        ),
        sources
            .add("problem.pddl", "(define (problem p) (:domain fork) (:init (at-b) (at-a)) (:goal (done)))"),
    ];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    let program = &compiled.program;
    let task = ground(&program.domains[0], &program.problems[0]);
    let fact = |name: &str| {
        (0..task.facts.len())
            .find(|&f| program.domains[0].predicates[task.facts[f].predicate.0 as usize].name == name)
            .expect("a fact of that predicate")
    };
    assert!(fact("at-b") < fact("at-a"), "the fact numbers would break the tie the other way");
    let ranks = &task.finite_domain.ranks;
    assert!(ranks[fact("at-b")] < ranks[fact("at-a")], "{ranks:?}");
    let initial = SearchTask::new(&task).initial_state();
    let mut preferred = Vec::new();
    let mut ff = FfHeuristic::new(&task, CostType::Normal);
    assert_eq!(ff.evaluate(&initial, 0, Some(&mut preferred)), Some(1.0));
    assert_eq!(operator_names(&task, &preferred), ["via-a"]);
}
