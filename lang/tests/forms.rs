//! One test per language form: the source parses without a diagnostic and lowers to the
//! expected tree. Sources are inline; `parse_clean` is the one helper.

use atamp_lang::ast::*;

/// Parses `src`, asserting it yields no diagnostic at all, and returns its definitions.
fn parse_clean(src: &str) -> Vec<Definition> {
    let parsed = atamp_lang::parse(src);
    assert!(parsed.errors.is_empty(), "unexpected diagnostics: {:#?}", parsed.errors);
    parsed.file.definitions
}

fn domain(src: &str) -> Domain {
    match parse_clean(src).pop() {
        Some(Definition::Domain(d)) => d,
        other => panic!("expected a domain, got {other:?}"),
    }
}

fn only_section(src: &str) -> DomainSection {
    let mut d = domain(src);
    assert_eq!(d.sections.len(), 1, "{:#?}", d.sections);
    d.sections.remove(0)
}

fn names(items: &[Name]) -> Vec<&str> {
    items.iter().map(|n| n.text.as_str()).collect()
}

#[test]
fn requirements_keep_their_flags() {
    let DomainSection::Requirements(flags, _) =
        only_section("(define (domain d) (:requirements :strips :TYPING :action-costs))")
    else {
        panic!()
    };
    let texts: Vec<_> = flags.iter().map(|f| f.text.as_str()).collect();
    assert_eq!(texts, [":strips", ":TYPING", ":action-costs"]);
}

#[test]
fn types_with_either_and_implicit_object() {
    let DomainSection::Types(groups, _) =
        only_section("(define (domain d) (:types a b - (either c d) c d e))")
    else {
        panic!()
    };
    assert_eq!(groups.len(), 2);
    assert_eq!(names(&groups[0].items), ["a", "b"]);
    assert!(matches!(&groups[0].type_, Some(TypeRef::Either { types, .. }) if names(types) == ["c", "d"]));
    assert_eq!(names(&groups[1].items), ["c", "d", "e"]);
    assert!(groups[1].type_.is_none());
}

#[test]
fn constants_predicates_and_functions() {
    let d = domain(
        "(define (domain d) (:constants home - place)
           (:predicates (at ?x - thing ?p - place) (free))
           (:functions (total-cost) - number (dist ?a ?b - place)))",
    );
    let DomainSection::Constants(constants, _) = &d.sections[0] else { panic!() };
    assert_eq!(names(&constants[0].items), ["home"]);
    let DomainSection::Predicates(predicates, _) = &d.sections[1] else { panic!() };
    assert_eq!(predicates[0].parameters.len(), 2);
    assert!(predicates[1].parameters.is_empty());
    let DomainSection::Functions(functions, _) = &d.sections[2] else { panic!() };
    assert_eq!(functions.len(), 2);
    assert_eq!(functions[0].value_type.as_ref().map(|n| n.text.as_str()), Some("number"));
    assert!(functions[1].value_type.is_none());
}

#[test]
fn action_with_adl_condition_and_conditional_effect() {
    let DomainSection::Action(action) = only_section(
        "(define (domain d) (:action stop :parameters (?f - floor)
           :precondition (and (lift-at ?f) (not (= ?f ?f)) (or (p) (q))
             (imply (exists (?p - person) (origin ?p ?f)) (forall (?q) (served ?q))))
           :effect (and (forall (?p - person) (when (and (boarded ?p)) (and (not (boarded ?p)) (served ?p))))
             (increase (total-cost) (dist ?f ?f)))))",
    ) else {
        panic!()
    };
    assert_eq!(action.name.text, "stop");
    let Some(Condition::And(parts, _)) = &action.precondition else { panic!() };
    assert!(
        matches!(parts[1], Condition::Not(ref inner, _) if matches!(**inner, Condition::Compare(Comparison::Equal, ..)))
    );
    assert!(matches!(parts[2], Condition::Or(..)));
    assert!(matches!(parts[3], Condition::Imply(..)));
    let Some(Effect::And(effects, _)) = &action.effect else { panic!() };
    assert!(matches!(&effects[0], Effect::Forall(_, body, _) if matches!(**body, Effect::When(..))));
    assert!(
        matches!(&effects[1], Effect::Numeric(Assignment::Increase, target, Expression::Call(_), _) if target.function.text == "total-cost")
    );
}

#[test]
fn empty_precondition_and_bare_total_cost() {
    let DomainSection::Action(action) = only_section(
        "(define (domain d) (:action a :parameters () :precondition () :effect (increase total-cost 1)))",
    ) else {
        panic!()
    };
    assert!(action.precondition.is_none());
    assert!(
        matches!(&action.effect, Some(Effect::Numeric(_, t, Expression::Number(n), _)) if !t.parenthesised && n.value == 1.0)
    );
}

