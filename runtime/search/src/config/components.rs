//! The registry: every engine and heuristic a search string can name, with its options (type,
//! default, doc line), the other names it answers to, and the aliases. `--help-search` prints
//! this table; binding checks a parsed string against it.

/// What a component is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A search engine: the whole search.
    Engine,
    /// A heuristic: an argument of an engine.
    Heuristic,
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

/// One option of a component.
#[derive(Debug)]
pub struct OptionSpec {
    /// Its keyword.
    pub name: &'static str,
    /// Its type.
    pub kind: OptionType,
    /// Its default, as it would be written; `None` for a required option.
    pub default: Option<&'static str>,
    /// What it does.
    pub doc: &'static str,
}

/// One component.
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
}

/// A named configuration.
#[derive(Debug)]
pub struct Alias {
    /// Its name.
    pub name: &'static str,
    /// The search string it stands for.
    pub expansion: &'static str,
    /// What it is for.
    pub doc: &'static str,
}

const COST_TYPE: OptionSpec = OptionSpec {
    name: "cost_type",
    kind: OptionType::CostType,
    default: Some("normal"),
    doc: "how operator costs count: as given, all 1, or each plus 1",
};

const PREFERRED: OptionSpec = OptionSpec {
    name: "preferred",
    kind: OptionType::Heuristics,
    default: Some("[]"),
    doc: "heuristics whose preferred operators feed the preferred-only queues",
};

const EVAL: OptionSpec =
    OptionSpec { name: "eval", kind: OptionType::Heuristic, default: None, doc: "the heuristic" };

const EVALS: OptionSpec = OptionSpec {
    name: "evals",
    kind: OptionType::Heuristics,
    default: None,
    doc: "the heuristics ordering the queues",
};

const WEIGHT: OptionSpec =
    OptionSpec { name: "w", kind: OptionType::Number, default: Some("2"), doc: "the weight of h" };

/// The `boost` option, with the engine's default.
const fn boost(default: &'static str) -> OptionSpec {
    OptionSpec {
        name: "boost",
        kind: OptionType::Count,
        default: Some(default),
        doc: "turns the preferred queues get ahead on progress",
    }
}

/// The `reopen_closed` option, with the engine's default.
const fn reopen_closed(default: &'static str) -> OptionSpec {
    OptionSpec {
        name: "reopen_closed",
        kind: OptionType::Bool,
        default: Some(default),
        doc: "expand again states reached more cheaply after their expansion",
    }
}

