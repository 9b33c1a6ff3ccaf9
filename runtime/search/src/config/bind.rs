//! Binding a parsed search string to the registry: each call names a component of the kind its
//! place needs, its arguments fill the component's options (positional first, then by key),
//! values are checked against the options' types, and missing options take their defaults.

use super::components::{self, Component, Kind, OptionType};
use super::parse::{parse, Expr, ExprKind};
use super::{HeuristicSpec, SearchSpec, SpecError};
use crate::engine::Priority;
use crate::evaluator::CostType;

/// A bound option value.
#[derive(Clone, Debug)]
enum Value {
    Heuristic(HeuristicSpec),
    Heuristics(Vec<HeuristicSpec>),
    Count(u64),
    Number(f64),
    Bool(bool),
    Cost(CostType),
}

/// The options of one call, in the component's order.
struct Bound {
    component: &'static Component,
    values: Vec<Value>,
}

impl Bound {
    fn get(&self, name: &str) -> Option<&Value> {
        let index = self.component.options.iter().position(|o| o.name == name)?;
        self.values.get(index)
    }

    fn heuristic(&self, name: &str) -> HeuristicSpec {
        match self.get(name) {
            Some(Value::Heuristic(h)) => h.clone(),
            _ => HeuristicSpec::Blind(CostType::Normal),
        }
    }

    fn heuristics(&self, name: &str) -> Vec<HeuristicSpec> {
        match self.get(name) {
            Some(Value::Heuristics(list)) => list.clone(),
            _ => Vec::new(),
        }
    }

    fn count(&self, name: &str) -> u64 {
        match self.get(name) {
            Some(Value::Count(n)) => *n,
            _ => 0,
        }
    }

    fn number(&self, name: &str) -> f64 {
        match self.get(name) {
            Some(Value::Number(n)) => *n,
            _ => 1.0,
        }
    }

    fn flag(&self, name: &str) -> bool {
        matches!(self.get(name), Some(Value::Bool(true)))
    }

    fn cost_type(&self) -> CostType {
        match self.get("cost_type") {
            Some(Value::Cost(c)) => *c,
            _ => CostType::Normal,
        }
    }
}

/// The search engine `expr` describes.
pub(super) fn engine(expr: &Expr, text: &str) -> Result<SearchSpec, SpecError> {
    let bound = call(expr, Kind::Engine)?;
    let cost_type = bound.cost_type();
    let text = text.to_string();
    let spec = match bound.component.name {
        "astar" => SearchSpec {
            lazy: false,
            priority: Priority::Weighted(1.0),
            open: vec![bound.heuristic("eval")],
            preferred: Vec::new(),
            boost: 0,
            reopen_closed: true,
            cost_type,
            text,
        },
        "wastar" | "lazy_wastar" => SearchSpec {
            lazy: bound.component.name == "lazy_wastar",
            priority: Priority::Weighted(bound.number("w")),
            open: vec![bound.heuristic("eval")],
            preferred: bound.heuristics("preferred"),
            boost: bound.count("boost"),
            reopen_closed: bound.flag("reopen_closed"),
            cost_type,
            text,
        },
        name => {
            let open = bound.heuristics("evals");
            if open.is_empty() {
                return Err(SpecError::new(
                    "atamp::search::option",
                    &format!("`{name}` needs at least one heuristic"),
                    expr.span.clone(),
                    "give one, e.g. `lazy_gbfs(ff())`",
                ));
            }
            SearchSpec {
                lazy: name == "lazy_gbfs",
                priority: Priority::Greedy,
                open,
                preferred: bound.heuristics("preferred"),
                boost: bound.count("boost"),
                reopen_closed: bound.flag("reopen_closed"),
                cost_type,
                text,
            }
        }
    };
    Ok(spec)
}

/// The heuristic `expr` describes.
fn heuristic(expr: &Expr) -> Result<HeuristicSpec, SpecError> {
    let bound = call(expr, Kind::Heuristic)?;
    let cost_type = bound.cost_type();
    Ok(match bound.component.name {
        "blind" => HeuristicSpec::Blind(cost_type),
        "goalcount" => HeuristicSpec::GoalCount,
        "hmax" => HeuristicSpec::HMax,
        "hadd" => HeuristicSpec::HAdd(cost_type),
        "ff" => HeuristicSpec::Ff(cost_type),
        "lmcut" => HeuristicSpec::LmCut(cost_type),
        _ => HeuristicSpec::LmCount(cost_type),
    })
}

/// Binds a call to a component of kind `kind`.
fn call(expr: &Expr, kind: Kind) -> Result<Bound, SpecError> {
    let what = match kind {
        Kind::Engine => "a search engine",
        Kind::Heuristic => "a heuristic",
    };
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
        let actual = match component.kind {
            Kind::Engine => "a search engine",
            Kind::Heuristic => "a heuristic",
        };
        let help = match kind {
            Kind::Engine => format!("give a heuristic to an engine, e.g. `lazy_gbfs({name}())`"),
            Kind::Heuristic => "an engine's arguments are heuristics, e.g. `ff()`".to_string(),
        };
        return Err(SpecError::new(
            "atamp::search::type",
            &format!("`{name}` is {actual}, but {what} is expected here"),
            name_span,
            &help,
        ));
    }
    let options = component.options;
    let mut slots: Vec<Option<Value>> = vec![None; options.len()];
    let mut keyword_seen = false;
    for (position, argument) in arguments.iter().enumerate() {
        let index = match &argument.key {
            Some((key, span)) => {
                keyword_seen = true;
                options.iter().position(|o| o.name == key).ok_or_else(|| {
                    let known: Vec<&str> = options.iter().map(|o| o.name).collect();
                    SpecError::new(
                        "atamp::search::option",
                        &format!("`{}` has no option `{key}`", component.name),
                        span.clone(),
                        &if known.is_empty() {
                            format!("`{}` takes no options", component.name)
                        } else {
                            format!("its options are {}", known.join(", "))
                        },
                    )
                })?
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
    let mut values = Vec::with_capacity(options.len());
    for (slot, option) in slots.into_iter().zip(options) {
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
    Ok(Bound { component, values })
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
fn unknown(name: &str, span: std::ops::Range<usize>, kind: Kind) -> SpecError {
    if components::alias(name).is_some() {
        return SpecError::new(
            "atamp::search::alias",
            &format!("`{name}` is an alias, usable only as the whole search string"),
            span,
            &format!("write `--search {name}` alone"),
        );
    }
    let nearest = components::COMPONENTS
        .iter()
        .filter(|c| c.kind == kind)
        .flat_map(|c| std::iter::once(c.name).chain(c.synonyms.iter().copied()))
        .min_by_key(|candidate| edit_distance(name, candidate));
    let help = match nearest {
        Some(candidate) if edit_distance(name, candidate) <= 3 => format!("did you mean `{candidate}`?"),
        _ => "see `atamp plan --help-search` for the components".to_string(),
    };
    SpecError::new("atamp::search::unknown", &format!("no component is named `{name}`"), span, &help)
}

/// Levenshtein distance, for did-you-mean.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let current = row[j + 1];
            row[j + 1] = (previous + usize::from(ca != *cb)).min(row[j] + 1).min(current + 1);
            previous = current;
        }
    }
    row[b.len()]
}
