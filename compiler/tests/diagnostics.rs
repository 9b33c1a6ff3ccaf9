//! Snapshot tests of semantic diagnostics: each case is a source that parses cleanly, and the
//! snapshot holds the source with the report a user sees, rendered without colour.

use atamp_compiler::{check_files, FileId};
use atamp_lang::report::{render, SourceFile, Style};

fn report(src: &str) -> String {
    let parsed = atamp_lang::parse(src);
    assert!(!parsed.has_errors(), "case does not parse: {:#?}", parsed.errors);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    assert!(!checked.errors.is_empty(), "no diagnostic for:\n{src}");
    let file = SourceFile::new("case.atamp", src.as_bytes());
    let mut out = String::new();
    for error in &checked.errors {
        out.push_str(&render(error, &file, Style::Graphical));
        out.push_str(&render(error, &file, Style::Plain));
    }
    out
}

macro_rules! cases {
    ($($name:ident: $src:expr;)*) => {
        $(
            #[test]
            fn $name() {
                let src: &str = $src;
                insta::assert_snapshot!(stringify!($name), format!("{src}\n----\n{}", report(src)));
            }
        )*
    };
}

const D: &str = "(define (domain d) (:types block room) (:constants home - room) (:predicates (at ?b - block ?r - room) (clear ?b - block) (free)) (:functions (total-cost) - number (weight ?b - block) - number)";

