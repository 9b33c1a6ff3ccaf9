; SYNTAX TEST "source.pddl" "PDDL: a typed blocks world with costs, a derived predicate and its problem"

; Blocks world, typed, with action costs.
; <- source.pddl comment.line.semicolon.atamp punctuation.definition.comment.atamp
; ^^^^^^ source.pddl comment.line.semicolon.atamp
(define (domain blocks)
; <- source.pddl punctuation.section.parens.begin.atamp
;^^^^^^ source.pddl keyword.control.define.atamp
;        ^^^^^^ storage.type.definition.atamp
;               ^^^^^^ entity.name.namespace.atamp
  (:requirements :strips :typing :equality :action-costs :derived-predicates)
;  ^^^^^^^^^^^^^ keyword.control.section.atamp
;                ^^^^^^^ constant.language.requirement.atamp
;                                                        ^^^^^^^^^^^^^^^^^^^ constant.language.requirement.atamp
  (:types block table - surface)
;  ^^^^^^ keyword.control.section.atamp
;         ^^^^^ entity.name.type.atamp
;               ^^^^^ entity.name.type.atamp
;                     ^ punctuation.separator.type.atamp
;                       ^^^^^^^ entity.name.type.atamp
  (:constants floor - table)
;             ^^^^^ - entity.name.type.atamp
;                     ^^^^^ entity.name.type.atamp
  (:predicates (on ?x - block ?y - (either block table)) (clear ?x - surface) (holding ?x - block) (hand-empty))
;  ^^^^^^^^^^^ keyword.control.section.atamp
;               ^^ entity.name.function.predicate.atamp
;                  ^^ variable.parameter.atamp
;                                   ^^^^^^ keyword.operator.type.atamp
;                                                ^^^^^ entity.name.type.atamp
;                                                         ^^^^^ entity.name.function.predicate.atamp
;                                                                                                   ^^^^^^^^^^ entity.name.function.predicate.atamp
  (:functions (total-cost) - number (weight ?b - block) - number)
;  ^^^^^^^^^^ keyword.control.section.atamp
;              ^^^^^^^^^^ entity.name.function.fluent.atamp
;                            ^^^^^^ entity.name.type.atamp
;                                    ^^^^^^ entity.name.function.fluent.atamp
  (:derived (above ?x ?y - surface) (or (on ?x ?y) (exists (?z - block) (and (on ?x ?z) (above ?z ?y)))))
;  ^^^^^^^^ keyword.control.section.atamp
;            ^^^^^ entity.name.function.predicate.atamp
;                                    ^^ keyword.operator.logical.atamp
;                                        ^^ entity.name.function.atamp
;                                                   ^^^^^^ keyword.operator.quantifier.atamp
;                                                                        ^^^ keyword.operator.logical.atamp
;                                                                                        ^^^^^ entity.name.function.atamp
  (:action unstack
;  ^^^^^^^ keyword.control.section.atamp
;          ^^^^^^^ entity.name.function.action.atamp
    :parameters (?x - block ?y - surface)
;   ^^^^^^^^^^^ keyword.other.key.atamp
;                           ^^ variable.parameter.atamp
;                                ^^^^^^^ entity.name.type.atamp
    :precondition (and (on ?x ?y) (clear ?x) (hand-empty) (not (= ?x ?y)))
;   ^^^^^^^^^^^^^ keyword.other.key.atamp
;                                                          ^^^ keyword.operator.logical.atamp
;                                                               ^ keyword.operator.comparison.atamp
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (hand-empty)) (not (on ?x ?y))
;   ^^^^^^^ keyword.other.key.atamp
;                 ^^^^^^^ entity.name.function.atamp
      (when (on ?y floor) (increase (total-cost) (weight ?x)))
;      ^^^^ keyword.control.conditional.atamp
;                          ^^^^^^^^ keyword.operator.assignment.atamp
;                                    ^^^^^^^^^^ entity.name.function.atamp
      (forall (?b - block) (when (imply (clear ?b) (holding ?b)) (decrease (total-cost) 1)))))
;      ^^^^^^ keyword.operator.quantifier.atamp
;                                 ^^^^^ keyword.operator.logical.atamp
;                                                                 ^^^^^^^^ keyword.operator.assignment.atamp
;                                                                                       ^ constant.numeric.atamp
  (:action put-down
;          ^^^^^^^^ entity.name.function.action.atamp
    :parameters (?x - block)
    :precondition (and (holding ?x) (>= (weight ?x) 0.5))
;                                    ^^ keyword.operator.comparison.atamp
;                                                   ^^^ constant.numeric.atamp
    :effect (and (on ?x floor) (clear ?x) (hand-empty) (not (holding ?x))
      (assign (weight ?x) (/ (weight ?x) 2)) (scale-up (total-cost) 2) (scale-down (total-cost) 2))))
;      ^^^^^^ keyword.operator.assignment.atamp
;                          ^ keyword.operator.arithmetic.atamp
;                                             ^^^^^^^^ keyword.operator.assignment.atamp
;                                                                       ^^^^^^^^^^ keyword.operator.assignment.atamp

(define (problem blocks-3)
;        ^^^^^^^ storage.type.definition.atamp
;                ^^^^^^^^ entity.name.namespace.atamp
;                       ^ - constant.numeric.atamp
  (:domain blocks)
;  ^^^^^^^ keyword.control.section.atamp
;          ^^^^^^ entity.name.namespace.atamp
  (:objects a b c - block)
;  ^^^^^^^^ keyword.control.section.atamp
;                   ^^^^^ entity.name.type.atamp
  (:init (on a floor) (on b a) (clear b) (clear c) (on c floor) (hand-empty)
;  ^^^^^ keyword.control.section.atamp
;         ^^ entity.name.function.atamp
    (= (total-cost) 0) (= (weight a) 1.5))
;    ^ keyword.operator.comparison.atamp
;                                    ^^^ constant.numeric.atamp
  (:goal (and (on a b) (on b c)))
;  ^^^^^ keyword.control.section.atamp
;         ^^^ keyword.operator.logical.atamp
  (:metric minimize (total-cost)))
;  ^^^^^^^ keyword.control.section.atamp
;          ^^^^^^^^ keyword.other.optimization.atamp
;                    ^^^^^^^^^^ entity.name.function.atamp
