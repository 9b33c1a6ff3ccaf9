//! Search strings: every component and alias of the registry parses and runs; bad strings get
//! the right code, span and help.

use atamp_search::config::components::Kind;
use atamp_search::config::components::{ALIASES, COMPONENTS};
use atamp_search::{describe_components, parse_search, SpecError};

fn error(text: &str) -> SpecError {
    match parse_search(text) {
        Err(error) => error,
        Ok(spec) => panic!("`{text}` parsed: {spec:?}"),
    }
}

#[test]
fn every_alias_and_every_component_with_defaults_parses() {
    for alias in ALIASES {
        let spec = parse_search(alias.name).unwrap();
        assert_eq!(spec.text, alias.expansion);
    }
    for component in COMPONENTS {
        let text = match component.kind {
            Kind::Engine => format!("{}(ff())", component.name),
            Kind::Heuristic => format!("eager_gbfs({}())", component.name),
        };
        let canonical = parse_search(&text).unwrap();
        for synonym in component.synonyms {
            let mut by_synonym = parse_search(&text.replacen(component.name, synonym, 1)).unwrap();
            by_synonym.text = canonical.text.clone();
            assert_eq!(by_synonym, canonical, "{synonym}");
        }
    }
}

#[test]
fn optimality_follows_the_engine_and_heuristic() {
    assert!(parse_search("astar(lmcut())").unwrap().is_optimal());
    assert!(parse_search("seq-opt-lmcut").unwrap().is_optimal());
    assert!(!parse_search("astar(ff())").unwrap().is_optimal());
    assert!(!parse_search("astar(lmcut(cost_type=one))").unwrap().is_optimal());
    assert!(!parse_search("wastar(lmcut(), w=2)").unwrap().is_optimal());
    assert!(!parse_search("lama-first").unwrap().is_optimal());
}

#[test]
fn keyword_and_positional_arguments_bind_alike() {
    let positional = parse_search("lazy_gbfs([ff(), lmcount()], [ff()], 10)").unwrap();
    let keyword = parse_search("lazy_gbfs(evals=[ff(), lmcount()], boost=10, preferred=ff())").unwrap();
    assert_eq!(positional.open, keyword.open);
    assert_eq!(positional.preferred, keyword.preferred);
    assert_eq!(positional.boost, 10);
    assert_eq!(keyword.boost, 10);
}

#[test]
fn bad_strings_are_reported_with_code_span_and_help() {
    let cases: &[(&str, &str, std::ops::Range<usize>, &str)] = &[
        ("lazy_gbf(ff())", "atamp::search::unknown", 0..8, "did you mean `lazy_gbfs`?"),
        ("ff()", "atamp::search::type", 0..2, "give a heuristic to an engine"),
        ("astar(lazy_gbfs(ff()))", "atamp::search::type", 6..15, "an engine's arguments are heuristics"),
        ("astar(lmcut(), w=2)", "atamp::search::option", 15..16, "its options are eval, cost_type"),
        ("astar()", "atamp::search::option", 0..7, "eval: the heuristic"),
        ("astar(ff(), eval=ff())", "atamp::search::option", 12..16, "give each option once"),
        ("wastar(eval=ff(), 2)", "atamp::search::option", 18..19, "write positional arguments first"),
        ("wastar(ff(), w=ff())", "atamp::search::type", 15..19, "this option takes a number"),
        ("astar(ff(), cost_type=two)", "atamp::search::type", 22..25, "normal | one | plusone"),
        ("astar(ff()) x", "atamp::search::syntax", 12..13, "one expression"),
        ("astar(ff()", "atamp::search::syntax", 10..10, "components are written"),
        ("astar(lama-first)", "atamp::search::alias", 6..16, "write `--search lama-first` alone"),
        ("eager_gbfs([])", "atamp::search::option", 0..14, "give one"),
        ("ff(cost_type=one, cost_type=one)", "atamp::search::type", 0..2, "give a heuristic"),
        // A two-byte character: the span covers all of it.
        ("astar(é)", "atamp::search::syntax", 6..8, "components are written"),
    ];
    for (text, code, span, help) in cases {
        let error = error(text);
        assert_eq!(error.code, *code, "`{text}`: {error:?}");
        assert_eq!(error.span, *span, "`{text}`: {error:?}");
        assert!(error.help.contains(help), "`{text}`: {error:?}");
    }
}

#[test]
fn help_names_every_component_option_and_alias() {
    let help = describe_components();
    for component in COMPONENTS {
        assert!(help.contains(&format!("  {}(", component.name)), "{}", component.name);
        for option in component.options {
            assert!(help.contains(&format!("      {} (", option.name)), "{}.{}", component.name, option.name);
        }
    }
    for alias in ALIASES {
        assert!(help.contains(alias.expansion), "{}", alias.name);
    }
}
