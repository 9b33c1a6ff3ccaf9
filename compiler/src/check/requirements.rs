//! Requirement flags, checked leniently as Fast Downward does: atamp reads what a file uses,
//! whatever it declares. A used but undeclared flag, or a declared but unused one, is a warning
//! with a fix; only when the file has a `:requirements` section at all (a file without one has
//! opted out of declaring).

use atamp_lang::ast::DomainSection;
use atamp_lang::{fold, KNOWN_REQUIREMENTS};

use super::reporter::Reporter;
use crate::diagnostic::CompileErrorKind;

/// What a domain's formulas use.
#[derive(Clone, Debug, Default)]
pub struct Usage {
    /// Typed parameters, objects or types.
    pub typing: bool,
    /// `not` in a precondition.
    pub negation: bool,
    /// `or` or `imply` in a precondition.
    pub disjunction: bool,
    /// `exists` in a precondition.
    pub existential: bool,
    /// `forall` in a precondition.
    pub universal: bool,
    /// `when`, or `forall` in an effect.
    pub conditional_effects: bool,
    /// `=` between objects.
    pub equality: bool,
    /// `(increase (total-cost) …)`.
    pub action_costs: bool,
    /// `:derived` rules.
    pub derived: bool,
    /// Numeric functions other than `total-cost`, or numeric comparisons.
    pub numeric: bool,
}

/// The flags each use needs, what the use is called in messages, and whether it is used.
fn needs(usage: &Usage) -> [(&'static str, &'static str, bool); 10] {
    [
        (":typing", "a typed name", usage.typing),
        (":negative-preconditions", "a negative precondition", usage.negation),
        (":disjunctive-preconditions", "an `or` or `imply` precondition", usage.disjunction),
        (":existential-preconditions", "an `exists` precondition", usage.existential),
        (":universal-preconditions", "a `forall` precondition", usage.universal),
        (":conditional-effects", "a conditional effect", usage.conditional_effects),
        (":equality", "an `=` between objects", usage.equality),
        (":action-costs", "an increase of `total-cost`", usage.action_costs),
        (":derived-predicates", "a `:derived` rule", usage.derived),
        (":numeric-fluents", "a numeric function", usage.numeric),
    ]
}

/// The flags a declared flag stands for.
fn expands(flag: &str) -> &'static [&'static str] {
    match flag {
        ":adl" => &[
            ":strips",
            ":typing",
            ":negative-preconditions",
            ":disjunctive-preconditions",
            ":equality",
            ":existential-preconditions",
            ":universal-preconditions",
            ":conditional-effects",
        ],
        ":quantified-preconditions" => &[":existential-preconditions", ":universal-preconditions"],
        ":fluents" => &[":numeric-fluents", ":object-fluents"],
        // Every other known flag stands for itself.
        _ => KNOWN_REQUIREMENTS
            .iter()
            .position(|known| *known == flag)
            .map_or(&[], |index| &KNOWN_REQUIREMENTS[index..=index]),
    }
}

/// Warns about missing and unused flags; returns the declared flags, folded.
pub fn check_requirements(
    sections: &[DomainSection],
    usage: &Usage,
    reporter: &mut Reporter<'_>,
) -> Vec<String> {
    let mut declared = Vec::new();
    let mut section_span = None;
    for section in sections {
        if let DomainSection::Requirements(flags, span) = section {
            section_span.get_or_insert(*span);
            declared.extend(flags.iter().map(|f| (fold(&f.text).into_owned(), f.span)));
        }
    }
    let Some(section_span) = section_span else {
        return Vec::new();
    };
    let covered: Vec<&str> = declared.iter().flat_map(|(flag, _)| expands(flag).iter().copied()).collect();
    let needs = needs(usage);
    for (flag, used_by, used) in needs {
        if used && !covered.contains(&flag) {
            reporter.error(CompileErrorKind::MissingRequirement { flag, used_by }, section_span);
        }
    }
    for (flag, span) in &declared {
        let parts = expands(flag);
        // `:strips` is the baseline, and unknown flags were reported by the parser.
        if parts.is_empty() || parts.contains(&":strips") || parts.contains(&":object-fluents") {
            continue;
        }
        let used = parts.iter().any(|part| needs.iter().any(|(f, _, used)| f == part && *used));
        if !used {
            reporter.error(CompileErrorKind::UnusedRequirement { flag: flag.clone() }, *span);
        }
    }
    declared.into_iter().map(|(flag, _)| flag).collect()
}