#[test]
fn derived_predicate() {
    let DomainSection::Derived(derived) =
        only_section("(define (domain d) (:derived (above ?x ?y) (or (on ?x ?y) (exists (?z) (and (on ?x ?z) (above ?z ?y))))))")
    else {
        panic!()
    };
    assert_eq!(derived.head.name.text, "above");
    assert!(matches!(derived.condition, Condition::Or(..)));
}

#[test]
fn keywords_and_names_are_case_insensitive() {
    let d = domain("(DEFINE (DOMAIN Blocks) (:PREDICATES (On ?X ?Y)) (:Action Stack :Parameters (?X) :Effect (AND (On ?X ?X))))");
    assert_eq!(d.name.text, "Blocks");
    assert!(d.name.is("blocks"));
}

#[test]
fn import_of_modules_and_files() {
    let DomainSection::Import(paths, _) =
        only_section(r#"(define (domain d) (:import std/geometry2d std/samplers "../common/shapes.atamp"))"#)
    else {
        panic!()
    };
    assert!(matches!(&paths[0], ModulePath::Module(n) if n.text == "std/geometry2d"));
    assert!(matches!(&paths[2], ModulePath::File(s) if s.value == "../common/shapes.atamp"));
}

#[test]
fn robot_from_urdf() {
    let DomainSection::Robot(robot) = only_section(
        r#"(define (domain d) (:robot fetch (:urdf "../fetch/fetch.urdf") (:base pose2) (:arm torso_lift_link gripper_link) (:carry 0.1 -1.2 1e-1)))"#,
    ) else {
        panic!()
    };
    let carry: Option<Vec<f64>> = robot.carry.as_ref().map(|values| values.iter().map(|v| v.value).collect());
    assert_eq!(carry, Some(vec![0.1, -1.2, 0.1]));
    assert_eq!(robot.name.text, "fetch");
    assert_eq!(robot.urdf.as_ref().map(|u| u.value.as_str()), Some("../fetch/fetch.urdf"));
    assert_eq!(robot.base.as_ref().map(|b| b.text.as_str()), Some("pose2"));
    assert!(
        matches!(&robot.arm, Some((from, to)) if from.text == "torso_lift_link" && to.text == "gripper_link")
    );
}

#[test]
fn continuous_state_declarations() {
    let DomainSection::State(groups, _) = only_section(
        "(define (domain d) (:state (pose ?b - body) - pose2 (arm-conf) - conf (mass ?b - body) - real))",
    ) else {
        panic!()
    };
    let types: Vec<_> = groups.iter().map(|g| g.value_type.as_ref().map(|t| t.text.as_str())).collect();
    assert_eq!(types, [Some("pose2"), Some("conf"), Some("real")]);
}

#[test]
fn every_shape() {
    let d = domain(
        "(define (domain d)
           (:shape robot (disk 0.25)) (:shape block (box 0.4 0.4)) (:shape crate (box 1 2 3))
           (:shape mug (cylinder 0.04 0.10)) (:shape arm (capsule 0.05 0.3))
           (:shape wedge (hull (0 0) (1 0) (0 1)))
           (:shape table (compound (at (pose2 0 0 0) (box 1 1)) (at (pose2 1 0 1.57) (disk 0.1))))
           (:shape gripper (link fetch gripper_link)))",
    );
    let shapes: Vec<&Shape> = d
        .sections
        .iter()
        .map(|s| match s {
            DomainSection::Shape(decl) => &decl.shape,
            _ => panic!(),
        })
        .collect();
    assert!(matches!(shapes[0], Shape::Disk(r, _) if r.value == 0.25));
    assert!(matches!(shapes[1], Shape::Box(sides, _) if sides.len() == 2));
    assert!(matches!(shapes[2], Shape::Box(sides, _) if sides.len() == 3));
    assert!(matches!(shapes[3], Shape::Cylinder(..)));
    assert!(matches!(shapes[4], Shape::Capsule(..)));
    assert!(matches!(shapes[5], Shape::Hull(points, _) if points.len() == 3));
    assert!(
        matches!(shapes[6], Shape::Compound(parts, _) if parts.len() == 2 && parts[1].0.values.len() == 3)
    );
    assert!(
        matches!(shapes[7], Shape::Link(robot, link, _) if robot.text == "fetch" && link.text == "gripper_link")
    );
}

