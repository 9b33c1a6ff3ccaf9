//! Property test: whatever the parser accepts, the checker handles without panicking, however
//! wrong it is. Mutations are token-level (names swapped, arguments dropped, sections moved) so
//! that most cases still parse and reach the checker. Seeded, so CI sees the same cases.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

const SOURCES: &[&str] = &[
    include_str!("../../domains/namo/namo.atamp"),
    include_str!("../../domains/cabinet/cabinet.atamp"),
    concat!(
        include_str!("../../tests/fixtures/pddl/delivery/domain.pddl"),
        include_str!("../../tests/fixtures/pddl/delivery/p01.pddl")
    ),
    concat!(
        include_str!("../../tests/fixtures/pddl/elevator-adl/domain.pddl"),
        include_str!("../../tests/fixtures/pddl/elevator-adl/p01.pddl")
    ),
    concat!(
        include_str!("../../tests/fixtures/pddl/towers/domain.pddl"),
        include_str!("../../tests/fixtures/pddl/towers/p01.pddl")
    ),
];

/// Splits a source into tokens and the whitespace between them, so mutations keep it lexable.
fn tokens(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    for c in src.chars() {
        if c == '(' || c == ')' || c.is_whitespace() {
            if !current.is_empty() {
                out.push(std::mem::take(&mut current));
            }
            out.push(c.to_string());
        } else {
            current.push(c);
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

#[test]
fn checking_never_panics_on_what_parses() {
    let config = Config { cases: 600, failure_persistence: None, ..Config::default() };
    let mut runner = TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    let strategy =
        (0..SOURCES.len(), proptest::collection::vec((any::<usize>(), any::<usize>(), 0..3u8), 1..4));
    let reached_checker = std::cell::Cell::new(0usize);
    runner
        .run(&strategy, |(source, edits)| {
            let mut toks = tokens(SOURCES[source]);
            let words: Vec<usize> = (0..toks.len())
                .filter(|&i| !matches!(toks[i].as_str(), "(" | ")") && !toks[i].trim().is_empty())
                .collect();
            if words.is_empty() {
                return Ok(());
            }
            // A token is replaced only by one of its own class (variable, keyword, name), which
            // keeps most mutants parseable, so that they reach the checker.
            let class = |t: &str| {
                if t.starts_with('?') {
                    0
                } else if t.starts_with(':') {
                    1
                } else {
                    2
                }
            };
            for (a, b, op) in edits {
                let i = words[a % words.len()];
                let same: Vec<usize> =
                    words.iter().copied().filter(|&w| class(&toks[w]) == class(&toks[i])).collect();
                let j = same[b % same.len()];
                match op {
                    0 => toks.swap(i, j),
                    1 => toks[i] = toks[j].clone(),
                    _ if class(&toks[i]) == 2 => toks[i] = String::new(),
                    _ => {}
                }
            }
            let text = toks.concat();
            let parsed = atamp_lang::parse(&text);
            if !parsed.has_errors() {
                reached_checker.set(reached_checker.get() + 1);
                let checked = atamp_compiler::check_files(&[(atamp_compiler::FileId(0), &parsed.file)]);
                for error in &checked.errors {
                    prop_assert!(error.span.end <= text.len());
                    prop_assert!(!error.to_string().is_empty());
                }
                let _ = ron::ser::to_string(&checked.program);
            }
            Ok(())
        })
        .unwrap();
    // The mutations must exercise the checker, not just the parser.
    assert!(reached_checker.get() >= 100, "only {} cases reached the checker", reached_checker.get());
}
