//! The RHW landmark factory on a small elevator task whose landmark graph is known by hand (and
//! is the one Fast Downward's `lm_rhw` dumps for it): the goal, the values every plan passes on
//! the way (the lift at the passenger's floor, the passenger boarded), the start values that
//! must still hold when a landmark is first reached ("not yet served", "not yet boarded"), and
//! their greedy-necessary orderings.

use atamp_compiler::ground::{ground, GroundTask};
use atamp_compiler::{compile, MemorySources};
use atamp_search::heuristic::landmarks::{Landmark, LandmarkGraph};

const DOMAIN: &str = "(define (domain lift)
  (:requirements :strips :typing)
  (:types passenger floor)
  (:predicates (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor)
               (above ?f1 - floor ?f2 - floor) (boarded ?p - passenger) (served ?p - passenger)
               (lift-at ?f - floor))
  (:action board :parameters (?f - floor ?p - passenger)
    :precondition (and (lift-at ?f) (origin ?p ?f))
    :effect (boarded ?p))
  (:action depart :parameters (?f - floor ?p - passenger)
    :precondition (and (lift-at ?f) (destin ?p ?f) (boarded ?p))
    :effect (and (not (boarded ?p)) (served ?p)))
  (:action up :parameters (?f1 - floor ?f2 - floor)
    :precondition (and (lift-at ?f1) (above ?f1 ?f2))
    :effect (and (lift-at ?f2) (not (lift-at ?f1))))
  (:action down :parameters (?f1 - floor ?f2 - floor)
    :precondition (and (lift-at ?f1) (above ?f2 ?f1))
    :effect (and (lift-at ?f2) (not (lift-at ?f1)))))";

const PROBLEM: &str = "(define (problem one) (:domain lift)
  (:objects p0 - passenger f0 f1 - floor)
  (:init (above f0 f1) (origin p0 f1) (destin p0 f0) (lift-at f0))
  (:goal (served p0)))";

const BLOCKS: &str = "(define (domain blocks)
  (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))";

const TOWER: &str = "(define (problem tower) (:domain blocks)
  (:objects a b c)
  (:init (clear a) (clear b) (clear c) (ontable a) (ontable b) (ontable c) (handempty))
  (:goal (and (on a b) (on b c))))";

/// The elevator task, with a name for each of its facts: `(served p0)`.
fn task() -> (GroundTask, Vec<String>) {
    task_of(DOMAIN, PROBLEM)
}

