//! The sections of domains and problems that are lowered without pest.

use super::condition::{atom_formula, condition, effect, expression, function_term};
use super::tokens::{self, all, atom, keyword_list, list};
use super::typed::{atom_skeleton, function_groups, typed_list};
use crate::ast::{Action, DomainSection, InitElement, ProblemSection, Requirement};
use crate::cst::Item;
use crate::diagnostic::{closest, ParseError, ParseErrorKind};
use crate::fold::fold;
use crate::lower::KNOWN_REQUIREMENTS;

/// A domain section, or `None` for the grammar to read. Diagnostics lowering finds (unknown
/// requirement flags) are appended to `errors` only when the section is lowered here.
pub(crate) fn domain_section(src: &str, item: &Item, errors: &mut Vec<ParseError>) -> Option<DomainSection> {
    let (head, rest) = head_keyword(src, item)?;
    let span = item.span;
    Some(match fold(head).as_ref() {
        ":requirements" => DomainSection::Requirements(requirements(src, rest, errors)?, span),
        ":types" => DomainSection::Types(typed_list(src, item, rest, tokens::name)?, span),
        ":constants" => DomainSection::Constants(typed_list(src, item, rest, tokens::name)?, span),
        ":predicates" => DomainSection::Predicates(all(rest, |skeleton| atom_skeleton(src, skeleton))?, span),
        ":functions" => DomainSection::Functions(function_groups(src, item, rest)?, span),
        ":action" => DomainSection::Action(action(src, item)?),
        _ => return None,
    })
}

/// A problem section, or `None` for the grammar to read.
pub(crate) fn problem_section(
    src: &str,
    item: &Item,
    errors: &mut Vec<ParseError>,
) -> Option<ProblemSection> {
    let (head, mut rest) = head_keyword(src, item)?;
    let span = item.span;
    Some(match fold(head).as_ref() {
        ":domain" => {
            let name = tokens::name(src, rest.next()?)?;
            rest.next().is_none().then_some(())?;
            ProblemSection::Domain(name, span)
        }
        ":requirements" => ProblemSection::Requirements(requirements(src, rest, errors)?, span),
        ":objects" => ProblemSection::Objects(typed_list(src, item, rest, tokens::name)?, span),
        ":init" => ProblemSection::Init(all(rest, |element| init_element(src, element))?, span),
        ":goal" => {
            let goal = condition(src, rest.next()?)?;
            rest.next().is_none().then_some(())?;
            ProblemSection::Goal(goal, span)
        }
        _ => return None,
    })
}

/// A section's keyword (an atom starting with `:`, which is never a name) and its other items.
fn head_keyword<'s, 'i>(
    src: &'s str,
    item: &'i Item,
) -> Option<(&'s str, impl Iterator<Item = &'i Item> + Clone)> {
    let mut children = list(item)?;
    let head = atom(src, children.next()?)?;
    head.starts_with(':').then_some((head, children))
}

/// `requirement*`; unknown flags are warnings, as the grammar's lowering makes them.
fn requirements<'i>(
    src: &str,
    flags: impl Iterator<Item = &'i Item>,
    errors: &mut Vec<ParseError>,
) -> Option<Vec<Requirement>> {
    let mut requirements = Vec::new();
    let mut warnings = Vec::new();
    for flag in flags {
        let text = atom(src, flag)?;
        if !text.strip_prefix(':').is_some_and(tokens::is_name) {
            return None;
        }
        if !KNOWN_REQUIREMENTS.iter().any(|known| known.eq_ignore_ascii_case(text)) {
            let suggestion = closest(text, KNOWN_REQUIREMENTS);
            warnings.push(ParseError::new(
                ParseErrorKind::UnknownRequirement { found: text.to_string(), suggestion },
                flag.span,
            ));
        }
        requirements.push(Requirement { text: text.to_string(), span: flag.span });
    }
    errors.append(&mut warnings);
    Some(requirements)
}

/// `action` with only `:parameters`, `:precondition` and `:effect` keys, each at most once.
fn action(src: &str, item: &Item) -> Option<Action> {
    let mut parts = keyword_list(src, item, ":action")?;
    let name = tokens::name(src, parts.next()?)?;
    let mut action = Action {
        name,
        parameters: Vec::new(),
        precondition: None,
        effect: None,
        samples: Vec::new(),
        motion: None,
        cost: None,
        span: item.span,
    };
    let mut seen = [false; 3];
    while let Some(key) = parts.next() {
        let key = atom(src, key)?;
        let value = parts.next()?;
        let slot =
            [":parameters", ":precondition", ":effect"].iter().position(|k| k.eq_ignore_ascii_case(key))?;
        if std::mem::replace(&mut seen[slot], true) {
            return None;
        }
        let empty = list(value)?.next().is_none();
        match slot {
            0 => action.parameters = typed_list(src, value, list(value)?, tokens::variable)?,
            1 if empty => {}
            1 => action.precondition = Some(condition(src, value)?),
            _ if empty => {}
            _ => action.effect = Some(effect(src, value)?),
        }
    }
    Some(action)
}

/// `init_element`: `(= FUNCTION-TERM EXPRESSION)` or a fact.
fn init_element(src: &str, item: &Item) -> Option<InitElement> {
    let mut children = list(item)?;
    if atom(src, children.next()?)? != "=" {
        return atom_formula(src, item).map(InitElement::Fact);
    }
    let (target, value) = (children.next()?, children.next()?);
    children.next().is_none().then_some(())?;
    Some(InitElement::Value(function_term(src, target)?, expression(src, value)?, item.span))
}
