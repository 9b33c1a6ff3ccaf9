//! Binding a parsed search string to the registry: each call names a component of the kind its
//! place needs, its arguments fill the component's options (positional first, then by key),
//! values are checked against the options' types, and missing options take their defaults.

use std::ops::Range;

use atamp_lang::suggest::nearest;

use super::components::{self, Component};
use super::descriptor::{Arguments, Build, Kind, OptionType, Value};
use super::error::SpecError;
use super::parse::{parse, Argument, Expr, ExprKind};
use super::spec::{HeuristicSpec, SearchSpec};
use crate::evaluator::CostType;

/// The search engine `expr` describes.
pub(super) fn engine(expr: &Expr, text: &str) -> Result<SearchSpec, SpecError> {
    let (component, mut arguments) = call(expr, Kind::Engine)?;
    let Build::Engine(build) = component.build else { return Err(wrong_kind(expr, component, Kind::Engine)) };
    let mut spec = build(&mut arguments)?;
    arguments.finish()?;
    spec.text = text.to_string();
    Ok(spec)
}

/// The heuristic `expr` describes.
fn heuristic(expr: &Expr) -> Result<HeuristicSpec, SpecError> {
    let (component, mut arguments) = call(expr, Kind::Heuristic)?;
    let Build::Heuristic(build) = component.build else {
        return Err(wrong_kind(expr, component, Kind::Heuristic));
    };
    let spec = build(&mut arguments)?;
    arguments.finish()?;
    Ok(spec)
}

/// Binds a call to a component of kind `kind`: its arguments, checked and with defaults
/// filled in, one value per declared option.
fn call(expr: &Expr, kind: Kind) -> Result<(&'static Component, Arguments), SpecError> {
    let what = kind.article_name();
    let ExprKind::Call { name, arguments, .. } = &expr.kind else {
        return Err(SpecError::new(
            "atamp::search::type",
            &format!("expected {what}"),
            expr.span.clone(),
            "see `atamp plan --help-search` for the components",
        ));
    };
    let name_span = expr.span.start..expr.span.start + name.len();
    let Some(component) = components::component(name) else {
        return Err(unknown(name, name_span, kind));
    };
    if component.kind != kind {
        return Err(wrong_kind(expr, component, kind));
    }
    let slots = slots(component, arguments)?;
    let values = with_defaults(component, slots, expr)?;
    Ok((component, Arguments::new(component, expr.span.clone(), values)))
}

/// The values `arguments` give `component`'s options, by position or by key, each checked
/// against its option's type; `None` where an option is not given.
fn slots(component: &Component, arguments: &[Argument]) -> Result<Vec<Option<Value>>, SpecError> {
    let options = component.options;
    let mut slots: Vec<Option<Value>> = vec![None; options.len()];
    let mut keyword_seen = false;
    for (position, argument) in arguments.iter().enumerate() {
        let index = match &argument.key {
            Some((key, span)) => {
                keyword_seen = true;
                options
                    .iter()
                    .position(|o| o.name == key)
                    .ok_or_else(|| no_such_option(component, key, span))?
            }
            None if keyword_seen => {
                return Err(SpecError::new(
                    "atamp::search::option",
                    "a positional argument after a keyword argument",
                    argument.value.span.clone(),
                    "write positional arguments first, or name this one `key=value`",
                ))
            }
            None if position < options.len() => position,
            None => {
                return Err(SpecError::new(
                    "atamp::search::option",
                    &format!("`{}` takes at most {} arguments", component.name, options.len()),
                    argument.value.span.clone(),
                    "remove this argument",
                ))
            }
        };
        if slots[index].is_some() {
            let span = argument.key.as_ref().map_or(argument.value.span.clone(), |(_, s)| s.clone());
            return Err(SpecError::new(
                "atamp::search::option",
                &format!("option `{}` is given twice", options[index].name),
                span,
                "give each option once",
            ));
        }
        slots[index] = Some(value(&argument.value, options[index].kind)?);
    }
    Ok(slots)
}

/// The error for a keyword `key` that names none of `component`'s options.
fn no_such_option(component: &Component, key: &str, span: &Range<usize>) -> SpecError {
    let known: Vec<&str> = component.options.iter().map(|o| o.name).collect();
    let help = if known.is_empty() {
        format!("`{}` takes no options", component.name)
    } else {
        format!("its options are {}", known.join(", "))
    };
    SpecError::new(
        "atamp::search::option",
        &format!("`{}` has no option `{key}`", component.name),
        span.clone(),
        &help,
    )
}

