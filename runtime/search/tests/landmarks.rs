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

/// The task, with a name for each of its facts: `(served p0)`.
fn task() -> (GroundTask, Vec<String>) {
    let mut sources = MemorySources::new();
    let roots = [sources.add("domain.pddl", DOMAIN), sources.add("p01.pddl", PROBLEM)];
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
