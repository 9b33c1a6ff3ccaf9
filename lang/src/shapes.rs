//! The expected shape of each form, shown in help lines when a form does not parse:
//! "expected `(:action NAME :parameters (…) …)`".

/// The shape of the form whose head is `head` (a section keyword, `define`, or an operator
/// such as `forall`), matched case-insensitively.
pub fn shape_of(head: &str) -> Option<&'static str> {
    let shape = match crate::fold::fold(head).as_ref() {
        "define" => "(define (domain NAME) SECTION…)",
        "domain" => "(domain NAME)",
        "problem" => "(problem NAME)",
        "tasks" => "(tasks NAME)",
        "features" => "(features NAME)",
        "scene" => "(scene NAME)",
        "module" => "(module std/NAME)",
        ":builtin" => "(:builtin (NAME ?x - KIND …) - RESULT :width N :options (WORD…) :doc \"…\")",
        ":requirements" => "(:requirements :strips :typing …)",
        ":types" => "(:types NAME… - PARENT …)",
        ":constants" => "(:constants NAME… - TYPE …)",
        ":objects" => "(:objects NAME… - TYPE …)",
        ":predicates" => "(:predicates (NAME ?x - TYPE …) …)",
        ":functions" => "(:functions (NAME ?x - TYPE …) … - number)",
        ":action" => "(:action NAME :parameters (?x - TYPE …) :precondition CONDITION :effect EFFECT)",
        ":derived" => "(:derived (NAME ?x - TYPE …) CONDITION)",
        ":domain" => "(:domain NAME)",
        ":init" => "(:init (PREDICATE OBJECT…) (= (FUNCTION OBJECT…) VALUE) …)",
        ":goal" => "(:goal CONDITION)",
        ":metric" => "(:metric minimize (total-cost))",
        ":import" => "(:import std/MODULE \"relative/file.atamp\" …)",
        ":robot" => "(:robot NAME (:urdf \"FILE\") (:base pose2) (:arm FROM-LINK TO-LINK) (:carry Q…))",
        ":urdf" => "(:urdf \"FILE\")",
        ":base" => "(:base pose2)",
        ":arm" => "(:arm FROM-LINK TO-LINK)",
        ":carry" => "(:carry JOINT-VALUE…), one value per joint of the arm",
        ":state" => "(:state (NAME ?x - TYPE …) - VALUE-TYPE)",
        ":shape" => "(:shape TYPE-OR-OBJECT SHAPE), e.g. (:shape robot (disk 0.25))",
        ":region" => "(:region NAME (rect X-MIN Y-MIN X-MAX Y-MAX))",
        ":workspace" => "(:workspace (rect X-MIN Y-MIN X-MAX Y-MAX))",
        ":test" => "(:test (NAME ?x - TYPE …) EXPRESSION)",
        ":observe" => "(:observe (PREDICATE ?x - TYPE …) EXPRESSION)",
        ":sampler" => "(:sampler NAME :inputs (?x - TYPE …) :outputs (?p - TYPE) :draw EXPRESSION)",
        ":task" => "(:task (NAME ?x - TYPE …) :goal CONDITION :weight NUMBER)",
        ":nodes" => "(:nodes (?x - TYPE) :include (OBJECT…) FEATURE…)",
        ":edges" => "(:edges (?x ?y - TYPE) FEATURE…)",
        ":place" => "(:place (?x - TYPE) :state (FUNCTION ?x) :draw EXPRESSION)",
        "and" => "(and ITEM…)",
        "or" => "(or CONDITION…)",
        "not" => "(not CONDITION)",
        "imply" => "(imply CONDITION CONDITION)",
        "exists" => "(exists (?x - TYPE …) CONDITION)",
        "forall" => "(forall (?x - TYPE …) BODY)",
        "when" => "(when CONDITION EFFECT)",
        "either" => "(either TYPE TYPE …)",
        "assign" | "increase" | "decrease" | "scale-up" | "scale-down" => {
            "(increase (FUNCTION ARG…) EXPRESSION)"
        }
        "=" | "<" | "<=" | ">" | ">=" => "(= EXPRESSION EXPRESSION)",
        "disk" => "(disk RADIUS)",
        "box" => "(box X Y) or (box X Y Z)",
        "rect" => "(rect X-MIN Y-MIN X-MAX Y-MAX)",
        "cylinder" => "(cylinder RADIUS HEIGHT)",
        "capsule" => "(capsule RADIUS HEIGHT)",
        "hull" => "(hull (X Y) (X Y) …)",
        "compound" => "(compound (at (pose2 X Y THETA) SHAPE) …)",
        "at" => "(at (pose2 X Y THETA) SHAPE)",
        "link" => "(link ROBOT LINK)",
        "pose2" => "(pose2 X Y THETA)",
        "pose3" => "(pose3 X Y Z ROLL PITCH YAW)",
        "subset-of" => "(subset-of TYPE…)",
        _ => return None,
    };
    Some(shape)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_section_of_every_definition_has_a_shape() {
        for kind in crate::diagnostic::DefinitionKind::ALL {
            assert!(shape_of(kind.keyword()).is_some(), "{kind}");
            for section in kind.sections() {
                assert!(shape_of(section).is_some(), "{section}");
            }
        }
    }
}
