//! The finite-domain representation: gripper's variables as Fast Downward's translator finds
//! them (the robot's room, each gripper, each ball), refutations where an action is too heavy,
//! and on the fixtures a walk of every reachable state (up to a bound) in which no mutex group
//! ever has two facts true, nor a variable without "none of those" none; the same walk on the
//! first problem of every IPC domain without axioms, on all three tiers.

#[path = "../../tests/support/corpus.rs"]
mod corpus;
mod support;

use std::collections::{HashSet, VecDeque};

use atamp_compiler::fdr::finite_domain;
use atamp_compiler::ground::{FactId, GroundCondition, GroundTask};
use support::{compile_and_ground as compile, fixture};

const GRIPPER: &str = "(define (domain gripper)
  (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))";

const GRIPPER_P01: &str = "(define (problem p01) (:domain gripper)
  (:objects rooma roomb ball1 ball2 ball3 ball4 left right)
  (:init (room rooma) (room roomb) (ball ball1) (ball ball2) (ball ball3) (ball ball4)
    (gripper left) (gripper right) (at-robby rooma) (free left) (free right)
    (at ball1 rooma) (at ball2 rooma) (at ball3 rooma) (at ball4 rooma))
  (:goal (and (at ball1 roomb) (at ball2 roomb) (at ball3 roomb) (at ball4 roomb))))";

fn describe(program: &atamp_compiler::ir::Program, task: &GroundTask, fact: FactId) -> String {
    let fact = &task.facts[fact.0 as usize];
    let mut words = vec![program.domains[0].predicates[fact.predicate.0 as usize].name.clone()];
    words.extend(fact.arguments.iter().map(|o| program.problems[0].objects[o.0 as usize].name.clone()));
    words.join(" ")
}

#[test]
fn gripper_has_fast_downwards_seven_variables() {
    let (program, task) = compile(&[GRIPPER, GRIPPER_P01]);
    let fdr = finite_domain(&program.domains[0], &task);
    let mut variables: Vec<(Vec<String>, bool)> = fdr
        .variables
        .iter()
        .map(|v| {
            let mut names: Vec<String> = v.facts.iter().map(|f| describe(&program, &task, *f)).collect();
            names.sort();
            (names, v.none_of_those)
        })
        .collect();
    variables.sort();
    let expected = [
        (vec!["at ball1 rooma", "at ball1 roomb"], true),
        (vec!["at ball2 rooma", "at ball2 roomb"], true),
        (vec!["at ball3 rooma", "at ball3 roomb"], true),
        (vec!["at ball4 rooma", "at ball4 roomb"], true),
        (vec!["at-robby rooma", "at-robby roomb"], false),
        (
            vec!["carry ball1 left", "carry ball2 left", "carry ball3 left", "carry ball4 left", "free left"],
            false,
        ),
        (
            vec![
                "carry ball1 right",
                "carry ball2 right",
                "carry ball3 right",
                "carry ball4 right",
                "free right",
            ],
            false,
        ),
    ];
    let expected: Vec<(Vec<String>, bool)> =
        expected.iter().map(|(facts, none)| (facts.iter().map(|f| f.to_string()).collect(), *none)).collect();
    assert_eq!(variables, expected);
    // Fast Downward's translator gives 7 variables on this problem (shared/benchmarks, p01).
    assert_eq!(fdr.variables.len(), 7);
}

