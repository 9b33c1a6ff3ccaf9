//! Conditions, effects and the simple expressions of PDDL (numbers, variables, names,
//! arithmetic and calls of plain arguments), in the grammar's order of alternatives.

use super::tokens::{self, all, atom, list};
use super::typed::typed_list;
use crate::ast::{
    ArithmeticOperator, Assignment, Atom, Call, Comparison, Condition, Effect, Expression, FunctionTerm,
    TypedVariables,
};
use crate::cst::Item;
use crate::grammar::CONNECTIVES;

fn is_connective(word: &str) -> bool {
    keyword(word).is_some()
}

/// The connective `word` spells, ignoring case, as the grammar's keywords do.
fn keyword(word: &str) -> Option<&'static str> {
    CONNECTIVES.iter().copied().find(|c| c.eq_ignore_ascii_case(word))
}

/// A list's head atom and the rest of its children.
fn head_and_rest<'s, 'i>(
    src: &'s str,
    item: &'i Item,
) -> Option<(&'s str, impl Iterator<Item = &'i Item> + Clone)> {
    let mut children = list(item)?;
    let head = atom(src, children.next()?)?;
    Some((head, children))
}

/// Exactly one item of `items`.
fn only<'i>(mut items: impl Iterator<Item = &'i Item>) -> Option<&'i Item> {
    let first = items.next()?;
    items.next().is_none().then_some(first)
}

/// Exactly two items of `items`.
fn pair<'i>(mut items: impl Iterator<Item = &'i Item>) -> Option<(&'i Item, &'i Item)> {
    let (first, second) = (items.next()?, items.next()?);
    items.next().is_none().then_some((first, second))
}

/// `(?x - TYPE …)` of a quantifier.
fn quantified_variables(src: &str, item: &Item) -> Option<TypedVariables> {
    typed_list(src, item, list(item)?, tokens::variable)
}

/// `atom`: `(PREDICATE TERM…)`, its predicate not a connective.
pub(crate) fn atom_formula(src: &str, item: &Item) -> Option<Atom> {
    let mut children = list(item)?;
    let head = children.next()?;
    let predicate = tokens::name(src, head)?;
    if is_connective(&predicate.text) {
        return None;
    }
    let arguments = all(children, |child| tokens::term(src, child))?;
    Some(Atom { predicate, arguments, span: item.span })
}

/// `condition`
pub(crate) fn condition(src: &str, item: &Item) -> Option<Condition> {
    let (head, rest) = head_and_rest(src, item)?;
    let span = item.span;
    let word = keyword(head).unwrap_or(head);
    Some(match word {
        "and" => Condition::And(all(rest, |c| condition(src, c))?, span),
        "or" => Condition::Or(all(rest, |c| condition(src, c))?, span),
        "not" => Condition::Not(Box::new(condition(src, only(rest)?)?), span),
        "imply" => {
            let (antecedent, consequent) = pair(rest)?;
            Condition::Imply(
                Box::new(condition(src, antecedent)?),
                Box::new(condition(src, consequent)?),
                span,
            )
        }
        "exists" | "forall" => {
            let (variables, body) = pair(rest)?;
            let variables = quantified_variables(src, variables)?;
            let body = Box::new(condition(src, body)?);
            if word == "exists" {
                Condition::Exists(variables, body, span)
            } else {
                Condition::Forall(variables, body, span)
            }
        }
        "=" | "<" | "<=" | ">" | ">=" => {
            let operator = match head {
                "<" => Comparison::Less,
                "<=" => Comparison::LessEqual,
                ">" => Comparison::Greater,
                ">=" => Comparison::GreaterEqual,
                _ => Comparison::Equal,
            };
            let (left, right) = pair(rest)?;
            Condition::Compare(
                operator,
                Box::new(expression(src, left)?),
                Box::new(expression(src, right)?),
                span,
            )
        }
        _ => Condition::Atom(atom_formula(src, item)?),
    })
}

/// `effect`
pub(crate) fn effect(src: &str, item: &Item) -> Option<Effect> {
    let (head, rest) = head_and_rest(src, item)?;
    let span = item.span;
    let word = keyword(head).unwrap_or_default();
    let assignment = match word {
        "assign" => Some(Assignment::Assign),
        "increase" => Some(Assignment::Increase),
        "decrease" => Some(Assignment::Decrease),
        "scale-up" => Some(Assignment::ScaleUp),
        "scale-down" => Some(Assignment::ScaleDown),
        _ => None,
    };
    if let Some(operator) = assignment {
        let (target, value) = pair(rest)?;
        let target = Box::new(function_term(src, target)?);
        return Some(Effect::Numeric(operator, target, expression(src, value)?, span));
    }
    Some(match word {
        "and" => Effect::And(all(rest, |e| effect(src, e))?, span),
        "forall" => {
            let (variables, body) = pair(rest)?;
            Effect::Forall(quantified_variables(src, variables)?, Box::new(effect(src, body)?), span)
        }
        "when" => {
            let (antecedent, body) = pair(rest)?;
            Effect::When(condition(src, antecedent)?, Box::new(effect(src, body)?), span)
        }
        "not" => Effect::Delete(atom_formula(src, only(rest)?)?, span),
        _ => Effect::Add(atom_formula(src, item)?),
    })
}

/// `function_term`: `(FUNCTION TERM…)` or a bare name.
pub(crate) fn function_term(src: &str, item: &Item) -> Option<FunctionTerm> {
    let Some(mut children) = list(item) else {
        let function = tokens::name(src, item)?;
        return Some(FunctionTerm { function, arguments: Vec::new(), parenthesised: false, span: item.span });
    };
    let function = tokens::name(src, children.next()?)?;
    let arguments = all(children, |child| tokens::term(src, child))?;
    Some(FunctionTerm { function, arguments, parenthesised: true, span: item.span })
}

/// `expression`, when it is a number, a variable, a name, arithmetic, or a call whose arguments
/// are all expressions (a keyword option is left to the grammar).
pub(crate) fn expression(src: &str, item: &Item) -> Option<Expression> {
    let Some((head, rest)) = head_and_rest(src, item) else {
        if let Some(number) = tokens::number(src, item) {
            return Some(Expression::Number(number));
        }
        if let Some(variable) = tokens::variable(src, item) {
            return Some(Expression::Variable(variable));
        }
        return tokens::name(src, item).map(Expression::Name);
    };
    let operands = || all(rest.clone(), |e| expression(src, e));
    let operator = match head {
        "+" => Some(ArithmeticOperator::Add),
        "-" => Some(ArithmeticOperator::Subtract),
        "*" => Some(ArithmeticOperator::Multiply),
        "/" => Some(ArithmeticOperator::Divide),
        _ => None,
    };
    if let Some(operator) = operator {
        let operands = operands()?;
        return (!operands.is_empty()).then_some(Expression::Arithmetic(operator, operands, item.span));
    }
    let function = tokens::qualified_name(src, list(item)?.next()?)?;
    if rest.clone().any(|argument| atom(src, argument).is_some_and(|a| a.starts_with(':'))) {
        return None;
    }
    Some(Expression::Call(Box::new(Call {
        function,
        arguments: operands()?,
        options: Vec::new(),
        span: item.span,
    })))
}