/// Every option's value: the one given, else the declared default (bound as if written),
/// else an error for the call `expr`.
fn with_defaults(
    component: &Component,
    slots: Vec<Option<Value>>,
    expr: &Expr,
) -> Result<Vec<Value>, SpecError> {
    let mut values = Vec::with_capacity(slots.len());
    for (slot, option) in slots.into_iter().zip(component.options) {
        let value = match (slot, option.default) {
            (Some(value), _) => value,
            (None, Some(default)) => value(&parse(default)?, option.kind)?,
            (None, None) => {
                return Err(SpecError::new(
                    "atamp::search::option",
                    &format!("`{}` needs its option `{}`", component.name, option.name),
                    expr.span.clone(),
                    &format!("{}: {}", option.name, option.doc),
                ))
            }
        };
        values.push(value);
    }
    Ok(values)
}

/// The error for a call of `component` where a component of kind `expected` belongs.
fn wrong_kind(expr: &Expr, component: &Component, expected: Kind) -> SpecError {
    let name = match &expr.kind {
        ExprKind::Call { name, .. } => name.as_str(),
        _ => component.name,
    };
    let name_span = expr.span.start..expr.span.start + name.len();
    let help = match expected {
        Kind::Engine => format!("give a heuristic to an engine, e.g. `lazy_gbfs({name}())`"),
        Kind::Heuristic => "an engine's arguments are heuristics, e.g. `ff()`".to_string(),
    };
    SpecError::new(
        "atamp::search::type",
        &format!(
            "`{name}` is {}, but {} is expected here",
            component.kind.article_name(),
            expected.article_name()
        ),
        name_span,
        &help,
    )
}

/// Converts an argument to an option of type `kind`.
fn value(expr: &Expr, kind: OptionType) -> Result<Value, SpecError> {
    let mismatch = |expected: &str| {
        SpecError::new(
            "atamp::search::type",
            &format!("expected {expected}"),
            expr.span.clone(),
            &format!("this option takes a {}", kind.name()),
        )
    };
    let word = match &expr.kind {
        ExprKind::Call { name, arguments, parenthesised: false } if arguments.is_empty() => {
            Some(name.as_str())
        }
        _ => None,
    };
    match kind {
        OptionType::Heuristic => Ok(Value::Heuristic(heuristic(expr)?)),
        OptionType::Heuristics => match &expr.kind {
            ExprKind::List(items) => {
                Ok(Value::Heuristics(items.iter().map(heuristic).collect::<Result<_, _>>()?))
            }
            _ => Ok(Value::Heuristics(vec![heuristic(expr)?])),
        },
        OptionType::Count => match expr.kind {
            ExprKind::Number(n) if n >= 0.0 && n.fract() == 0.0 && n < 1e15 => Ok(Value::Count(n as u64)),
            _ => Err(mismatch("a whole number")),
        },
        OptionType::Number => match expr.kind {
            ExprKind::Number(n) if n.is_finite() && n >= 0.0 => Ok(Value::Number(n)),
            _ => Err(mismatch("a number")),
        },
        OptionType::Bool => match word {
            Some("true") => Ok(Value::Bool(true)),
            Some("false") => Ok(Value::Bool(false)),
            _ => Err(mismatch("`true` or `false`")),
        },
        OptionType::CostType => match word {
            Some("normal") => Ok(Value::Cost(CostType::Normal)),
            Some("one") => Ok(Value::Cost(CostType::One)),
            Some("plusone") => Ok(Value::Cost(CostType::PlusOne)),
            _ => Err(mismatch("`normal`, `one` or `plusone`")),
        },
    }
}

/// The error for a name no component has, with the nearest name of the right kind.
fn unknown(name: &str, span: Range<usize>, kind: Kind) -> SpecError {
    if components::alias(name).is_some() {
        return SpecError::new(
            "atamp::search::alias",
            &format!("`{name}` is an alias, usable only as the whole search string"),
            span,
            &format!("write `--search {name}` alone"),
        );
    }
    let candidates = components::COMPONENTS
        .iter()
        .filter(|c| c.kind == kind)
        .flat_map(|c| std::iter::once(c.name).chain(c.synonyms.iter().copied()));
    let help = match nearest(name, candidates, 3) {
        Some(candidate) => format!("did you mean `{candidate}`?"),
        None => "see `atamp plan --help-search` for the components".to_string(),
    };
    SpecError::new("atamp::search::unknown", &format!("no component is named `{name}`"), span, &help)
}
