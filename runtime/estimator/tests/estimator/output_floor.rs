//! The output floor: labels never below zero, the linear output less `1/β` well above it, a
//! slope that never fades away from it, and a label map it cannot work with refused.

use atamp_estimator::{LabelScale, ModelFormatProblem, OutputFloor};

/// NAMO's label map, about: costs of mean 120 and spread 40, so the floor is at `z = −3`.
const NAMO_LIKE: LabelScale = LabelScale { offset: 120.0, scale: 40.0 };

#[test]
fn labels_never_go_below_the_floor_and_reach_it_there() {
    let floor = OutputFloor::default();
    // z = −6 is the −119 of a linear output.
    for z in [-1e30, -1e6, -60.0, -6.0, -3.0001, -3.0, -2.9999, 0.0, 1e30] {
        let label = floor.label(NAMO_LIKE, z);
        assert!(label >= 0.0 && label.is_finite(), "z {z}: {label}");
    }
    assert_eq!(floor.standardised(NAMO_LIKE), -3.0);
    assert!(floor.label(NAMO_LIKE, -3.0) < 1e-9);
    assert!(floor.label(NAMO_LIKE, -3.01) < 0.1);
}

#[test]
fn well_above_the_floor_the_label_is_the_linear_one_less_a_quarter() {
    let floor = OutputFloor::default();
    for z in [-2.0, 0.0, 1.5, 30.0, 300.0] {
        let shifted = NAMO_LIKE.label(z - 1.0 / floor.sharpness);
        let bent = floor.label(NAMO_LIKE, z);
        // √(x² + 1) − 1 − (x − 1) = 1 / (√(x² + 1) + x) ≤ 1 / (2x), x = β (z − f) ≥ 4.
        let bound = NAMO_LIKE.scale / (2.0 * floor.sharpness * floor.sharpness * (z + 3.0));
        assert!(bent >= shifted && bent - shifted <= bound, "z {z}: {bent} vs {shifted}");
    }
    let steps: Vec<f64> = (-29..80).map(|i| floor.label(NAMO_LIKE, f64::from(i) * 0.1)).collect();
    assert!(steps.windows(2).all(|pair| pair[1] > pair[0]), "{steps:?}");
}

/// Below the floor the label rises again, as far above it as `z` is below: the slope never
/// fades, so a network that overshot below the floor is pulled back by its loss (a softplus
/// floor's slope, `e^(β (z − f))`, is 2e-9 five standard deviations under, and training stalls
/// there).
#[test]
fn below_the_floor_the_label_mirrors_and_keeps_its_slope() {
    let floor = OutputFloor::default();
    for depth in [0.1, 1.0, 5.0, 45.0] {
        let (below, above) = (floor.label(NAMO_LIKE, -3.0 - depth), floor.label(NAMO_LIKE, -3.0 + depth));
        assert!((below - above).abs() <= 1e-9 * above.max(1.0), "{depth}: {below} vs {above}");
    }
    let slope = (floor.label(NAMO_LIKE, -8.0) - floor.label(NAMO_LIKE, -8.001)) / 0.001;
    assert!((slope + NAMO_LIKE.scale).abs() < 0.01 * NAMO_LIKE.scale, "{slope}");
}

#[test]
fn a_label_map_without_positive_scale_or_sharpness_is_refused() {
    let floor = OutputFloor::default();
    assert!(floor.check(LabelScale::default()).is_ok());
    let flipped = floor.check(LabelScale { offset: 0.0, scale: -1.0 });
    assert!(matches!(flipped, Err(ModelFormatProblem::LabelMap { scale, .. }) if scale == -1.0));
    let flat = OutputFloor { sharpness: 0.0, ..floor }.check(LabelScale::default());
    assert!(matches!(flat, Err(ModelFormatProblem::LabelMap { .. })));
    let nan = floor.check(LabelScale { offset: f64::NAN, scale: 1.0 });
    assert!(matches!(nan, Err(ModelFormatProblem::LabelMap { .. })));
}
