//! What each requirement flag atamp knows means, for hovers and completion: PDDL's definitions
//! in a line each.

/// The meaning of `flag` (written with its colon, any case), if atamp knows the flag.
pub fn meaning(flag: &str) -> Option<&'static str> {
    let flag = flag.to_ascii_lowercase();
    Some(match flag.as_str() {
        ":strips" => "Basic STRIPS: actions with positive preconditions and add and delete effects.",
        ":typing" => "Typed objects, parameters and variables: `(:types …)` and `?x - type`.",
        ":negative-preconditions" => "`(not …)` in preconditions and goals.",
        ":disjunctive-preconditions" => "`(or …)` and `(imply …)` in preconditions and goals.",
        ":equality" => "The built-in predicate `(= ?x ?y)` on objects.",
        ":existential-preconditions" => "`(exists (?x - t) …)` in preconditions and goals.",
        ":universal-preconditions" => "`(forall (?x - t) …)` in preconditions and goals.",
        ":quantified-preconditions" => "Both `exists` and `forall` in preconditions and goals.",
        ":conditional-effects" => "`(when CONDITION EFFECT)` and `(forall (?x) EFFECT)` in effects.",
        ":adl" => "All of :strips, :typing, :negative-preconditions, :disjunctive-preconditions, :equality, :quantified-preconditions and :conditional-effects.",
        ":action-costs" => "A `(total-cost)` function increased by actions' effects, minimised by the metric (atamp's `:cost` too).",
        ":derived-predicates" => "Predicates defined by `(:derived (p ?x) CONDITION)` rules rather than by effects.",
        ":numeric-fluents" => "Numeric functions whose values actions change, compared in conditions.",
        ":fluents" => "Numeric and object fluents (PDDL 3.1's name for both).",
        ":object-fluents" => "Functions whose values are objects.",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_known_flag_has_a_meaning() {
        for flag in atamp_lang::KNOWN_REQUIREMENTS {
            assert!(super::meaning(flag).is_some(), "{flag}");
        }
    }
}
