//! Parse time of the tier-1 IPC corpus, and the scan's linearity on hostile input.
//! Prints figures; asserts nothing about speed (machines here are shared and noisy).

#[path = "../../tests/support/corpus.rs"]
mod corpus;

use std::time::{Duration, Instant};

fn median(mut samples: Vec<Duration>) -> Duration {
    samples.sort();
    samples[samples.len() / 2]
}

fn main() {
    let Some(root) = corpus::require("parse_corpus bench") else { return };
    let files: Vec<String> =
        corpus::tier1(&root).iter().map(|path| std::fs::read_to_string(path).unwrap_or_default()).collect();
    let bytes: usize = files.iter().map(String::len).sum();

    // Warm up, then time whole passes over the set.
    for src in &files {
        std::hint::black_box(atamp_lang::parse(src));
    }
    let mut samples = Vec::new();
    for _ in 0..50 {
        let start = Instant::now();
        for src in &files {
            let parsed = atamp_lang::parse(src);
            assert!(!parsed.has_errors());
            std::hint::black_box(parsed);
        }
        samples.push(start.elapsed());
    }
    let best = *samples.iter().min().unwrap_or(&Duration::ZERO);
    let med = median(samples);
    println!(
        "tier-1 corpus: {} files, {} KB: median {:.2} ms, best {:.2} ms per whole set ({:.1} MB/s)",
        files.len(),
        bytes / 1024,
        med.as_secs_f64() * 1e3,
        best.as_secs_f64() * 1e3,
        bytes as f64 / med.as_secs_f64() / 1e6
    );

    for megabytes in [1usize, 10] {
        let hostile = "(".repeat(megabytes << 20);
        let start = Instant::now();
        let parsed = atamp_lang::parse(&hostile);
        let elapsed = start.elapsed();
        assert!(parsed.has_errors());
        println!("{megabytes:>2} MB of `(`: rejected in {:.2} ms", elapsed.as_secs_f64() * 1e3);
    }
}