#[test]
fn regions_plain_parameterised_and_computed_and_workspace() {
    let d = domain(
        "(define (domain d)
           (:region floor (rect 0 0 6 6))
           (:region (inside cabinet) (box 0.0 0.0 0.8 0.4 0.9 1.1))
           (:region (near ?c - container) (std/around ?c 0.5))
           (:workspace (rect -1 -1 7 7)))",
    );
    let DomainSection::Region(floor) = &d.sections[0] else { panic!() };
    assert!(floor.parameters.is_empty() && matches!(floor.body, RegionBody::Rect(..)));
    let DomainSection::Region(inside) = &d.sections[1] else { panic!() };
    assert!(matches!(&inside.parameters[..], [RegionArgument::Constant(c)] if c.text == "cabinet"));
    assert!(matches!(inside.body, RegionBody::Box(..)));
    let DomainSection::Region(near) = &d.sections[2] else { panic!() };
    assert!(matches!(&near.parameters[..], [RegionArgument::Variables(g)] if g.items[0].text == "c"));
    assert!(matches!(&near.body, RegionBody::Call(call) if call.function.text == "std/around"));
    assert!(
        matches!(&d.sections[3], DomainSection::Workspace(RegionBody::Rect(c, _), _) if c[0].value == -1.0)
    );
}

#[test]
fn an_observation_names_a_predicate_and_its_body() {
    let DomainSection::Observe(observation) =
        only_section("(define (domain d) (:observe (in ?i - item ?c - box) (std/inside ?i (inside ?c))))")
    else {
        panic!()
    };
    assert_eq!(observation.head.name.text, "in");
    assert_eq!(observation.head.parameters.len(), 2);
    assert!(matches!(&observation.body, Expression::Call(call) if call.function.text == "std/inside"));
}

#[test]
fn a_union_region_holds_literal_and_computed_parts() {
    let d = domain(
        "(define (domain d)
           (:region stock (union (box 0 0 0 1 1 1) (union (rect 0 0 1 1)) (inside cabinet))))",
    );
    let DomainSection::Region(stock) = &d.sections[0] else { panic!() };
    let RegionBody::Union(parts, _) = &stock.body else { panic!("{:?}", stock.body) };
    assert!(matches!(
        &parts[..],
        [RegionBody::Box(..), RegionBody::Union(inner, _), RegionBody::Call(call)]
            if matches!(&inner[..], [RegionBody::Rect(..)]) && call.function.text == "inside"
    ));
}

#[test]
fn tests_and_samplers() {
    let d = domain(
        "(define (domain d)
           (:test (in-way ?o - block ?b - block) (std/blocks-route (pose robot) ?b ?o))
           (:sampler clear-spot :inputs (?o - block) :outputs (?p - pose2)
             :draw (std/uniform-pose floor) :certifies (std/collision-free ?o ?p)))",
    );
    let DomainSection::Test(test) = &d.sections[0] else { panic!() };
    assert_eq!(test.head.name.text, "in-way");
    assert!(matches!(&test.body, Expression::Call(c) if c.arguments.len() == 3));
    let DomainSection::Sampler(sampler) = &d.sections[1] else { panic!() };
    assert_eq!(sampler.inputs[0].items[0].text, "o");
    assert_eq!(sampler.outputs[0].items[0].text, "p");
    assert!(sampler.draw.is_some() && sampler.certifies.is_some());
}

#[test]
fn action_sample_motion_and_cost() {
    let DomainSection::Action(action) = only_section(
        "(define (domain d) (:action move-aside :parameters (?o - block ?p - pose2)
           :sample (?p clear-spot ?o)
           :effect (and (assign (pose ?o) ?p) (forall (?b - block) (not (in-way ?o ?b))))
           :motion (std/base-round-trip robot ?o)
           :cost (+ 200 (std/path-length))))",
    ) else {
        panic!()
    };
    assert_eq!(action.samples.len(), 1);
    assert_eq!(action.samples[0].sampler.text, "clear-spot");
    assert_eq!(action.samples[0].outputs[0].text, "p");
    assert!(matches!(&action.motion, Some(Expression::Call(c)) if c.function.text == "std/base-round-trip"));
    assert!(
        matches!(&action.cost, Some(Expression::Arithmetic(ArithmeticOperator::Add, operands, _)) if operands.len() == 2)
    );
}

#[test]
fn problem_with_values_goal_and_metric() {
    let Some(Definition::Problem(problem)) = parse_clean(
        "(define (problem p1) (:domain d) (:requirements :typing) (:objects a b - block r - robot)
           (:init (clear a) (= (total-cost) 0) (= (pose a) (pose2 1.5 2 0)))
           (:goal (and (on a b) (not (clear b)))) (:metric minimize (total-cost)))",
    )
    .pop() else {
        panic!()
    };
    assert_eq!(problem.domain().map(|d| d.text.as_str()), Some("d"));
    let ProblemSection::Init(init, _) = &problem.sections[3] else { panic!() };
    assert!(matches!(&init[0], InitElement::Fact(a) if a.predicate.text == "clear"));
    assert!(
        matches!(&init[2], InitElement::Value(t, Expression::Call(c), _) if t.function.text == "pose" && c.arguments.len() == 3)
    );
    assert!(matches!(&problem.sections[5], ProblemSection::Metric(Optimization::Minimize, ..)));
}

