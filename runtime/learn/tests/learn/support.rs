//! Shared helpers: a synthetic dataset whose label is a simple function of the features.

use atamp_learn::{Dataset, EstimatorError, Feature, FeatureSignature, Graph};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Node rows are `mass` (1 column) and `position` (2); edge rows are `distance` (1).
pub fn signature() -> FeatureSignature {
    FeatureSignature::new(
        vec![Feature::new("mass", 1), Feature::new("position", 2)],
        vec![Feature::new("distance", 1)],
    )
}

/// `n_graphs` random graphs of 2 to 8 nodes, each node linked to a few others, labelled with
/// the total mass: a sum over nodes, which the sum readout can represent exactly.
pub fn total_mass_dataset(n_graphs: usize, seed: u64) -> Result<Dataset, EstimatorError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let graphs = (0..n_graphs)
        .map(|_| {
            let n_nodes = rng.random_range(2..=8_usize);
            let mut nodes = Vec::with_capacity(3 * n_nodes);
            let mut label = 0.0;
            for _ in 0..n_nodes {
                let mass: f32 = rng.random_range(0.0..1.0);
                label += f64::from(mass);
                nodes.extend([mass, rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)]);
            }
            let (mut sources, mut targets, mut distances) = (Vec::new(), Vec::new(), Vec::new());
            for source in 0..n_nodes {
                for target in 0..n_nodes {
                    if source != target && rng.random_bool(0.5) {
                        sources.push(source as i64);
                        targets.push(target as i64);
                        let dx = nodes[3 * source + 1] - nodes[3 * target + 1];
                        let dy = nodes[3 * source + 2] - nodes[3 * target + 2];
                        distances.push((dx * dx + dy * dy).sqrt());
                    }
                }
            }
            Graph::new(3, nodes, 1, [sources, targets], distances, label)
        })
        .collect::<Result<Vec<Graph>, EstimatorError>>()?;
    Dataset::new(signature(), graphs)
}

/// The result type of the tests.
pub type TestResult = Result<(), Box<dyn std::error::Error>>;
