//! The options several components declare alike, each with its keyword, type, default and doc
//! line, so that `--help-search` describes them the same way wherever they appear; and the
//! binding the eager and lazy engines' descriptors share.

use super::descriptor::{Arguments, OptionSpec, OptionType};
use super::error::SpecError;
use super::spec::{HeuristicSpec, SearchSpec};
use crate::engine::Priority;

/// `cost_type`: how a heuristic or an engine counts operator costs.
pub const COST_TYPE: OptionSpec = OptionSpec {
    name: "cost_type",
    kind: OptionType::CostType,
    default: Some("normal"),
    doc: "how operator costs count: as given, all 1, or each plus 1",
};

/// `negations`: whether the delete relaxation's heuristics (h_max, h_add, h_FF) treat a needed
/// negative literal as a fact reached by the effects that delete its fact, or drop it.
pub const NEGATIONS: OptionSpec = OptionSpec {
    name: "negations",
    kind: OptionType::Bool,
    default: Some("true"),
    doc: "a condition's negative literal is reached by deleting its fact (false: it is dropped)",
};

/// `fd_ties`: whether the relaxation's exploration (h_max, h_add, h_FF) breaks ties between
/// equally cheap facts as Fast Downward's does, or by fact number.
pub const FD_TIES: OptionSpec = OptionSpec {
    name: "fd_ties",
    kind: OptionType::Bool,
    default: Some("true"),
    doc: "equally cheap facts come out last queued first, a state's facts queued in Fast Downward's \
          order of variables and values (false: lowest-numbered fact first)",
};

/// `preferred`: the heuristics whose preferred operators an engine uses.
pub const PREFERRED: OptionSpec = OptionSpec {
    name: "preferred",
    kind: OptionType::Heuristics,
    default: Some("[]"),
    doc: "heuristics whose preferred operators feed the preferred-only queues",
};

/// `eval`: the one heuristic of a weighted engine.
pub const EVAL: OptionSpec =
    OptionSpec { name: "eval", kind: OptionType::Heuristic, default: None, doc: "the heuristic" };

/// `evals`: the heuristics of a greedy engine, one queue each.
pub const EVALS: OptionSpec = OptionSpec {
    name: "evals",
    kind: OptionType::Heuristics,
    default: None,
    doc: "the heuristics ordering the queues",
};

/// `w`: the weight of h in a weighted engine.
pub const WEIGHT: OptionSpec =
    OptionSpec { name: "w", kind: OptionType::Number, default: Some("2"), doc: "the weight of h" };

/// The `boost` option, with the engine's default.
pub const fn boost(default: &'static str) -> OptionSpec {
    OptionSpec {
        name: "boost",
        kind: OptionType::Count,
        default: Some(default),
        doc: "turns the preferred queues get ahead on progress",
    }
}

/// The `reopen_closed` option, with the engine's default.
pub const fn reopen_closed(default: &'static str) -> OptionSpec {
    OptionSpec {
        name: "reopen_closed",
        kind: OptionType::Bool,
        default: Some(default),
        doc: "expand again states reached more cheaply after their expansion",
    }
}

/// The weighted engines, eager and lazy: `eval, w, preferred, boost, reopen_closed, cost_type`,
/// with the engine's own `boost` and `reopen_closed` options.
pub(crate) fn weighted(
    arguments: &mut Arguments,
    lazy: bool,
    boost: &OptionSpec,
    reopen_closed: &OptionSpec,
) -> Result<SearchSpec, SpecError> {
    Ok(SearchSpec {
        lazy,
        open: vec![arguments.take(&EVAL)?],
        priority: Priority::Weighted(arguments.take(&WEIGHT)?),
        preferred: arguments.take(&PREFERRED)?,
        boost: arguments.take(boost)?,
        reopen_closed: arguments.take(reopen_closed)?,
        cost_type: arguments.take(&COST_TYPE)?,
        text: String::new(),
    })
}

/// The heuristics of a greedy engine, which needs at least one.
pub(crate) fn at_least_one(
    arguments: &Arguments,
    evals: Vec<HeuristicSpec>,
) -> Result<Vec<HeuristicSpec>, SpecError> {
    if evals.is_empty() {
        return Err(arguments.invalid(
            &format!("`{}` needs at least one heuristic", arguments.component_name()),
            "give one, e.g. `lazy_gbfs(ff())`",
        ));
    }
    Ok(evals)
}
