//! What `atamp check` costs on one large file: a generated domain of 28,634 actions (about 5 MB),
//! parsed and checked as the CLI does (`atamp_compiler::compile` over in-memory sources). Prints
//! the time, the throughput and the peak memory; asserts nothing about speed.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The number of actions the generated domain holds.
const ACTIONS: usize = 28_634;
/// How many predicates of each family the actions draw from.
const FAMILY: usize = 64;

/// The system allocator, counting the bytes live now and the most live since the last reset, so
/// that the bench reports the peak heap of parse and check alone.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call forwards to `System` with the caller's layout; the counters only observe.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let pointer = unsafe { System.alloc(layout) };
        if !pointer.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        pointer
    }

    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        unsafe { System.dealloc(pointer, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, pointer: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let moved = unsafe { System.realloc(pointer, layout, new_size) };
        if !moved.is_null() {
            if new_size >= layout.size() {
                let live =
                    LIVE.fetch_add(new_size - layout.size(), Ordering::Relaxed) + new_size - layout.size();
                PEAK.fetch_max(live, Ordering::Relaxed);
            } else {
                LIVE.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
            }
        }
        moved
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// A deterministic stream of small numbers (a 64-bit LCG), so that the file is the same on every
/// run and machine.
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, bound: usize) -> usize {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 33) % bound as u64) as usize
    }
}

/// The generated domain: a few predicate families of arity one and two, and `ACTIONS` actions of
/// two parameters, each with a three-literal precondition and a three-literal effect.
fn generated_domain() -> String {
    let mut rng = Lcg(0x5eed);
    let mut src = String::from("(define (domain generated)\n  (:requirements :strips :typing)\n");
    src.push_str("  (:types block)\n  (:predicates (clear ?x - block) (held ?x - block)\n");
    for k in 0..FAMILY {
        src.push_str(&format!("    (on{k} ?x - block ?y - block)\n"));
    }
    src.push_str("  )\n");
    for i in 0..ACTIONS {
        let (k, m) = (rng.below(FAMILY), rng.below(FAMILY));
        src.push_str(&format!(
            "  (:action mv-{i}\n    :parameters (?a - block ?b - block)\n    \
             :precondition (and (clear ?a) (on{k} ?a ?b) (not (held ?b)))\n    \
             :effect (and (held ?a) (not (clear ?a)) (on{m} ?b ?a)))\n"
        ));
    }
    src.push_str(")\n");
    src
}

/// The process's peak resident set (`VmHWM`), in bytes, where `/proc` has it.
fn peak_resident() -> Option<usize> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|line| line.starts_with("VmHWM:"))?;
    let kilobytes: usize = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kilobytes * 1024)
}

/// Parses and checks `src` once as `atamp check` does; returns the time and the heap the result
/// (the IR, the diagnostics and the source provider's copy of the text) still holds.
fn check_once(src: &str) -> (Duration, usize) {
    let before = LIVE.load(Ordering::Relaxed);
    let mut sources = atamp_compiler::MemorySources::new();
    let root = sources.add("generated.atamp", src);
    let start = Instant::now();
    let compiled = atamp_compiler::compile(&[root], &mut sources);
    let elapsed = start.elapsed();
    let retained = LIVE.load(Ordering::Relaxed).saturating_sub(before);
    assert!(!compiled.has_errors(), "{:?}", compiled.diagnostics.first());
    assert_eq!(compiled.program.domains.first().map(|d| d.actions.len()), Some(ACTIONS));
    drop(std::hint::black_box(compiled));
    (elapsed, retained)
}

fn main() {
    let src = generated_domain();
    let megabytes = src.len() as f64 / 1e6;
    let before = LIVE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let (first, retained) = check_once(&src);
    let peak_heap = PEAK.load(Ordering::Relaxed) - before;
    // The parse alone: its peak, and what its syntax tree keeps once the lossless tree is gone.
    let before_parse = LIVE.load(Ordering::Relaxed);
    PEAK.store(before_parse, Ordering::Relaxed);
    let parsed = atamp_lang::parse_syntax_bytes(src.as_bytes());
    let parse_peak = PEAK.load(Ordering::Relaxed) - before_parse;
    let file = parsed.file;
    let ast = LIVE.load(Ordering::Relaxed) - before_parse;
    drop(std::hint::black_box(file));
    let mut samples = vec![first];
    samples.extend((0..4).map(|_| check_once(&src).0));
    samples.sort();
    let median = samples[samples.len() / 2];
    println!(
        "generated domain: {ACTIONS} actions, {:.2} MB: parse + check median {:.3} s, best {:.3} s \
         ({:.1} MB/s)",
        megabytes,
        median.as_secs_f64(),
        samples[0].as_secs_f64(),
        megabytes / median.as_secs_f64()
    );
    println!(
        "peak heap during parse + check: {:.1} MB ({:.1} bytes per input byte); process VmHWM {}",
        peak_heap as f64 / 1e6,
        peak_heap as f64 / src.len() as f64,
        peak_resident().map_or_else(|| "unknown".to_string(), |b| format!("{:.1} MB", b as f64 / 1e6))
    );
    println!("what compiling returns (IR, diagnostics, the text's copy): {:.1} MB", retained as f64 / 1e6);
    println!(
        "parse alone (parse_syntax_bytes): peak heap {:.1} MB; its syntax tree holds {:.1} MB",
        parse_peak as f64 / 1e6,
        ast as f64 / 1e6
    );
}
