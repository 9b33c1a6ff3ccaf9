//! What training measures on its held-out graphs, as pure functions of a seed: the split itself,
//! the pairs of held-out graphs whose order an estimate should keep, the share it keeps, and the
//! constant baseline (the median training label).
//!
//! They are here, without libtorch, so that `atamp-learn`'s training, `atamp-train`'s export for
//! the PyTorch Geometric peer and the report all draw the same split and the same pairs.

use std::cmp::Ordering;

use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// How many pairs of held-out graphs the order accuracy is measured over.
pub const ORDER_PAIRS: usize = 10_000;

/// The generator of a training run's split and shuffles: stream 1 of its seed (the initial
/// parameters draw from stream 0, the order pairs from stream 2).
pub fn training_stream(seed: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    rng
}

/// Which graphs of a dataset are trained on and which are held out, by index.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Split {
    /// The graphs trained on, in the order the split left them.
    pub train: Vec<usize>,
    /// The graphs held out, in the order the split left them.
    pub held_out: Vec<usize>,
}

impl Split {
    /// Shuffles the indices of `n_graphs` graphs with `rng` and holds out `fraction` of them (at
    /// least one, and never all, where the fraction is positive and there are two graphs).
    pub fn draw(n_graphs: usize, fraction: f64, rng: &mut ChaCha8Rng) -> Split {
        let mut order: Vec<usize> = (0..n_graphs).collect();
        order.shuffle(rng);
        let n_held_out = match fraction > 0.0 && n_graphs >= 2 {
            true => ((n_graphs as f64 * fraction).round() as usize).clamp(1, n_graphs - 1),
            false => 0,
        };
        let train = order.split_off(n_held_out);
        Split { train, held_out: order }
    }

    /// The split a training run of `seed` draws first from [`training_stream`].
    pub fn of_training(n_graphs: usize, fraction: f64, seed: u64) -> Split {
        Split::draw(n_graphs, fraction, &mut training_stream(seed))
    }
}

/// `n_pairs` pairs of distinct positions below `n_items`, drawn uniformly from stream 2 of
/// `seed` (none for fewer than two items).
pub fn order_pairs(n_items: usize, n_pairs: usize, seed: u64) -> Vec<[usize; 2]> {
    if n_items < 2 {
        return Vec::new();
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(2);
    (0..n_pairs)
        .map(|_| {
            let first = rng.random_range(0..n_items);
            // A second position among the other n − 1, so that the pair is never one item twice.
            let second = rng.random_range(0..n_items - 1);
            [first, if second >= first { second + 1 } else { second }]
        })
        .collect()
}

/// How often estimates order pairs of graphs as their labels do.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OrderAccuracy {
    /// The share of counted pairs ordered as their labels, a tie in the estimates counting half.
    pub accuracy: f64,
    /// The pairs counted: those drawn whose labels differ.
    pub pairs: usize,
}

/// The share of `pairs` (positions into `predictions` and `labels`) whose predictions are
/// ordered as their labels, ties in the predictions counting half; pairs of equal labels are
/// left out, and `None` is returned where none is left (or a position is out of range).
pub fn order_accuracy_over(
    predictions: &[f64],
    labels: &[f64],
    pairs: &[[usize; 2]],
) -> Option<OrderAccuracy> {
    let (mut score, mut counted) = (0.0, 0_usize);
    for &[a, b] in pairs {
        let (label_a, label_b) = (*labels.get(a)?, *labels.get(b)?);
        let (estimate_a, estimate_b) = (*predictions.get(a)?, *predictions.get(b)?);
        if label_a == label_b {
            continue;
        }
        counted += 1;
        // Orders, not a product of differences, so that tiny differences cannot underflow to a tie.
        let estimates = estimate_a.partial_cmp(&estimate_b);
        score += match estimates {
            Some(Ordering::Equal) => 0.5,
            order if order == label_a.partial_cmp(&label_b) => 1.0,
            _ => 0.0,
        };
    }
    match counted {
        0 => None,
        pairs => Some(OrderAccuracy { accuracy: score / pairs as f64, pairs }),
    }
}

/// The order accuracy of `predictions` against `labels` over the [`ORDER_PAIRS`] pairs that
/// [`order_pairs`] draws for `seed`.
pub fn order_accuracy(predictions: &[f64], labels: &[f64], seed: u64) -> Option<OrderAccuracy> {
    order_accuracy_over(predictions, labels, &order_pairs(labels.len(), ORDER_PAIRS, seed))
}

/// The median of `values`: the middle one, or the mean of the middle two (`None` for none or a
/// NaN among them).
pub fn median(values: &[f64]) -> Option<f64> {
    if values.iter().any(|value| value.is_nan()) {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let middle = sorted.len() / 2;
    match sorted.len() {
        0 => None,
        n if n % 2 == 1 => sorted.get(middle).copied(),
        _ => Some((sorted.get(middle - 1)? + sorted.get(middle)?) / 2.0),
    }
}

/// The mean absolute error of predicting `constant` for each of `labels` (0 for none).
pub fn constant_error(constant: f64, labels: &[f64]) -> f64 {
    match labels.len() {
        0 => 0.0,
        n => labels.iter().map(|label| (label - constant).abs()).sum::<f64>() / n as f64,
    }
}
