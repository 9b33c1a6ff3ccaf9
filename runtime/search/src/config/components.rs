//! The registry: the list of every engine and heuristic a search string can name (each
//! declares its descriptor in its own file: name, doc line, options, build function,
//! admissibility) and the aliases. `--help-search` prints this list; binding looks names up in
//! it. Adding a component is one descriptor in its file and one line here.

pub use super::descriptor::{Component, Kind, OptionSpec, OptionType};
use crate::heuristic::{ff, lmcount, lmcut, simple};
use crate::{eager, lazy};

/// Every component, in the order `--help-search` lists them (engines, then heuristics).
pub const COMPONENTS: &[Component] = &[
    eager::ASTAR,
    eager::WASTAR,
    eager::EAGER_GBFS,
    lazy::LAZY_GBFS,
    lazy::LAZY_WASTAR,
    simple::BLIND,
    simple::GOALCOUNT,
    simple::HMAX,
    simple::HADD,
    ff::FF,
    lmcut::LMCUT,
    lmcount::LMCOUNT,
];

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

/// Every alias.
pub const ALIASES: &[Alias] = &[
    Alias {
        name: "lama-first",
        expansion: "lazy_gbfs([ff(cost_type=one), lmcount(cost_type=one, pref=false)], \
                    preferred=[ff(cost_type=one), lmcount(cost_type=one, pref=false)], boost=1000, \
                    cost_type=one)",
        doc: "LAMA's first iteration, as Fast Downward's: lazy greedy search on h_FF and the \
              landmark count at unit costs, with h_FF's preferred operators, boosted (the \
              default)",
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