/// Every component.
pub const COMPONENTS: &[Component] = &[
    Component {
        name: "astar",
        synonyms: &[],
        kind: Kind::Engine,
        doc: "A*: eager best-first on g + h, ties on smaller h, reopening states reached more cheaply; \
              optimal with an admissible heuristic",
        options: &[EVAL, COST_TYPE],
    },
    Component {
        name: "wastar",
        synonyms: &["eager_wastar"],
        kind: Kind::Engine,
        doc: "weighted A*: eager best-first on g + w·h, reopening states reached more cheaply",
        options: &[EVAL, WEIGHT, PREFERRED, boost("0"), reopen_closed("true"), COST_TYPE],
    },
    Component {
        name: "eager_gbfs",
        synonyms: &["eager_greedy"],
        kind: Kind::Engine,
        doc: "eager greedy best-first: successors evaluated when generated; with several heuristics, \
              one queue each, taking turns",
        options: &[EVALS, PREFERRED, boost("0"), COST_TYPE],
    },
    Component {
        name: "lazy_gbfs",
        synonyms: &["lazy_greedy"],
        kind: Kind::Engine,
        doc: "lazy greedy best-first: successors queued with the parent's values and evaluated when \
              taken out (LAMA's engine)",
        options: &[EVALS, PREFERRED, boost("1000"), reopen_closed("false"), COST_TYPE],
    },
    Component {
        name: "lazy_wastar",
        synonyms: &[],
        kind: Kind::Engine,
        doc: "lazy weighted A*: successors queued on g + w·h of the parent's h, evaluated when taken out",
        options: &[EVAL, WEIGHT, PREFERRED, boost("1000"), reopen_closed("true"), COST_TYPE],
    },
    Component {
        name: "blind",
        synonyms: &[],
        kind: Kind::Heuristic,
        doc: "0 on goal states, the cheapest operator's cost elsewhere (admissible)",
        options: &[COST_TYPE],
    },
    Component {
        name: "goalcount",
        synonyms: &["goal_count"],
        kind: Kind::Heuristic,
        doc: "the number of goal literals that do not hold",
        options: &[],
    },
    Component {
        name: "hmax",
        synonyms: &[],
        kind: Kind::Heuristic,
        doc: "h_max: the costliest precondition chain to the goal in the delete relaxation (admissible)",
        options: &[],
    },
    Component {
        name: "hadd",
        synonyms: &["add"],
        kind: Kind::Heuristic,
        doc: "h_add: the summed precondition costs to the goal in the delete relaxation",
        options: &[COST_TYPE],
    },
    Component {
        name: "ff",
        synonyms: &[],
        kind: Kind::Heuristic,
        doc: "h_FF: the cost of a relaxed plan from h_add's best supporters; its operators are preferred",
        options: &[COST_TYPE],
    },
    Component {
        name: "lmcut",
        synonyms: &[],
        kind: Kind::Heuristic,
        doc: "LM-cut: a cost partitioning over disjunctive action landmarks from h_max cuts (admissible \
              with cost_type=normal; conditional effects and axioms supported)",
        options: &[COST_TYPE],
    },
    Component {
        name: "lmcount",
        synonyms: &["landmark_sum", "lm_count"],
        kind: Kind::Heuristic,
        doc: "the landmark count: landmarks (RHW-style, by backchaining from the goal) not yet reached \
              or needed again; achievers of unreached landmarks are preferred",
        options: &[COST_TYPE],
    },
];

/// Every alias.
pub const ALIASES: &[Alias] = &[
    Alias {
        name: "lama-first",
        expansion: "lazy_gbfs([ff(cost_type=one), lmcount(cost_type=one)], \
                    preferred=[ff(cost_type=one), lmcount(cost_type=one)], boost=1000, cost_type=one)",
        doc: "LAMA's first iteration: lazy greedy search on h_FF and the landmark count at unit \
              costs, with the preferred operators of both, boosted (the default)",
    },
    Alias { name: "seq-opt-lmcut", expansion: "astar(lmcut())", doc: "optimal: A* with LM-cut" },
    Alias {
        name: "gbfs-ff",
        expansion: "eager_gbfs(ff(), preferred=ff())",
        doc: "eager greedy search on h_FF with its preferred operators",
    },
];

/// The component named `name` (or one of its synonyms).
pub fn component(name: &str) -> Option<&'static Component> {
    COMPONENTS.iter().find(|c| c.name == name || c.synonyms.contains(&name))
}

/// The alias named `name`.
pub fn alias(name: &str) -> Option<&'static Alias> {
    ALIASES.iter().find(|a| a.name == name)
}

/// The registry as `--help-search` prints it.
pub fn describe_components() -> String {
    let mut text = String::new();
    for (kind, title) in [(Kind::Engine, "Search engines"), (Kind::Heuristic, "Heuristics")] {
        text.push_str(title);
        text.push_str(":\n");
        for component in COMPONENTS.iter().filter(|c| c.kind == kind) {
            let options: Vec<String> = component
                .options
                .iter()
                .map(|o| match o.default {
                    Some(default) => format!("{}={default}", o.name),
                    None => o.name.to_string(),
                })
                .collect();
            text.push_str(&format!(
                "  {}({})\n      {}\n",
                component.name,
                options.join(", "),
                component.doc
            ));
            if !component.synonyms.is_empty() {
                text.push_str(&format!("      also: {}\n", component.synonyms.join(", ")));
            }
            for option in component.options {
                text.push_str(&format!("      {} ({}): {}\n", option.name, option.kind.name(), option.doc));
            }
        }
        text.push('\n');
    }
    text.push_str("Aliases:\n");
    for alias in ALIASES {
        text.push_str(&format!("  {}\n      {}\n      = {}\n", alias.name, alias.doc, alias.expansion));
    }
    text
}
