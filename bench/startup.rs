//! How long `atamp --version` takes to start and how much memory it touches, beside
//! `atamp-train --version`, which loads libtorch: the cost that every other command no longer
//! pays. Prints the median wall time and the peak resident set of each over repeated runs.
//!
//! `cargo bench --locked --bench startup [-- RUNS]` (default 50 runs each).

use std::process::Command;
use std::time::{Duration, Instant};

/// One run of `program --version`: its wall time and peak resident set in bytes.
fn run_once(program: &str) -> (Duration, u64) {
    let started = Instant::now();
    let child = match Command::new(program).arg("--version").stdout(std::process::Stdio::null()).spawn() {
        Ok(child) => child,
        Err(error) => {
            eprintln!("cannot run {program}: {error}");
            std::process::exit(1);
        }
    };
    let mut status = 0;
    // SAFETY: `rusage` is plain data that wait4 fills; the pid is our own child's.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    let elapsed = started.elapsed();
    // ru_maxrss is in kilobytes on Linux.
    (elapsed, usage.ru_maxrss.max(0) as u64 * 1024)
}

fn measure(name: &str, program: &str, runs: usize) {
    let mut times = Vec::with_capacity(runs);
    let mut peak = 0;
    for _ in 0..runs {
        let (time, rss) = run_once(program);
        times.push(time);
        peak = peak.max(rss);
    }
    times.sort();
    let median = times[times.len() / 2];
    println!(
        "{name:<22} median {:>8.2} ms   min {:>8.2} ms   peak RSS {:>7.1} MB   ({runs} runs)",
        median.as_secs_f64() * 1e3,
        times[0].as_secs_f64() * 1e3,
        peak as f64 / (1 << 20) as f64
    );
}

fn main() {
    let runs = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(50);
    measure("atamp --version", env!("CARGO_BIN_EXE_atamp"), runs);
    measure("atamp-train --version", env!("CARGO_BIN_EXE_atamp-train"), runs);
}
