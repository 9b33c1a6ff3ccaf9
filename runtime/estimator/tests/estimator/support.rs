//! Shared helpers: a small signature, graphs of it, and a model file written from made-up
//! parameters (no training here: that needs libtorch, which this crate never links).

use std::path::PathBuf;

use atamp_estimator::{
    write_model_file, EstimatorError, Feature, FeatureSignature, Graph, ModelConfig, ModelHeader,
    NamedParameter,
};

/// Node rows are `mass` (1 column) and `position` (2); edge rows are `distance` (1).
pub fn signature() -> FeatureSignature {
    FeatureSignature::new(
        vec![Feature::new("mass", 1), Feature::new("position", 2)],
        vec![Feature::new("distance", 1)],
    )
}

/// A graph of `n_nodes` nodes of `signature()`, each linked to the next, with values that vary
/// with `salt`.
pub fn graph(n_nodes: usize, salt: f32) -> Result<Graph, EstimatorError> {
    let nodes = (0..3 * n_nodes).map(|i| ((i as f32 + salt) * 0.37).sin()).collect();
    let sources: Vec<i64> = (0..n_nodes as i64 - 1).collect();
    let targets: Vec<i64> = (1..n_nodes as i64).collect();
    let distances = (0..sources.len()).map(|i| 0.5 + i as f32 * 0.1 * salt).collect();
    Graph::new(3, nodes, 1, [sources, targets], distances, 0.0)
}

/// Every parameter of `config` for `signature`, with deterministic values of order 1/√in.
pub fn parameters(config: &ModelConfig, signature: &FeatureSignature) -> Vec<NamedParameter> {
    config
        .parameter_shapes(signature)
        .into_iter()
        .enumerate()
        .map(|(index, (name, shape))| {
            let len = shape.iter().product::<i64>() as usize;
            let scale = 1.0 / (shape.last().copied().unwrap_or(1).max(1) as f32).sqrt();
            let values = (0..len).map(|i| scale * ((i * 7 + index * 13) as f32 * 0.61).sin()).collect();
            NamedParameter { name, shape, values }
        })
        .collect()
}

/// The header of an untrained model of the default architecture for `signature()`.
pub fn header() -> ModelHeader {
    ModelHeader::new("atamp-estimator tests", ModelConfig::default(), signature())
}

/// A path for a test's file, in the target folder's scratch space.
pub fn scratch(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name)
}

/// Writes `header` with `parameters` to a scratch file named `name`.
pub fn model_file(
    name: &str,
    header: &ModelHeader,
    parameters: &[NamedParameter],
) -> Result<PathBuf, EstimatorError> {
    let path = scratch(name);
    write_model_file(&path, header, parameters)?;
    Ok(path)
}

/// The committed model of the NAMO reproduction, written by `atamp-learn`.
pub fn committed_model() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../domains/namo/results/model.safetensors"))
}

/// The result type of the tests.
pub type TestResult = Result<(), Box<dyn std::error::Error>>;
