//! The registry of component descriptors: every descriptor builds with its defaults, every
//! documented option is accepted with the default `--help-search` prints, admissibility comes
//! from the descriptors, names are unique, and unknown names and options get their help.

mod support;

use support::fixture_task;

use atamp_search::config::components::{Component, Kind, ALIASES, COMPONENTS};
use atamp_search::{describe_components, parse_search, SearchTask, SpecError};

/// A search string calling `component` with only its required options, plus `extra`.
fn call_with(component: &Component, extra: &str) -> String {
    let required = component.options.iter().filter(|o| o.default.is_none()).map(|_| "ff()");
    let arguments: Vec<&str> = required.chain((!extra.is_empty()).then_some(extra)).collect();
    let call = format!("{}({})", component.name, arguments.join(", "));
    match component.kind {
        Kind::Engine => call,
        Kind::Heuristic => format!("eager_gbfs({call})"),
    }
}

fn error(text: &str) -> SpecError {
    match parse_search(text) {
        Err(error) => error,
        Ok(spec) => panic!("`{text}` parsed: {spec:?}"),
    }
}

#[test]
fn every_descriptor_builds_with_its_defaults_and_evaluates_the_initial_state() {
    let task = fixture_task("delivery");
    let initial = SearchTask::new(&task).initial_state();
    for component in COMPONENTS {
        let text = call_with(component, "");
        let spec = parse_search(&text).unwrap_or_else(|e| panic!("`{text}`: {e:?}"));
        let mut config = spec.build(&task, &task.initial);
        assert!(!config.evaluators.is_empty(), "{text}");
        for evaluator in config.evaluators.iter_mut() {
            evaluator.notify_initial(&initial);
            assert!(evaluator.evaluate(&initial, 0, None).is_some(), "{text}");
        }
    }
}

#[test]
fn every_documented_option_is_accepted_at_the_default_help_prints() {
    let help = describe_components();
    for component in COMPONENTS {
        let defaults = parse_search(&call_with(component, "")).unwrap();
        for option in component.options {
            let Some(default) = option.default else { continue };
            let text = call_with(component, &format!("{}={default}", option.name));
            let mut explicit = parse_search(&text).unwrap_or_else(|e| panic!("`{text}`: {e:?}"));
            explicit.text = defaults.text.clone();
            assert_eq!(explicit, defaults, "`{text}`");
            let signature = help.lines().find(|l| l.starts_with(&format!("  {}(", component.name))).unwrap();
            assert!(signature.contains(&format!("{}={default}", option.name)), "{signature}");
        }
    }
}

#[test]
fn admissibility_comes_from_the_heuristic_descriptors() {
    let admissible = ["blind", "hmax", "lmcut"];
    for component in COMPONENTS.iter().filter(|c| c.kind == Kind::Heuristic) {
        let spec = parse_search(&format!("astar({}())", component.name)).unwrap();
        assert_eq!(spec.is_optimal(), admissible.contains(&component.name), "{}", component.name);
        assert_eq!(spec.open[0].is_admissible(), admissible.contains(&component.name), "{}", component.name);
    }
    assert!(parse_search("astar(lmcut())").unwrap().is_optimal());
    assert!(!parse_search("astar(ff())").unwrap().is_optimal());
    assert!(!parse_search("astar(blind(cost_type=one))").unwrap().is_optimal());
    assert!(parse_search("wastar(hmax(), w=1)").unwrap().is_optimal());
}

#[test]
fn names_synonyms_and_aliases_are_unique() {
    let mut names: Vec<&str> =
        COMPONENTS.iter().flat_map(|c| std::iter::once(c.name).chain(c.synonyms.iter().copied())).collect();
    names.extend(ALIASES.iter().map(|a| a.name));
    let count = names.len();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), count);
}

#[test]
fn heuristics_equal_by_name_and_options_share_one_evaluator() {
    let task = fixture_task("delivery");
    let spec =
        parse_search("lazy_gbfs([ff(), lmcount(), ff(cost_type=one)], preferred=[ff(), lmcount()])").unwrap();
    assert_eq!(spec.build(&task, &task.initial).evaluators.len(), 3);
    assert_ne!(spec.open[0], spec.open[2]);
    // blind and hadd take the same option values, but are different heuristics.
    let spec = parse_search("eager_gbfs([blind(), hadd()])").unwrap();
    assert_ne!(spec.open[0], spec.open[1]);
}

#[test]
fn unknown_names_and_options_suggest_what_exists() {
    let cases: &[(&str, &str, &str, &str)] = &[
        ("eager_gbfs(fff())", "atamp::search::unknown", "no component is named `fff`", "did you mean `ff`?"),
        (
            "eager_gbfs(lm_cont())",
            "atamp::search::unknown",
            "no component is named `lm_cont`",
            "did you mean `lm_count`?",
        ),
        ("astr(ff())", "atamp::search::unknown", "no component is named `astr`", "did you mean `astar`?"),
        (
            "eager_gbfs(zzzzzz())",
            "atamp::search::unknown",
            "no component is named `zzzzzz`",
            "see `atamp plan --help-search` for the components",
        ),
        (
            "lazy_gbfs(ff(), prefered=ff())",
            "atamp::search::option",
            "`lazy_gbfs` has no option `prefered`",
            "its options are evals, preferred, boost, reopen_closed, cost_type",
        ),
        (
            "eager_gbfs(goalcount(w=2))",
            "atamp::search::option",
            "`goalcount` has no option `w`",
            "`goalcount` takes no options",
        ),
        (
            "eager_gbfs(hmax(w=2))",
            "atamp::search::option",
            "`hmax` has no option `w`",
            "its options are negations, fd_ties",
        ),
        (
            "lazy_greedy([])",
            "atamp::search::option",
            "`lazy_gbfs` needs at least one heuristic",
            "give one, e.g. `lazy_gbfs(ff())`",
        ),
    ];
    for (text, code, message, help) in cases {
        let error = error(text);
        assert_eq!(
            (error.code, error.message.as_str(), error.help.as_str()),
            (*code, *message, *help),
            "`{text}`"
        );
    }
}
