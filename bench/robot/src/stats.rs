//! Order statistics of timings and counts, and how long one call takes when many are timed
//! together.

use std::time::Instant;

/// The `fraction` quantile of `values` (0.5 the median), by the nearest rank; NaN when empty.
pub fn quantile(values: &[f64], fraction: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = ((fraction * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

/// The median of `values`; NaN when empty.
pub fn median(values: &[f64]) -> f64 {
    quantile(values, 0.5)
}

/// Microseconds per call of `call` over `inputs`, the whole batch repeated until it has run for
/// at least 0.3 s, so that the clock's resolution and one cold pass do not count.
pub fn micros_per_call<T>(inputs: &[T], mut call: impl FnMut(&T)) -> f64 {
    let mut calls = 0usize;
    let started = Instant::now();
    while started.elapsed().as_secs_f64() < 0.3 || calls == 0 {
        inputs.iter().for_each(&mut call);
        calls += inputs.len();
    }
    started.elapsed().as_secs_f64() * 1e6 / calls.max(1) as f64
}
