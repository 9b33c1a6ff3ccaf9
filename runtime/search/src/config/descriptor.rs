//! What a component of the registry is: a descriptor with its name, doc line, documented options
//! (type, default, doc) and the function that builds it from its bound arguments, as Fast
//! Downward's plugin features are. Each engine and heuristic declares its descriptor in its own
//! file; the options every component may share (`cost_type`, `preferred`, …) are declared here.

use std::ops::Range;

use super::error::SpecError;
use super::spec::{HeuristicOptions, HeuristicSpec, SearchSpec};
use crate::evaluator::CostType;

/// What a component is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A search engine: the whole search.
    Engine,
    /// A heuristic: an argument of an engine.
    Heuristic,
}

impl Kind {
    /// How messages name a component of this kind.
    pub fn article_name(self) -> &'static str {
        match self {
            Kind::Engine => "a search engine",
            Kind::Heuristic => "a heuristic",
        }
    }
}

/// The type of an option.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OptionType {
    /// One heuristic.
    Heuristic,
    /// A list of heuristics (one heuristic is a list of one).
    Heuristics,
    /// A whole number ≥ 0.
    Count,
    /// A number.
    Number,
    /// `true` or `false`.
    Bool,
    /// `normal`, `one` or `plusone`.
    CostType,
}

impl OptionType {
    /// How `--help-search` names it.
    pub fn name(self) -> &'static str {
        match self {
            OptionType::Heuristic => "heuristic",
            OptionType::Heuristics => "list of heuristics",
            OptionType::Count => "count",
            OptionType::Number => "number",
            OptionType::Bool => "bool",
            OptionType::CostType => "normal | one | plusone",
        }
    }
}

/// One documented option of a component.
#[derive(Debug)]
pub struct OptionSpec {
    /// Its keyword.
    pub name: &'static str,
    /// Its type.
    pub kind: OptionType,
    /// Its default, as it would be written (and as `--help-search` prints it); `None` for a
    /// required option.
    pub default: Option<&'static str>,
    /// What it does.
    pub doc: &'static str,
}

/// How a component is built from its bound arguments; the variant is the component's kind.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Build {
    /// An engine builds the whole search.
    Engine(fn(&mut Arguments) -> Result<SearchSpec, SpecError>),
    /// A heuristic builds its bound options.
    Heuristic(fn(&mut Arguments) -> Result<HeuristicSpec, SpecError>),
}

/// One component: its descriptor. Made by [`Component::engine`] or [`Component::heuristic`],
/// so that its kind and its build function always agree.
#[derive(Debug)]
pub struct Component {
    /// Its name.
    pub name: &'static str,
    /// Other names it answers to (Fast Downward's, mostly).
    pub synonyms: &'static [&'static str],
    /// Engine or heuristic.
    pub kind: Kind,
    /// What it is.
    pub doc: &'static str,
    /// Its options, in positional order.
    pub options: &'static [OptionSpec],
    /// What its bound arguments build.
    pub(crate) build: Build,
}

impl Component {
    /// The descriptor of engine `name`.
    pub(crate) const fn engine(
        name: &'static str,
        doc: &'static str,
        options: &'static [OptionSpec],
        build: fn(&mut Arguments) -> Result<SearchSpec, SpecError>,
    ) -> Component {
        Component { name, synonyms: &[], kind: Kind::Engine, doc, options, build: Build::Engine(build) }
    }

    /// The descriptor of heuristic `name`.
    pub(crate) const fn heuristic(
        name: &'static str,
        doc: &'static str,
        options: &'static [OptionSpec],
        build: fn(&mut Arguments) -> Result<HeuristicSpec, SpecError>,
    ) -> Component {
        Component { name, synonyms: &[], kind: Kind::Heuristic, doc, options, build: Build::Heuristic(build) }
    }

    /// The same descriptor, also answering to `synonyms`.
    pub(crate) const fn also(self, synonyms: &'static [&'static str]) -> Component {
        Component { synonyms, ..self }
    }
}

/// A bound option value.
#[derive(Clone, Debug)]
pub(crate) enum Value {
    Heuristic(HeuristicSpec),
    Heuristics(Vec<HeuristicSpec>),
    Count(u64),
    Number(f64),
    Bool(bool),
    Cost(CostType),
}

/// A Rust type an option binds to, with the option type it is declared as.
pub(crate) trait OptionValue: Sized {
    /// The option type of this Rust type.
    const TYPE: OptionType;

    /// The value, if `value` is of this type.
    fn from_value(value: Value) -> Option<Self>;
}

/// The arguments of one call, bound to its component's options: one typed value per declared
/// option, in declaration order, defaults filled in. A component's build function takes them
/// in that order, naming each option as it does, so a descriptor whose build function and
/// option list disagree fails on its first use (and the registry tests use every one).
#[derive(Debug)]
pub(crate) struct Arguments {
    component: &'static Component,
    span: Range<usize>,
    values: std::vec::IntoIter<Value>,
    next: usize,
}