/// A task, with a name for each of its facts.
fn task_of(domain: &str, problem: &str) -> (GroundTask, Vec<String>) {
    let mut sources = MemorySources::new();
    let roots = [sources.add("domain.pddl", domain), sources.add("p01.pddl", problem)];
    let compiled = compile(&roots, &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    let (domain, problem) = (&compiled.program.domains[0], &compiled.program.problems[0]);
    let task = ground(domain, problem);
    let names = task
        .facts
        .iter()
        .map(|fact| {
            let mut words = vec![domain.predicates[fact.predicate.0 as usize].name.clone()];
            words.extend(fact.arguments.iter().map(|o| problem.objects[o.0 as usize].name.clone()));
            format!("({})", words.join(" "))
        })
        .collect();
    (task, names)
}

/// A landmark as written: `(served p0)`, `not (served p0)`, or a disjunction with `|`.
fn text(names: &[String], landmark: &Landmark) -> String {
    let facts: Vec<&str> = landmark.facts.iter().map(|&f| names[f as usize].as_str()).collect();
    if landmark.none_of_those {
        format!("not {}", facts.join(" "))
    } else {
        facts.join(" | ")
    }
}

#[test]
fn the_elevator_graph_is_rhws() {
    let (task, names) = task();
    let graph = LandmarkGraph::generate(&task, &task.initial);
    let mut written: Vec<String> = graph.landmarks.iter().map(|l| text(&names, l)).collect();
    let index = |name: &str| written.iter().position(|w| w == name).map(|i| i as u32);
    let before = |a: &str, b: &str| match (index(a), index(b)) {
        (Some(a), Some(b)) => graph.landmarks[b as usize].parents.contains(&a),
        _ => false,
    };
    for (a, b) in [
        ("not (served p0)", "(served p0)"),
        ("(boarded p0)", "(served p0)"),
        ("(lift-at f0)", "(served p0)"),
        ("not (boarded p0)", "(boarded p0)"),
        ("(lift-at f1)", "(boarded p0)"),
        ("(lift-at f0)", "(lift-at f1)"),
    ] {
        assert!(before(a, b), "{a} should be ordered greedy-necessarily before {b} in {written:?}");
    }
    assert!(graph.landmarks[index("(served p0)").unwrap() as usize].is_goal);
    written.sort();
    assert_eq!(
        written,
        [
            "(boarded p0)",
            "(lift-at f0)",
            "(lift-at f1)",
            "(served p0)",
            "not (boarded p0)",
            "not (served p0)"
        ]
    );
}

/// Building the tower bottom-up is what every good plan does: `(on a b)` first would have to be
/// undone to put `b` on `c` (placing `b` needs `b` clear), so `(on b c)` is ordered reasonably
/// before `(on a b)`, and not the other way round.
#[test]
fn a_tower_is_built_bottom_up() {
    let (task, names) = task_of(BLOCKS, TOWER);
    let graph = LandmarkGraph::generate(&task, &task.initial);
    let written: Vec<String> = graph.landmarks.iter().map(|l| text(&names, l)).collect();
    let index = |name: &str| written.iter().position(|w| w == name).unwrap() as u32;
    let (top, bottom) = (index("(on a b)"), index("(on b c)"));
    assert!(graph.landmarks[top as usize].reasonable_parents.contains(&bottom), "{written:?}");
    assert!(!graph.landmarks[bottom as usize].reasonable_parents.contains(&top), "{written:?}");
}

/// Every ordering of `graph` as `(kind, before, after)`, with kinds written as Fast Downward's
/// landmark dump writes them: `gn` greedy-necessary, `n` natural, `r` reasonable.
fn orderings(names: &[String], graph: &LandmarkGraph) -> Vec<(String, String, String)> {
    let written: Vec<String> = graph.landmarks.iter().map(|l| text(names, l)).collect();
    let mut out = Vec::new();
    for (after, landmark) in graph.landmarks.iter().enumerate() {
        for (kind, parents) in
            [("gn", &landmark.parents), ("n", &landmark.natural_parents), ("r", &landmark.reasonable_parents)]
        {
            for &before in parents {
                out.push((kind.to_string(), written[before as usize].clone(), written[after].clone()));
            }
        }
    }
    out.sort();
    out
}

/// `(kind, before, after)` triples, sorted, from string slices.
fn expected(edges: &[(&str, &str, &str)]) -> Vec<(String, String, String)> {
    let mut out: Vec<_> =
        edges.iter().map(|(k, a, b)| (k.to_string(), a.to_string(), b.to_string())).collect();
    out.sort();
    out
}

/// The elevator's orderings are exactly those Fast Downward's
/// `lm_reasonable_orders_hps(lm_rhw())` dumps: besides the greedy-necessary ones, the lift at
/// the passenger's floor comes naturally before serving (serving is unreachable without it and
/// no move serves), and two reasonable ones, one between "none of those" values: boarding
/// (which ends "not boarded") is to happen after "not served" has been used, since every
/// operator achieving "not boarded" also serves.
#[test]
fn the_elevator_orderings_are_fast_downwards() {
    let (task, names) = task();
    let graph = LandmarkGraph::generate(&task, &task.initial);
    assert_eq!(
        orderings(&names, &graph),
        expected(&[
            ("gn", "not (served p0)", "(served p0)"),
            ("gn", "(boarded p0)", "(served p0)"),
            ("gn", "(lift-at f0)", "(lift-at f1)"),
            ("gn", "(lift-at f0)", "(served p0)"),
            ("gn", "not (boarded p0)", "(boarded p0)"),
            ("gn", "(lift-at f1)", "(boarded p0)"),
            ("n", "(lift-at f1)", "(served p0)"),
            ("r", "not (boarded p0)", "not (served p0)"),
            ("r", "(lift-at f1)", "(lift-at f0)"),
        ])
    );
}

/// The tower's orderings are exactly Fast Downward's, natural ones included: a block must be
/// off the table (picked up) before it is on another, and nothing both picks it up and stacks
/// it.
#[test]
fn the_tower_orderings_are_fast_downwards() {
    let (task, names) = task_of(BLOCKS, TOWER);
    let graph = LandmarkGraph::generate(&task, &task.initial);
    assert_eq!(
        orderings(&names, &graph),
        expected(&[
            ("gn", "(holding a)", "(on a b)"),
            ("gn", "(clear b)", "(holding b)"),
            ("gn", "(clear b)", "(on a b)"),
            ("gn", "(ontable a)", "(holding a)"),
            ("gn", "(holding b)", "(on b c)"),
            ("gn", "(clear c)", "(on b c)"),
            ("gn", "(ontable b)", "(holding b)"),
            ("gn", "(handempty)", "(holding b)"),
            ("gn", "(handempty)", "(holding a)"),
            ("gn", "(clear a)", "(holding a)"),
            ("n", "(ontable a)", "(on a b)"),
            ("n", "(ontable b)", "(on b c)"),
            ("r", "(on b c)", "(on a b)"),
            ("r", "(holding b)", "(on a b)"),
            ("r", "(ontable b)", "(on a b)"),
        ])
    );
}

/// The elevator with a way to undo serving, so that "not served" has an achiever and costs 1.
fn elevator_with_reset() -> String {
    let reset = "(:action reset :parameters (?p - passenger)
    :precondition (served ?p) :effect (not (served ?p))))";
    format!("{}\n  {reset}", DOMAIN.strip_suffix(')').unwrap())
}

/// The landmark count starts where Fast Downward's `landmark_sum` starts (4 on each task, as its
/// `Initial heuristic value` says): every landmark false at the start is future, and so is a
/// true one with a landmark ordered reasonably before it that is false (the lift at the ground
/// floor, after the lift at the passenger's). "Not served" is not: "not boarded", ordered
/// reasonably before it, holds at the start too, so it is past already.
#[test]
fn the_landmark_count_starts_as_fast_downwards() {
    use atamp_search::heuristic::lmcount::LandmarkCount;
    use atamp_search::{CostType, Evaluator, SearchTask};
    let with_reset = elevator_with_reset();
    for (domain, problem) in [(DOMAIN, PROBLEM), (with_reset.as_str(), PROBLEM), (BLOCKS, TOWER)] {
        let (task, names) = task_of(domain, problem);
        let graph = LandmarkGraph::generate(&task, &task.initial);
        let mut count = LandmarkCount::new(&task, &task.initial, CostType::One, false);
        let start = SearchTask::new(&task).initial_state();
        count.notify_initial(&start);
        assert_eq!(count.evaluate(&start, 0, None), Some(4.0), "{:?}", orderings(&names, &graph));
    }
}
