//! The estimator handed over to `atamp-estimator`: its header, model files written and read
//! through `atamp-estimator`'s functions, and the plain-Rust forward pass.

use std::path::Path;

use atamp_estimator::{
    read_model_file, write_model_file, CompiledEstimator, EstimatorError, FeatureSignature, ModelHeader,
};

use crate::error::LearnError;
use crate::model::Estimator;

/// The crate that writes model files, as their header records it (`atamp-learn 0.1.0`).
const WRITTEN_BY: &str = concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION"));

impl Estimator {
    /// The header a model file of this estimator has.
    pub fn header(&self) -> ModelHeader {
        ModelHeader {
            labels: self.label_scale(),
            output_floor: self.output_floor(),
            origin: self.origin().clone(),
            training: self.training().cloned(),
            ..ModelHeader::new(WRITTEN_BY, *self.config(), self.signature().clone())
        }
    }

    /// Writes the estimator to one file at `path`.
    pub fn save(&self, path: &Path) -> Result<(), LearnError> {
        Ok(write_model_file(path, &self.header(), &self.parameters()?)?)
    }

    /// Reads an estimator from `path`, checking that it was trained for `expected` features.
    pub fn load(path: &Path, expected: &FeatureSignature) -> Result<Estimator, LearnError> {
        let (header, parameters) = read_model_file(path, expected)?;
        let mut estimator = Estimator::new(header.model, header.signature, 0)?;
        estimator.set_parameters(&parameters).map_err(|error| match error {
            LearnError::Estimator(EstimatorError::Parameters(problem)) => {
                LearnError::Estimator(EstimatorError::ModelFormat { path: path.into(), problem })
            }
            other => other,
        })?;
        estimator.set_label_scale(header.labels);
        estimator.set_output_floor(header.output_floor);
        estimator.set_origin(header.origin);
        if let Some(training) = header.training {
            estimator.set_training_record(training);
        }
        Ok(estimator)
    }

    /// The estimator's forward pass in plain Rust (for one graph at a time; see
    /// [`CompiledEstimator`]), as [`CompiledEstimator::load`] reads it from the saved file.
    pub fn compile(&self) -> Result<CompiledEstimator, LearnError> {
        Ok(CompiledEstimator::from_parameters(self.header(), &self.parameters()?)?)
    }
}