impl Arguments {
    /// The values `values` of `component`'s options, in its order, for the call at `span`.
    pub(crate) fn new(component: &'static Component, span: Range<usize>, values: Vec<Value>) -> Arguments {
        Arguments { component, span, values: values.into_iter(), next: 0 }
    }

    /// The value of `option`, the next declared option, as the type it binds to.
    pub(crate) fn take<T: OptionValue>(&mut self, option: &OptionSpec) -> Result<T, SpecError> {
        let declared = self.component.options.get(self.next);
        self.next += 1;
        let value = self.values.next();
        match (declared, value) {
            (Some(declared), Some(value))
                if declared.name == option.name && declared.kind == option.kind && option.kind == T::TYPE =>
            {
                T::from_value(value).ok_or_else(|| self.mismatch(option.name))
            }
            _ => Err(self.mismatch(option.name)),
        }
    }

    /// Checks that the build function took every declared option, so none is silently ignored.
    pub(crate) fn finish(&self) -> Result<(), SpecError> {
        match self.component.options.get(self.next) {
            Some(option) => Err(self.mismatch(option.name)),
            None => Ok(()),
        }
    }

    /// The canonical name of the component called.
    pub(crate) fn component_name(&self) -> &'static str {
        self.component.name
    }

    /// The heuristic this call names, with its bound options.
    pub(crate) fn heuristic(&self, options: impl HeuristicOptions) -> HeuristicSpec {
        HeuristicSpec::new(self.component.name, options)
    }

    /// An error about the call's option values as a whole, over the whole call.
    pub(crate) fn invalid(&self, message: &str, help: &str) -> SpecError {
        SpecError::new("atamp::search::option", message, self.span.clone(), help)
    }

    /// The error for a build function that takes its options out of their declared order: a
    /// bug in the descriptor, reported rather than panicking.
    fn mismatch(&self, option: &str) -> SpecError {
        SpecError::new(
            "atamp::search::internal",
            &format!("`{}` builds from option `{option}` out of its declared order", self.component.name),
            self.span.clone(),
            "report this: the component's descriptor and its options disagree",
        )
    }
}

impl OptionValue for HeuristicSpec {
    const TYPE: OptionType = OptionType::Heuristic;

    fn from_value(value: Value) -> Option<Self> {
        match value {
            Value::Heuristic(h) => Some(h),
            _ => None,
        }
    }
}

impl OptionValue for Vec<HeuristicSpec> {
    const TYPE: OptionType = OptionType::Heuristics;

    fn from_value(value: Value) -> Option<Self> {
        match value {
            Value::Heuristics(list) => Some(list),
            _ => None,
        }
    }
}

impl OptionValue for u64 {
    const TYPE: OptionType = OptionType::Count;

    fn from_value(value: Value) -> Option<Self> {
        match value {
            Value::Count(n) => Some(n),
            _ => None,
        }
    }
}

impl OptionValue for f64 {
    const TYPE: OptionType = OptionType::Number;

    fn from_value(value: Value) -> Option<Self> {
        match value {
            Value::Number(n) => Some(n),
            _ => None,
        }
    }
}

impl OptionValue for bool {
    const TYPE: OptionType = OptionType::Bool;

    fn from_value(value: Value) -> Option<Self> {
        match value {
            Value::Bool(b) => Some(b),
            _ => None,
        }
    }
}

impl OptionValue for CostType {
    const TYPE: OptionType = OptionType::CostType;

    fn from_value(value: Value) -> Option<Self> {
        match value {
            Value::Cost(c) => Some(c),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::options::{reopen_closed, COST_TYPE};

    /// A descriptor whose build function takes an option it does not declare.
    const MISDECLARED: Component = Component::heuristic("misdeclared", "", &[COST_TYPE], |arguments| {
        let _: bool = arguments.take(&reopen_closed("true"))?;
        Err(arguments.invalid("unreachable", ""))
    });

    /// A descriptor whose build function leaves a declared option unused.
    const FORGETFUL: Component =
        Component::engine("forgetful", "", &[COST_TYPE], |arguments| Err(arguments.invalid("not built", "")));

    #[test]
    fn a_build_function_that_disagrees_with_its_options_is_an_error_not_a_default() {
        let mut arguments = Arguments::new(&MISDECLARED, 0..3, vec![Value::Cost(CostType::One)]);
        let Build::Heuristic(build) = MISDECLARED.build else { unreachable!() };
        assert_eq!(build(&mut arguments).map(|_| ()).unwrap_err().code, "atamp::search::internal");
        let arguments = Arguments::new(&FORGETFUL, 0..3, vec![Value::Cost(CostType::One)]);
        assert_eq!(arguments.finish().unwrap_err().code, "atamp::search::internal");
    }
}
