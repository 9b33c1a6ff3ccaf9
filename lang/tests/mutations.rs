//! Property test: mutated versions of real sources never crash the parser, every diagnostic
//! lies inside the file, and whatever parses cleanly also formats and round-trips. The runner
//! is seeded, so CI sees the same cases every time.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

const SEEDS: &[&str] = &[
    include_str!("../../domains/namo/namo.atamp"),
    include_str!("../../domains/cabinet/cabinet.atamp"),
    include_str!("../../tests/fixtures/pddl/elevator-adl/domain.pddl"),
    include_str!("../../tests/fixtures/pddl/delivery/p01.pddl"),
    include_str!("../../tests/fixtures/comments/everywhere.atamp"),
];

/// Bytes that matter to the grammar, plus some that must be rejected gracefully.
const ALPHABET: &[u8] = b"()?;:-\" \n\t=<>+*/.0123456789abcdefgxyz_\x00\xff\xc3\xa9";

#[derive(Clone, Debug)]
enum Mutation {
    Delete { at: usize, len: usize },
    Insert { at: usize, byte: u8 },
    Duplicate { at: usize, len: usize },
    Swap { a: usize, b: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1..40usize).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (any::<usize>(), proptest::sample::select(ALPHABET))
            .prop_map(|(at, byte)| Mutation::Insert { at, byte }),
        (any::<usize>(), 1..80usize).prop_map(|(at, len)| Mutation::Duplicate { at, len }),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap { a, b }),
    ]
}

fn apply(bytes: &mut Vec<u8>, mutation: &Mutation) {
    if bytes.is_empty() {
        return;
    }
    let n = bytes.len();
    match *mutation {
        Mutation::Delete { at, len } => {
            let at = at % n;
            bytes.drain(at..(at + len).min(n));
        }
        Mutation::Insert { at, byte } => bytes.insert(at % (n + 1), byte),
        Mutation::Duplicate { at, len } => {
            let at = at % n;
            let piece: Vec<u8> = bytes[at..(at + len).min(n)].to_vec();
            bytes.splice(at..at, piece);
        }
        Mutation::Swap { a, b } => bytes.swap(a % n, b % n),
    }
}

#[test]
fn mutated_sources_never_crash_the_parser() {
    let config = Config { cases: 1500, failure_persistence: None, ..Config::default() };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let strategy = (0..SEEDS.len(), proptest::collection::vec(mutation(), 1..12));
    runner
        .run(&strategy, |(seed, mutations)| {
            let mut bytes = SEEDS[seed].as_bytes().to_vec();
            for m in &mutations {
                apply(&mut bytes, m);
            }
            let parsed = atamp_lang::parse_bytes(&bytes);
            for error in &parsed.errors {
                prop_assert!(
                    error.span.start <= error.span.end && error.span.end <= bytes.len(),
                    "{error:?}"
                );
                prop_assert!(!error.message().is_empty());
                prop_assert!(error.help().is_some(), "no help line for {error:?}");
            }
            if let (false, Ok(text)) = (parsed.has_errors(), std::str::from_utf8(&bytes)) {
                let formatted = atamp_lang::fmt::format(text);
                prop_assert!(formatted.is_ok(), "clean input failed to format: {formatted:?}");
                if let Ok(formatted) = formatted {
                    prop_assert_eq!(atamp_lang::fmt::format(&formatted).ok(), Some(formatted.clone()));
                }
            }
            Ok(())
        })
        .unwrap();
}