#[test]
fn gripper_ranks_variables_and_values_in_fast_downwards_order() {
    // Fast Downward's translator writes this problem's variables as: the robot's room; the left
    // gripper (what it carries, or free); the right one; then each ball's room, with "none of
    // those" while it is carried. Its first numbering sorts the variables by their atoms (the
    // balls first); the causal graph puts the robot and the grippers, which the balls depend
    // on, before them.
    let (program, task) = compile(&[GRIPPER, GRIPPER_P01]);
    let ranks = &task.finite_domain.ranks;
    assert_eq!(ranks.len(), task.facts.len());
    let mut ranked: Vec<(u32, String)> = (0..task.facts.len())
        .filter(|&f| ranks[f] != u32::MAX)
        .map(|f| (ranks[f], describe(&program, &task, FactId(f as u32))))
        .collect();
    ranked.sort();
    let expected = [
        (0, "at-robby rooma"),
        (1, "at-robby roomb"),
        (2, "carry ball1 left"),
        (3, "carry ball2 left"),
        (4, "carry ball3 left"),
        (5, "carry ball4 left"),
        (6, "free left"),
        (7, "carry ball1 right"),
        (8, "carry ball2 right"),
        (9, "carry ball3 right"),
        (10, "carry ball4 right"),
        (11, "free right"),
        // Each ball's variable has a third value, "none of those", after its two rooms.
        (12, "at ball1 rooma"),
        (13, "at ball1 roomb"),
        (15, "at ball2 rooma"),
        (16, "at ball2 roomb"),
        (18, "at ball3 rooma"),
        (19, "at ball3 roomb"),
        (21, "at ball4 rooma"),
        (22, "at ball4 roomb"),
    ];
    let expected: Vec<(u32, String)> = expected.iter().map(|(r, n)| (*r, n.to_string())).collect();
    assert_eq!(ranked, expected);
}

#[test]
fn a_variable_the_goal_does_not_need_has_no_rank() {
    // The robot's paint never matters to the goal: the translator drops its variable.
    let domain = GRIPPER
        .replace(
            "(:action move",
            "(:action paint :parameters (?r) :precondition (room ?r) :effect (painted ?r))\n  (:action move",
        )
        .replace("(carry ?o ?g))", "(carry ?o ?g) (painted ?r))");
    let (program, task) = compile(&[&domain, GRIPPER_P01]);
    let painted: Vec<usize> = (0..task.facts.len())
        .filter(|&f| describe(&program, &task, FactId(f as u32)).starts_with("painted"))
        .collect();
    assert_eq!(painted.len(), 2);
    for fact in painted {
        assert_eq!(task.finite_domain.ranks[fact], u32::MAX);
    }
    assert!(task.finite_domain.ranks.iter().filter(|r| **r != u32::MAX).count() == 20);
}

#[test]
fn an_action_that_adds_two_atoms_of_one_instance_refutes_it() {
    // `teleport` puts the robot in two rooms at once: at-robby is no longer an invariant, and
    // its facts become variables of their own.
    let domain = GRIPPER.replace(
        "(:action move",
        "(:action teleport :parameters (?a ?b) :precondition (and (room ?a) (room ?b)) :effect (and (at-robby ?a) (at-robby ?b)))\n  (:action move",
    );
    let (program, task) = compile(&[&domain, GRIPPER_P01]);
    let fdr = finite_domain(&program.domains[0], &task);
    for variable in &fdr.variables {
        let names: Vec<String> = variable.facts.iter().map(|f| describe(&program, &task, *f)).collect();
        assert!(
            names.len() == 1 || names.iter().all(|n| !n.starts_with("at-robby")),
            "at-robby is still grouped: {names:?}"
        );
    }
}

/// Whether `condition` holds in `state`.
fn holds(condition: &GroundCondition, state: &[bool]) -> bool {
    match condition {
        GroundCondition::True => true,
        GroundCondition::False => false,
        GroundCondition::Literal(fact, value) => state[fact.0 as usize] == *value,
        GroundCondition::And(parts) => parts.iter().all(|p| holds(p, state)),
        GroundCondition::Or(parts) => parts.iter().any(|p| holds(p, state)),
    }
}

