//! What training measures on held-out graphs: the split, the order pairs and their accuracy on
//! hand-made estimates, the median and the constant baseline.

use atamp_estimator::{
    constant_error, median, order_accuracy, order_accuracy_over, order_pairs, OrderAccuracy, Split,
    ORDER_PAIRS,
};

use crate::support::TestResult;

#[test]
fn the_split_holds_out_its_share_and_depends_only_on_the_seed() {
    let split = Split::of_training(200, 0.1, 7);
    assert_eq!((split.train.len(), split.held_out.len()), (180, 20));
    let mut all: Vec<usize> = split.train.iter().chain(&split.held_out).copied().collect();
    all.sort_unstable();
    assert_eq!(all, (0..200).collect::<Vec<_>>());
    assert_eq!(Split::of_training(200, 0.1, 7), split);
    assert_ne!(Split::of_training(200, 0.1, 8), split);
    // At least one graph is held out, never all, and none without a fraction.
    assert_eq!(Split::of_training(2, 0.01, 0).held_out.len(), 1);
    assert_eq!(Split::of_training(3, 0.99, 0).train.len(), 1);
    assert!(Split::of_training(5, 0.0, 0).held_out.is_empty());
}

#[test]
fn order_pairs_are_distinct_positions_drawn_from_the_seed() {
    let pairs = order_pairs(5, 1_000, 3);
    assert_eq!(pairs.len(), 1_000);
    assert!(pairs.iter().all(|&[a, b]| a < 5 && b < 5 && a != b));
    // Every ordered pair of five items turns up among a thousand draws.
    for a in 0..5 {
        for b in (0..5).filter(|&b| b != a) {
            assert!(pairs.contains(&[a, b]), "{a}, {b}");
        }
    }
    assert_eq!(order_pairs(5, 1_000, 3), pairs);
    assert_ne!(order_pairs(5, 1_000, 4), pairs);
    assert!(order_pairs(1, 10, 0).is_empty());
}

#[test]
fn order_accuracy_counts_agreeing_pairs_and_ties_as_half() {
    let labels = [1.0, 2.0, 3.0, 3.0];
    let all = [[0, 1], [1, 2], [0, 2], [2, 3], [3, 0]];
    let accuracy = |predictions: &[f64]| order_accuracy_over(predictions, &labels, &all);
    // The pair of equal labels (2, 3) is left out: four pairs count.
    assert_eq!(accuracy(&[0.1, 0.2, 0.3, 0.35]), Some(OrderAccuracy { accuracy: 1.0, pairs: 4 }));
    assert_eq!(accuracy(&[0.3, 0.2, 0.1, 5.0]), Some(OrderAccuracy { accuracy: 0.25, pairs: 4 }));
    // A constant estimate ties every pair.
    assert_eq!(accuracy(&[7.0; 4]), Some(OrderAccuracy { accuracy: 0.5, pairs: 4 }));
    // One tie (0, 1), three right.
    assert_eq!(accuracy(&[0.2, 0.2, 0.3, 0.4]), Some(OrderAccuracy { accuracy: 0.875, pairs: 4 }));
    assert_eq!(order_accuracy_over(&[1.0, 2.0], &[5.0, 5.0], &[[0, 1]]), None);
    assert_eq!(order_accuracy_over(&[1.0, 2.0], &[1.0, 2.0], &[[0, 2]]), None);
}

#[test]
fn order_accuracy_of_a_seed_is_over_its_ten_thousand_pairs() -> TestResult {
    let labels: Vec<f64> = (0..50).map(|i| f64::from(i % 10)).collect();
    let exact = order_accuracy(&labels, &labels, 1).ok_or("no pairs")?;
    assert_eq!(exact.accuracy, 1.0);
    let pairs = order_pairs(labels.len(), ORDER_PAIRS, 1);
    let unequal = pairs.iter().filter(|&&[a, b]| labels[a] != labels[b]).count();
    assert_eq!(exact.pairs, unequal);
    assert!(unequal > 8_000 && unequal < ORDER_PAIRS, "{unequal}");
    let reversed: Vec<f64> = labels.iter().map(|label| -label).collect();
    assert_eq!(order_accuracy(&reversed, &labels, 1).ok_or("no pairs")?.accuracy, 0.0);
    Ok(())
}

#[test]
fn the_constant_baseline_is_the_median_and_its_error() {
    assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
    assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
    assert_eq!(median(&[]), None);
    assert_eq!(median(&[1.0, f64::NAN]), None);
    assert_eq!(constant_error(2.0, &[1.0, 2.0, 5.0]), 4.0 / 3.0);
    assert_eq!(constant_error(2.0, &[]), 0.0);
}