cases! {
    non_positive_shape_sizes: "(define (domain d) (:import std/geometry2d) (:types block wheel) (:shape block (box 0.5 -0.2)) (:shape wheel (compound (at (pose2 0 0 0) (disk 0)))))";
    swapped_corners_in_a_union: "(define (domain d) (:region stock (union (box 0 0 0 1 1 1) (box 2 0 1 3 1 0))))";
    swapped_region_corners: "(define (domain d) (:import std/geometry2d) (:workspace (rect 0 0 5 5)) (:region floor (rect 4.6 4.6 0.4 0.4)))";
    flat_workspace: "(define (domain d) (:import std/geometry2d) (:workspace (rect 0 3 5 3)))";
    body_outside_the_workspace: "(define (domain d) (:import std/geometry2d) (:types block) (:state (pose ?b - block) - pose2) (:workspace (rect 0 0 5 5))) (define (scene s) (:domain d) (:objects b1 - block) (:init (= (pose b1) (pose2 9.5 0.5 0))))";
    a_pose_part_that_is_not_a_number: "(define (domain d) (:import std/geometry2d) (:types block) (:state (pose ?b - block) - pose2)) (define (scene s) (:domain d) (:objects b1 - block) (:init (= (pose b1) (pose2 NaN 0.5 0))))";
    unknown_type_typo: "(define (domain d) (:types block) (:predicates (clear ?b - blok)))";
    unknown_type_far: "(define (domain d) (:types block) (:predicates (clear ?b - vehicle)))";
    unknown_parent_is_declared_implicitly_but_cycle_is_not: "(define (domain d) (:types a - b b - a))";
    reserved_type_name: "(define (domain d) (:types pose2 block))";
    duplicate_predicate: "(define (domain d) (:predicates (p ?x) (p ?y)))";
    duplicate_function: "(define (domain d) (:functions (f) (f) - number))";
    duplicate_constant: "(define (domain d) (:constants a b a))";
    duplicate_action: "(define (domain d) (:predicates (p)) (:action go :effect (p)) (:action go :effect (not (p))))";
    duplicate_parameter: "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x ?x) :effect (p ?x)))";
    shadowed_variable: "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (exists (?x) (p ?x)) :effect (p ?x)))";
    unknown_predicate_typo: "(define (domain d) (:predicates (holding ?x)) (:action a :parameters (?x) :precondition (hodling ?x) :effect (holding ?x)))";
    unknown_predicate_is_a_type: "(define (domain d) (:types block) (:predicates (p)) (:action a :precondition (block) :effect (p)))";
    unknown_variable: "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :effect (p ?y)))";
    unknown_constant_in_action: "(define (domain d) (:predicates (p ?x)) (:action a :effect (p home)))";
    predicate_arity: "(define (domain d) (:predicates (on ?x ?y)) (:action a :parameters (?x) :precondition (on ?x) :effect (on ?x ?x)))";
    parameter_type_disjoint: "(define (domain d) (:types block room) (:predicates (in ?b - block)) (:action a :parameters (?r - room) :effect (in ?r)))";
    constant_type_mismatch_in_action: "(define (domain d) (:types block room) (:constants home - room) (:predicates (clear ?b - block)) (:action a :effect (clear home)))";
    unknown_function_in_effect: "(define (domain d) (:functions (total-cost) - number) (:action a :effect (increase (total-kost) 1)))";
    function_arity: "(define (domain d) (:functions (dist ?a ?b) - number (total-cost) - number) (:action a :parameters (?x) :effect (increase (total-cost) (dist ?x))))";
    negative_cost: "(define (domain d) (:functions (total-cost) - number) (:action a :effect (increase (total-cost) -3)))";
    non_numeric_comparison: "(define (domain d) (:types block) (:constants b1 - block) (:predicates (p)) (:action a :precondition (< b1 3) :effect (p)))";
    derived_in_effect: "(define (domain d) (:predicates (p) (above ?x)) (:derived (above ?x) (p)) (:action a :parameters (?x) :effect (above ?x)))";
    derived_arity: "(define (domain d) (:predicates (p) (above ?x ?y)) (:derived (above ?x) (p)))";
    unknown_sampler: "(define (domain d) (:import std/samplers) (:region floor (rect 0 0 1 1)) (:types block) (:sampler spot :inputs (?o - block) :outputs (?p - pose2) :draw (std/uniform-pose floor)) (:predicates (placed ?o - block)) (:action put :parameters (?o - block ?p - pose2) :sample (?p sopt ?o) :effect (placed ?o)))";
    unsampled_continuous_parameter: "(define (domain d) (:types block) (:predicates (placed ?o - block)) (:action put :parameters (?o - block ?p - pose2) :effect (placed ?o)))";
    sample_output_count: "(define (domain d) (:import std/samplers) (:region floor (rect 0 0 1 1)) (:types block) (:sampler spot :inputs (?o - block) :outputs (?p - pose2) :draw (std/uniform-pose floor)) (:predicates (placed ?o - block)) (:action put :parameters (?o - block ?p ?q - pose2) :sample (?p ?q spot ?o) :effect (placed ?o)))";
    sample_output_type: "(define (domain d) (:import std/samplers) (:region floor (rect 0 0 1 1)) (:types block) (:sampler spot :inputs (?o - block) :outputs (?p - pose3) :draw (std/uniform-pose floor)) (:predicates (placed ?o - block)) (:action put :parameters (?o - block ?p - pose2) :sample (?p spot ?o) :effect (placed ?o)))";
    sample_input_arity: "(define (domain d) (:import std/samplers) (:region floor (rect 0 0 1 1)) (:types block) (:sampler spot :inputs (?o - block) :outputs (?p - pose2) :draw (std/uniform-pose floor)) (:predicates (placed ?o - block)) (:action put :parameters (?o - block ?p - pose2) :sample (?p spot) :effect (placed ?o)))";
    test_set_by_effect: "(define (domain d) (:import std/geometry2d) (:types block) (:test (in-way ?a ?b - block) (std/blocks-route ?a ?b ?a)) (:action a :parameters (?a ?b - block) :effect (in-way ?a ?b)))";
    state_value_type: "(define (domain d) (:types block) (:state (pose ?b - block) - pose2) (:action a :parameters (?b - block) :effect (assign (pose ?b) 3)))";
    unknown_state_type: "(define (domain d) (:types block) (:state (pose ?b - block) - pose4))";
    unknown_function_call: "(define (domain d) (:predicates (p)) (:action a :effect (p) :cost (path-lenght)))";
    cost_not_numeric: "(define (domain d) (:types block) (:constants b1 - block) (:predicates (p)) (:action a :effect (p) :cost b1))";
    unknown_region_constant: "(define (domain d) (:types container) (:region (inside cabnet) (box 0 0 0 1 1 1)))";
    observed_test: "(define (domain d) (:import std/geometry3d) (:types item) (:region r (box 0 0 0 1 1 1)) (:test (near ?i - item) (std/inside ?i r)) (:observe (near ?i - item) (std/inside ?i r)))";
    observed_unknown_predicate: "(define (domain d) (:import std/geometry3d) (:types item) (:region r (box 0 0 0 1 1 1)) (:predicates (inside-r ?i - item)) (:observe (insider ?i - item) (std/inside ?i r)))";
    observed_twice: "(define (domain d) (:import std/geometry3d) (:types item) (:region r (box 0 0 0 1 1 1)) (:predicates (inside-r ?i - item)) (:observe (inside-r ?i - item) (std/inside ?i r)) (:observe (inside-r ?i - item) (std/inside ?i r)))";
    robot_base_not_pose2: "(define (domain d) (:types robot) (:robot r (:urdf \"r.urdf\") (:base pose3)))";
    duplicate_region_case: "(define (domain d) (:types container) (:constants cabinet table - container) (:region (inside cabinet) (box 0 0 0 1 1 1)) (:region (inside table) (box 2 0 0 3 1 1)) (:region (inside cabinet) (box 0 0 0 2 2 2)))";
    problem_unknown_object_in_init: "(define (domain d) (:types block) (:predicates (clear ?b - block))) (define (problem p) (:domain d) (:objects a - block) (:init (clear b)) (:goal (clear a)))";
    problem_object_is_a_type: "(define (domain d) (:types block) (:predicates (clear ?b - block))) (define (problem p) (:domain d) (:objects a - block) (:init (clear block)) (:goal (clear a)))";
    problem_init_type_mismatch: "(define (domain d) (:types block room) (:predicates (clear ?b - block))) (define (problem p) (:domain d) (:objects a - block r - room) (:init (clear r)) (:goal (clear a)))";
    problem_variable_in_init: "(define (domain d) (:predicates (p ?x))) (define (problem q) (:domain d) (:objects a) (:init (p ?x)) (:goal (p a)))";
    problem_goal_arity: "(define (domain d) (:predicates (on ?x ?y))) (define (problem q) (:domain d) (:objects a b) (:goal (on a)))";
    problem_goal_unknown_object: "(define (domain d) (:predicates (p ?x))) (define (problem q) (:domain d) (:objects a) (:goal (p c)))";
    problem_missing_goal: "(define (domain d) (:predicates (p))) (define (problem q) (:domain d) (:init (p)))";
    problem_duplicate_init: "(define (domain d) (:predicates (p))) (define (problem q) (:domain d) (:init (p)) (:init) (:goal (p)))";
    problem_duplicate_object: "(define (domain d) (:predicates (p ?x))) (define (problem q) (:domain d) (:objects a b a) (:goal (p a)))";
    problem_value_type: "(define (domain d) (:functions (total-cost) - number)) (define (problem q) (:domain d) (:init (= (total-cost) (pose2 0 0 0))) (:goal (and)))";
    problem_unknown_function_value: "(define (domain d) (:functions (total-cost) - number)) (define (problem q) (:domain d) (:init (= (total-cots) 0)) (:goal (and)))";
    problem_missing_domain_is_a_warning: "(define (problem q) (:domain elsewhere) (:init) (:goal (and)))";
    duplicate_problem_in_one_file: "(define (domain d) (:predicates (p))) (define (problem q) (:domain d) (:goal (p))) (define (problem q) (:domain d) (:goal (p)))";
    duplicate_domain: "(define (domain d) (:predicates (p))) (define (domain D) (:predicates (q)))";
    tasks_unknown_predicate_in_goal: "(define (domain d) (:types block) (:predicates (reached ?b - block))) (define (tasks t) (:domain d) (:task (reach ?b - block) :goal (reachd ?b)))";
    tasks_non_positive_weight: "(define (domain d) (:types block) (:predicates (reached ?b - block))) (define (tasks t) (:domain d) (:task (reach ?b - block) :goal (reached ?b) :weight 0))";
    tasks_subset_of_unknown_class: "(define (domain d) (:types mug bowl - item) (:predicates (in ?i - item))) (define (tasks t) (:domain d) (:task (load ?cs - (subset-of mug cup)) :goal (forall (?i - item) (imply (member-of ?i ?cs) (in ?i)))))";
    tasks_member_of_needs_a_subset: "(define (domain d) (:types mug bowl - item) (:predicates (in ?i - item))) (define (tasks t) (:domain d) (:task (load ?m - mug) :goal (forall (?i - item) (imply (member-of ?i ?m) (in ?i)))))";
    tasks_duplicate_task: "(define (domain d) (:predicates (p))) (define (tasks t) (:domain d) (:task (a) :goal (p)) (:task (a) :goal (p)))";
    features_unknown_include: "(define (domain d) (:types body)) (define (features f) (:domain d) (:nodes (?x - body) :include (fecth) (std/pose ?x)))";
    features_unknown_variable: "(define (domain d) (:types body)) (define (features f) (:domain d) (:edges (?x ?y - body) (std/distance ?x ?z)))";
    scene_unknown_type: "(define (domain d) (:types block) (:state (pose ?b - block) - pose2)) (define (scene s) (:domain d) (:objects b1 - blok))";
    scene_state_value_type: "(define (domain d) (:types block) (:state (pose ?b - block) - pose2)) (define (scene s) (:domain d) (:objects b1 - block) (:init (= (pose b1) 4)))";
    requirements_missing_and_unused: "(define (domain d) (:requirements :strips :equality) (:types block) (:predicates (p ?b - block)) (:action a :parameters (?b - block) :precondition (not (p ?b)) :effect (p ?b)))";
    unknown_stdlib_module: "(define (domain d) (:import std/geometry std/samplers))";
    unknown_builtin: "(define (domain d) (:import std/geometry2d) (:predicates (p)) (:action a :effect (p) :cost (std/path-lenght)))";
    builtin_not_imported: "(define (domain d) (:predicates (p)) (:action a :effect (p) :cost (std/path-length)))";
    builtin_argument_kind: "(define (domain d) (:import std/geometry2d) (:types body) (:region floor (rect 0 0 1 1)) (:test (t ?a - body) (std/blocks-route ?a floor ?a)))";
    builtin_unknown_option: "(define (domain d) (:import std/geometry2d) (:types body) (:test (t ?a ?b - body) (std/blocks-route ?a ?b ?a :fast 1)))";
    test_body_not_a_truth_value: "(define (domain d) (:import std/geometry2d) (:types block) (:test (in-way ?a ?b - block) (std/path-length)))";
    motion_not_a_motion: "(define (domain d) (:import std/geometry2d) (:predicates (p)) (:action a :effect (p) :motion (std/path-length)))";
    draw_of_the_wrong_pose: "(define (domain d) (:import std/geometry2d) (:types block) (:sampler s :inputs (?o - block) :outputs (?p - pose3) :draw (pose2 0 0 0)))";
    pose_literal_arity: "(define (domain d) (:types block) (:state (pose ?b - block) - pose2)) (define (problem q) (:domain d) (:objects b - block) (:init (= (pose b) (pose2 1 2))) (:goal (and)))";
    feature_without_width: "(define (domain d) (:types body)) (define (features f) (:domain d) (:nodes (?x - body) (std/collision-free ?x ?x)))";
    module_with_unknown_kind: "(define (module std/mine) (:builtin (f ?x - thing) - real))";
    module_duplicate_builtin: "(define (module std/mine) (:builtin (f ?x - object) - real) (:builtin (f) - bool))";
    several_errors_in_one_run: "(define (domain d) (:types block) (:predicates (p ?b - block)) (:action a :parameters (?b - blok) :precondition (q ?b) :effect (p ?c)))";
}

#[test]
fn the_base_domain_of_the_cases_is_clean() {
    let src = format!("{D})");
    let parsed = atamp_lang::parse(&src);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    assert!(checked.errors.is_empty(), "{:#?}", checked.errors);
}
