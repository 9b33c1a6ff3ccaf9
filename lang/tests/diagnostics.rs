//! Snapshot tests of parse diagnostics: each case holds the source and the report a user sees,
//! rendered without colour. Every case must produce at least one diagnostic.

use atamp_lang::report::{render, SourceFile, Style};

/// Renders every diagnostic of `src` as the CLI shows it on a colourless terminal.
fn report(src: &[u8]) -> String {
    let parsed = atamp_lang::parse_bytes(src);
    assert!(!parsed.errors.is_empty(), "no diagnostic for {:?}", String::from_utf8_lossy(src));
    let file = SourceFile::new("case.atamp", src);
    let mut out = String::new();
    for error in &parsed.errors {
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
                let owned = $src;
                let src: &[u8] = owned.as_ref();
                let snapshot = format!("{}\n----\n{}", String::from_utf8_lossy(src), report(src));
                insta::assert_snapshot!(stringify!($name), snapshot);
            }
        )*
    };
}

cases! {
    number_out_of_range: "(define (domain d) (:types block) (:shape block (disk 1e400)))\n";
    unclosed_define: "(define (domain d)\n  (:predicates (p))\n";
    missing_paren_found_by_indentation: "(define (domain d)\n  (:action a\n    :precondition (and (p)\n    :effect (q)))\n";
    unclosed_form_before_next_define: "(define (domain d)\n  (:predicates (p)\n(define (problem q) (:domain d) (:init) (:goal (p)))\n";
    stray_close_paren: "(define (domain d) (:predicates (p))))\n";
    stray_close_paren_at_top: ")\n(define (domain d))\n";
    nul_byte: "(define (domain d)\0 (:predicates (p)))\n";
    invalid_utf8: b"(define (domain d\xff) (:predicates (p)))\n";
    unterminated_string: "(define (domain d) (:import \"std/geometry2d))\n";
    nesting_too_deep: format!("(define (domain d) (:action a :precondition {}(p){}))", "(and ".repeat(200), ")".repeat(200));
    top_level_atom: "define\n";
    top_level_list_not_define: "(domain d (:predicates))\n";
    unknown_definition_kind: "(define (domian d))\n";
    unknown_definition_kind_far: "(define (planet d))\n";
    missing_definition_header: "(define)\n";
    header_without_name: "(define (domain) (:predicates (p)))\n";
    unknown_domain_section_typo: "(define (domain d) (:predicats (p)))\n";
    unknown_domain_section: "(define (domain d) (:constraints (p)))\n";
    problem_section_in_domain: "(define (domain d) (:objects a b))\n";
    atom_where_section_expected: "(define (domain d) hello (:predicates (p)))\n";
    unknown_requirement_typo: "(define (domain d) (:requirements :strips :typng))\n";
    unknown_requirement: "(define (domain d) (:requirements :timed-initial-literals))\n";
    name_starting_with_digit: "(define (problem p) (:domain d) (:objects 1a b - block) (:goal (p)))\n";
    predicate_name_starting_with_digit: "(define (domain d) (:predicates (2p ?x)))\n";
    missing_type_after_dash: "(define (domain d) (:action a :parameters (?x - ) :effect (p ?x)))\n";
    empty_not: "(define (domain d) (:action a :precondition (not) :effect (p)))\n";
    forall_without_body: "(define (domain d) (:action a :effect (forall (?x))))\n";
    imply_with_one_argument: "(define (domain d) (:derived (q ?x) (imply (p ?x))))\n";
    exists_without_variables: "(define (domain d) (:action a :precondition (exists (p ?x) (q ?x)) :effect (p)))\n";
    unknown_action_key: "(define (domain d) (:action a :parameters (?x) :pre (p ?x) :effect (p ?x)))\n";
    duplicate_precondition: "(define (domain d) (:action a :precondition (p) :precondition (q) :effect (r)))\n";
    increase_without_value: "(define (domain d) (:action a :effect (increase (total-cost))))\n";
    delete_of_a_conjunction: "(define (domain d) (:action a :effect (not (and (p) (q)))))\n";
    bad_number: "(define (problem p) (:domain d) (:init (= (total-cost) 1.5.3)) (:goal (p)))\n";
    metric_misspelled: "(define (problem p) (:domain d) (:goal (p)) (:metric minimise (total-cost)))\n";
    variable_in_objects: "(define (problem p) (:domain d) (:objects ?a - block) (:goal (p)))\n";
    disk_without_radius: "(define (domain d) (:shape robot (disk)))\n";
    box_with_four_sides: "(define (domain d) (:shape crate (box 1 2 3 4)))\n";
    rect_with_three_numbers: "(define (domain d) (:region floor (rect 0 0 6)))\n";
    robot_without_name: "(define (domain d) (:robot (:urdf \"fetch.urdf\")))\n";
    robot_urdf_not_a_string: "(define (domain d) (:robot fetch (:urdf fetch.urdf)))\n";
    robot_carry_without_values: "(define (domain d) (:robot fetch (:arm base_link gripper_link) (:carry)))\n";
    sampler_without_draw: "(define (domain d) (:sampler s :inputs (?o - block) :outputs (?p - pose2)))\n";
    sample_binding_without_sampler: "(define (domain d) (:action a :parameters (?p - pose2) :sample (?p) :effect (q)))\n";
    test_without_body: "(define (domain d) (:test (in-way ?o ?b)))\n";
    task_without_goal: "(define (tasks t) (:domain d) (:task (reach ?b - block) :weight 2))\n";
    task_weight_not_a_number: "(define (tasks t) (:domain d) (:task (reach ?b - block) :goal (reached ?b) :weight heavy))\n";
    subset_of_nothing: "(define (tasks t) (:domain d) (:task (load ?cs - (subset-of)) :goal (p)))\n";
    features_unknown_section: "(define (features f) (:domain d) (:graph (?x)))\n";
    nodes_without_variables: "(define (features f) (:domain d) (:nodes (std/pose ?x)))\n";
    scene_place_without_state: "(define (scene s) (:domain d) (:place (?b - block) :draw (std/uniform-pose floor)))\n";
    several_independent_errors: "(define (domain d)\n  (:predicats (p))\n  (:action a :parameters (?x - ) :effect (p))\n  (:action b :effect (not)))\n(define (problem q) (:domain d) (:objects 1x) (:goal (p)))\n";
    empty_file: "; nothing but a comment\n";
}