#[test]
fn tasks_over_types_and_class_subsets_with_weights() {
    let Some(Definition::Tasks(tasks)) = parse_clean(
        "(define (tasks chores) (:domain cabinet)
           (:task (load ?cs - (subset-of mug bottle bowl))
             :goal (forall (?i - item) (imply (member-of ?i ?cs) (in ?i cabinet))) :weight 2)
           (:task (reach ?b - block) :goal (reached ?b)))",
    )
    .pop() else {
        panic!()
    };
    assert_eq!(tasks.domain.as_ref().map(|d| d.text.as_str()), Some("cabinet"));
    assert!(
        matches!(&tasks.tasks[0].parameters[0].type_, Some(TaskParameterType::SubsetOf(c, _)) if names(c) == ["mug", "bottle", "bowl"])
    );
    assert_eq!(tasks.tasks[0].weight.as_ref().map(|w| w.value), Some(2.0));
    assert!(
        matches!(&tasks.tasks[1].parameters[0].type_, Some(TaskParameterType::Type(TypeRef::Name(n))) if n.text == "block")
    );
    assert!(tasks.tasks[1].weight.is_none());
}

#[test]
fn features_with_nodes_edges_include_and_options() {
    let Some(Definition::Features(features)) = parse_clean(
        "(define (features g) (:domain cabinet)
           (:nodes (?x - (either item container)) :include (fetch)
             (std/one-hot-kind ?x) (std/pose ?x) (std/distance ?x fetch))
           (:edges (?x ?y) (std/distance ?x ?y) (std/count-between ?x ?y item :ignore same-class)))",
    )
    .pop() else {
        panic!()
    };
    assert_eq!(names(&features.nodes[0].include), ["fetch"]);
    assert_eq!(features.nodes[0].features.len(), 3);
    let count = &features.edges[0].features[1];
    assert_eq!(count.options[0].key.text, "ignore");
    assert!(matches!(&count.options[0].value, Some(Expression::Name(n)) if n.text == "same-class"));
}

#[test]
fn scenes_explicit_and_generated() {
    let Some(Definition::Scene(scene)) = parse_clean(
        "(define (scene random-room) (:domain namo) (:objects b1 b2 - block)
           (:init (= (pose robot) (pose2 0.5 0.5 0)))
           (:place (?b - block) :state (pose ?b) :draw (std/uniform-pose floor)
             :certifies (std/collision-free ?b) :attempts 1000))",
    )
    .pop() else {
        panic!()
    };
    let SceneSection::Place(place) = &scene.sections[3] else { panic!() };
    assert_eq!(place.state.as_ref().map(|s| s.function.text.as_str()), Some("pose"));
    assert_eq!(place.attempts.as_ref().map(|a| a.value), Some(1000.0));
}

#[test]
fn several_definitions_in_one_file() {
    let definitions = parse_clean(
        "; a domain and its problem\n(define (domain d) (:predicates (p)))\n(define (problem q) (:domain d) (:init) (:goal (p)))",
    );
    assert_eq!(definitions.len(), 2);
}

#[test]
fn spans_point_at_the_source() {
    let src = "(define (domain d) (:predicates (holding ?x)))";
    let d = domain(src);
    let DomainSection::Predicates(predicates, _) = &d.sections[0] else { panic!() };
    let span = predicates[0].name.span;
    assert_eq!(&src[span.start..span.end], "holding");
    let span = predicates[0].span;
    assert_eq!(&src[span.start..span.end], "(holding ?x)");
}

#[test]
fn modules_declare_builtins() {
    let Some(Definition::Module(module)) = parse_clean(
        r#"(define (module std/geometry2d)
             (:builtin (count-between ?a ?b - object ?kind - type) - real :width 1 :options (ignore) :doc "count")
             (:builtin (one-hot-type ?x - object) - real :width classes)
             (:builtin (path-length) - real))"#,
    )
    .pop() else {
        panic!()
    };
    assert_eq!(module.name.text, "std/geometry2d");
    assert_eq!(module.builtins.len(), 3);
    let count = &module.builtins[0];
    assert_eq!(count.signature.parameters.len(), 2);
    assert_eq!(count.result.as_ref().map(|r| r.text.as_str()), Some("real"));
    assert!(matches!(&count.width, Some(Expression::Number(n)) if n.value == 1.0));
    assert_eq!(names(&count.options), ["ignore"]);
    assert_eq!(count.doc.as_ref().map(|d| d.value.as_str()), Some("count"));
    assert!(matches!(&module.builtins[1].width, Some(Expression::Name(n)) if n.text == "classes"));
}