/// Every state reachable from the initial one, up to `limit` (the task must have no axioms).
fn reachable_states(task: &GroundTask, limit: usize) -> Vec<Vec<bool>> {
    assert!(task.axioms.is_empty(), "the walk does not evaluate axioms");
    let mut initial = vec![false; task.facts.len()];
    for fact in &task.initial {
        initial[fact.0 as usize] = true;
    }
    let mut seen = HashSet::from([initial.clone()]);
    let mut queue = VecDeque::from([initial]);
    let mut out = Vec::new();
    while let Some(state) = queue.pop_front() {
        for operator in task.operators.iter().filter(|o| holds(&o.precondition, &state)) {
            let mut next = state.clone();
            let firing: Vec<_> = operator.effects.iter().filter(|e| holds(&e.condition, &state)).collect();
            for effect in firing.iter().filter(|e| !e.value) {
                next[effect.fact.0 as usize] = false;
            }
            for effect in firing.iter().filter(|e| e.value) {
                next[effect.fact.0 as usize] = true;
            }
            if seen.len() < limit && seen.insert(next.clone()) {
                queue.push_back(next);
            }
        }
        out.push(state);
    }
    out
}

#[test]
fn no_reachable_state_breaks_a_group_or_empties_a_variable_without_none() {
    let fixtures = [
        (GRIPPER.to_string(), GRIPPER_P01.to_string()),
        (
            fixture("tests/fixtures/pddl/delivery/domain.pddl"),
            fixture("tests/fixtures/pddl/delivery/p01.pddl"),
        ),
        (
            fixture("tests/fixtures/pddl/elevator-adl/domain.pddl"),
            fixture("tests/fixtures/pddl/elevator-adl/p01.pddl"),
        ),
    ];
    for (domain, problem) in &fixtures {
        let (program, task) = compile(&[domain, problem]);
        assert!(!finite_domain(&program.domains[0], &task).groups.is_empty(), "no mutex group found");
        walk_checks_groups(&program, &task, 20_000);
    }
}

#[test]
fn no_reachable_state_breaks_a_group_on_the_ipc_corpus() {
    let Some(root) = corpus::require("fdr corpus walk") else { return };
    let mut walked = 0;
    for (tier, first) in [("ipc", "p01.pddl"), ("ipc-tier2", "q01.pddl"), ("ipc-wide", "w01.pddl")] {
        for folder in corpus::domain_folders(&root.join(tier)) {
            let read = |name: &str| std::fs::read_to_string(folder.join(name)).unwrap_or_default();
            let problem = read(first);
            // The wide tier's ADL domains ground to tens of thousands of operators, which takes
            // up to a minute in a test build: the bench covers them.
            let adl = folder.to_string_lossy().ends_with("-adl");
            if problem.is_empty() || (tier == "ipc-wide" && adl) {
                continue;
            }
            let (program, task) = compile(&[&read("domain.pddl"), &problem]);
            if task.axioms.is_empty() {
                walk_checks_groups(&program, &task, 300);
                walked += 1;
            }
        }
    }
    assert!(walked >= 40, "only {walked} domains walked");
}

/// Walks `task`'s reachable states (up to `limit`) and checks every group and variable in each.
fn walk_checks_groups(program: &atamp_compiler::ir::Program, task: &GroundTask, limit: usize) {
    {
        let fdr = finite_domain(&program.domains[0], task);
        let states = reachable_states(task, limit);
        assert!(states.len() > 1, "{}: the walk found no successor", program.domains[0].name);
        for state in &states {
            for group in &fdr.groups {
                let true_facts = group.iter().filter(|f| state[f.0 as usize]).count();
                assert!(true_facts <= 1, "{}: {true_facts} facts of a group hold", program.domains[0].name);
            }
            for variable in fdr.variables.iter().filter(|v| !v.none_of_those) {
                assert!(
                    variable.facts.iter().any(|f| state[f.0 as usize]),
                    "{}: a variable without `none of those` has no value",
                    program.domains[0].name
                );
            }
        }
        // Every fact has exactly one variable.
        let mut counted = vec![0; task.facts.len()];
        for variable in &fdr.variables {
            for fact in &variable.facts {
                counted[fact.0 as usize] += 1;
            }
        }
        assert!(counted.iter().all(|c| *c == 1), "{}: {counted:?}", program.domains[0].name);
    }
}
