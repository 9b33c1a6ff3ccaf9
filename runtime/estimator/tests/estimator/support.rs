//! Shared helpers: a small signature.

use atamp_estimator::{Feature, FeatureSignature};

/// Node rows are `mass` (1 column) and `position` (2); edge rows are `distance` (1).
pub fn signature() -> FeatureSignature {
    FeatureSignature::new(
        vec![Feature::new("mass", 1), Feature::new("position", 2)],
        vec![Feature::new("distance", 1)],
    )
}

/// The result type of the tests.
pub type TestResult = Result<(), Box<dyn std::error::Error>>;
