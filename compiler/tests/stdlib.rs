//! The embedded stdlib: every module parses and checks cleanly, every builtin's signature is
//! read, and calls are checked against it.

use atamp_compiler::stdlib::{stdlib, Kind, Width, MODULES};
use atamp_compiler::{check_files, FileId};

#[test]
fn every_embedded_module_parses_and_checks_cleanly() {
    for (name, source) in MODULES {
        let parsed = atamp_lang::parse(source);
        assert!(parsed.errors.is_empty(), "{name}: {:#?}", parsed.errors);
        let checked = check_files(&[(FileId(0), &parsed.file)]);
        assert!(checked.errors.is_empty(), "{name}: {:#?}", checked.errors);
        let declared = parsed
            .file
            .definitions
            .iter()
            .map(|d| match d {
                atamp_lang::ast::Definition::Module(m) => m.builtins.len(),
                _ => 0,
            })
            .sum::<usize>();
        let read = stdlib().builtins.values().filter(|s| s.module == *name).count();
        assert_eq!(read, declared, "{name}: a builtin's signature did not read");
    }
}

#[test]
fn signatures_carry_kinds_widths_and_options() {
    let count = &stdlib().builtins["std/count-between"];
    assert_eq!(count.parameters, [vec![Kind::Object], vec![Kind::Object], vec![Kind::Type]]);
    assert_eq!(count.result, Kind::Real);
    assert_eq!(count.width, Some(Width::Fixed(1)));
    assert_eq!(count.options, ["ignore", "clearance"]);
    assert_eq!(stdlib().builtins["std/one-hot-type"].width, Some(Width::Classes));
    assert_eq!(stdlib().builtins["std/position"].width, Some(Width::Position));
    assert_eq!(stdlib().builtins["std/heading"].width, Some(Width::Fixed(2)));
    assert_eq!(stdlib().builtins["std/uniform-pose"].result, Kind::Pose);
}

fn errors(src: &str) -> Vec<String> {
    let parsed = atamp_lang::parse(src);
    assert!(!parsed.has_errors(), "{:?}", parsed.errors);
    check_files(&[(FileId(0), &parsed.file)]).errors.iter().map(|e| e.code().to_string()).collect()
}

#[test]
fn calls_are_checked_against_signatures() {
    let header = "(define (domain d) (:import std/geometry2d std/samplers) (:types body) (:region floor (rect 0 0 1 1))";
    assert!(errors(&format!("{header} (:test (t ?a ?b - body) (std/blocks-route ?a ?b ?a)))")).is_empty());
    assert_eq!(
        errors(&format!("{header} (:test (t ?a ?b - body) (std/blocks-route ?a ?b)))")),
        ["atamp::types::arity"]
    );
    assert_eq!(
        errors(&format!("{header} (:test (t ?a - body) (std/blocks-route ?a floor ?a)))")),
        ["atamp::types::expression_kind"]
    );
    assert_eq!(
        errors(&format!(
            "{header} (:sampler s :inputs () :outputs (?p - pose2) :draw (std/distance floor floor)))"
        )),
        ["atamp::types::expression_kind", "atamp::types::expression_kind", "atamp::types::expression_kind"]
    );
}

#[test]
fn feature_widths_follow_the_domain() {
    let src =
        "(define (domain d) (:types block - movable movable robot - body) (:state (pose ?b - body) - pose2))
               (define (features f) (:domain d)
                 (:nodes (?x - body) (std/one-hot-type ?x) (std/pose ?x) (std/distance ?x ?x))
                 (:edges (?x ?y - body) (std/distance ?x ?y) (std/count-between ?x ?y movable)))";
    let parsed = atamp_lang::parse(src);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    assert!(checked.errors.is_empty(), "{:#?}", checked.errors);
    let featurisation = &checked.program.featurisations[0];
    // one-hot over block, movable, robot, body (4) + pose2 (3) + distance (1).
    assert_eq!(featurisation.node_width, 8);
    assert_eq!(featurisation.edge_width, 2);
    // Editing the definition changes the widths.
    let edited = src.replace("(std/pose ?x) ", "");
    let parsed = atamp_lang::parse(&edited);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    assert_eq!(checked.program.featurisations[0].node_width, 5);
}

#[test]
fn task_weights_are_normalised_and_subsets_recorded() {
    let src = "(define (domain d) (:types mug bowl - item) (:constants shelf - object) (:predicates (in ?i - item ?c)))
               (define (tasks t) (:domain d)
                 (:task (load ?cs - (subset-of mug bowl)) :goal (forall (?i - item) (imply (member-of ?i ?cs) (in ?i shelf))) :weight 3)
                 (:task (tidy) :goal (and)))";
    let parsed = atamp_lang::parse(src);
    let checked = check_files(&[(FileId(0), &parsed.file)]);
    assert!(checked.errors.is_empty(), "{:#?}", checked.errors);
    let tasks = &checked.program.task_distributions[0].tasks;
    assert_eq!((tasks[0].weight, tasks[0].share), (3.0, 0.75));
    assert_eq!((tasks[1].weight, tasks[1].share), (1.0, 0.25));
    assert!(
        matches!(&tasks[0].parameters[..], [atamp_compiler::ir::TaskParameter::SubsetOf(classes)] if classes.len() == 2)
    );
    let text = format!("{:?}", tasks[0].goal);
    assert!(text.contains("MemberOf"), "{text}");
}
