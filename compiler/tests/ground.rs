//! Grounding: exact counts on the fixtures (worked out by hand in the comments), static facts
//! folded, conditional effects and quantifiers expanded, axioms, continuous slots and costs.

mod support;

use atamp_compiler::ground::{GroundCondition, GroundTask};
use support::{compile_and_ground, fixture};

fn operator_names(task: &GroundTask) -> Vec<&str> {
    task.operators.iter().map(|o| o.name.as_str()).collect()
}

#[test]
fn delivery_counts_and_costs() {
    let (_, task) = compile_and_ground(&[
        &fixture("tests/fixtures/pddl/delivery/domain.pddl"),
        &fixture("tests/fixtures/pddl/delivery/p01.pddl"),
    ]);
    // Facts: at(t1, 3 places) + at(p1|p2, 3 places) + in(p1|p2, t1); `road` is static.
    assert_eq!(task.facts.len(), 11);
    // 6 roads give 6 drives; load and unload: 2 parcels × 3 places each.
    assert_eq!(task.operators.len(), 18);
    let drive = task.operators.iter().find(|o| o.name == "drive t1 hq a").unwrap();
    // The cost comes from the static function road-length, and `(not (= ?from ?to))` folded.
    assert_eq!(drive.cost, 4.0);
    assert_eq!(drive.precondition.as_literals().unwrap().len(), 1);
    assert!(task.operators.iter().all(|o| !o.name.starts_with("drive t1 a a")));
    let load = task.operators.iter().find(|o| o.name == "load p1 t1 a").unwrap();
    assert_eq!(load.cost, 1.0);
    assert!(task.goal_relaxed_reachable);
}

#[test]
fn adl_quantifiers_and_conditional_effects_expand() {
    let (_, task) = compile_and_ground(&[
        &fixture("tests/fixtures/pddl/elevator-adl/domain.pddl"),
        &fixture("tests/fixtures/pddl/elevator-adl/p01.pddl"),
    ]);
    // lift-at × 3 floors, boarded × 2, served × 2.
    assert_eq!(task.facts.len(), 7);
    // stop × 3 floors; up and down along the 3 static `above` pairs.
    assert_eq!(task.operators.len(), 9);
    let stop = task.operators.iter().find(|o| o.name == "stop f0").unwrap();
    // Two `forall … when` effects over 2 passengers; origin/destin are static and fold:
    // alice boards at f0; nobody is served at f0 (nobody's destination).
    assert!(stop.effects.iter().any(|e| e.value && task.facts[e.fact.0 as usize].arguments.len() == 1));
    assert!(stop.effects.len() <= 4);
    // Unless no passenger is unit-cost, costs are 1.
    assert!(task.operators.iter().all(|o| o.cost == 1.0));
    // The goal `forall ?p (served ?p)` expands to two literals.
    assert_eq!(task.goal.as_literals().unwrap().len(), 2);
}

#[test]
fn derived_predicates_become_ground_axioms() {
    let (_, task) = compile_and_ground(&[
        &fixture("tests/fixtures/pddl/towers/domain.pddl"),
        &fixture("tests/fixtures/pddl/towers/p01.pddl"),
    ]);
    // `above` over 3 blocks: 9 ordered pairs reachable through `on` chains.
    assert_eq!(task.axioms.len(), 9);
    assert!(matches!(task.goal, GroundCondition::And(ref parts) if parts.len() == 2));
    // pick-up and put-down × 3 blocks; stack and unstack × 9 ordered pairs (nothing forbids
    // `?x = ?y`, and ignoring deletes every pair can be stacked).
    assert_eq!(task.operators.len(), 3 + 3 + 9 + 9);
}

#[test]
fn unreachable_goal_is_detected() {
    let (_, task) = compile_and_ground(&[
        "(define (domain d) (:predicates (p) (q)) (:action a :precondition (p) :effect (q)))",
        "(define (problem x) (:domain d) (:init) (:goal (q)))",
    ]);
    assert!(task.operators.is_empty());
    assert_eq!(task.goal, GroundCondition::False);
    assert!(!task.goal_relaxed_reachable);
}

#[test]
fn continuous_parameters_stay_slots_and_deferred_costs_keep_their_expression() {
    let (_, task) = compile_and_ground(&[
        &fixture("domains/namo/namo.atamp"),
        "(define (problem two) (:domain namo) (:objects b1 b2 - block) (:goal (and (reached b1) (reached b2))))",
    ]);
    // reach × 2 blocks, move-aside × (block moved × block it is moved for); the pose it is
    // carried to is a slot, not grounded.
    assert_eq!(
        operator_names(&task),
        [
            "move-aside b1 b1",
            "move-aside b1 b2",
            "move-aside b2 b1",
            "move-aside b2 b2",
            "reach b1",
            "reach b2"
        ]
    );
    let move_aside = &task.operators[0];
    assert_eq!(move_aside.continuous.len(), 1);
    assert!(move_aside.deferred_cost.is_some(), "the path length is known only after refinement");
    // The test `in-way` stays a fact, to be set when refinement fails.
    let reach = &task.operators[4];
    assert_eq!(reach.precondition.as_literals().unwrap().len(), 2);
}

#[test]
fn grounding_is_deterministic() {
    let sources = [
        fixture("tests/fixtures/pddl/elevator-adl/domain.pddl"),
        fixture("tests/fixtures/pddl/elevator-adl/p01.pddl"),
    ];
    let sources: Vec<&str> = sources.iter().map(String::as_str).collect();
    let first = compile_and_ground(&sources).1;
    for _ in 0..3 {
        assert_eq!(compile_and_ground(&sources).1, first);
    }
}
