//! Model files: one safetensors file holding the parameters and, in its metadata, a JSON header
//! with the format version, the architecture, the featurisation signature and the training run.
//!
//! safetensors is a plain container (a length, a JSON table of tensors, then their bytes) that
//! PyTorch's ecosystem reads directly, so a model trained here can be inspected from Python with
//! `safetensors.safe_open(path, "pt")` and its `metadata()["atamp_estimator"]`.

use std::collections::HashMap;
use std::path::Path;

use safetensors::tensor::{Dtype, SafeTensors, TensorView};
use serde::{Deserialize, Serialize};

use crate::error::{LearnError, ModelFormatProblem};
use crate::model::{Estimator, LabelScale, ModelConfig, NamedParameter, Origin, LEAKY_RELU_SLOPE};
use crate::signature::FeatureSignature;
use crate::train::TrainingRecord;

/// The version of the model-file format this build reads and writes.
pub const MODEL_FORMAT_VERSION: u32 = 1;

/// The metadata key of the JSON header.
pub const HEADER_KEY: &str = "atamp_estimator";

/// The header of a model file: everything but the parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelHeader {
    /// [`MODEL_FORMAT_VERSION`] when written.
    pub format_version: u32,
    /// The crate and version that wrote it (`atamp-learn 0.1.0`).
    pub written_by: String,
    /// The architecture.
    pub model: ModelConfig,
    /// The leaky ReLU's negative slope, fixed by this format version.
    pub leaky_relu_slope: f64,
    /// The readout, fixed by this format version: `mean,sum` (concatenated per graph).
    pub readout: String,
    /// The featurisation the parameters were trained for.
    pub signature: FeatureSignature,
    /// The map from the network's output to labels (files without one have the identity).
    #[serde(default)]
    pub labels: LabelScale,
    /// The domain and featurisation trained for, by name (absent from older files).
    #[serde(default)]
    pub origin: Origin,
    /// How the parameters were trained, where they were.
    pub training: Option<TrainingRecord>,
}

const READOUT: &str = "mean,sum";

impl Estimator {
    /// Writes the estimator to one file at `path`.
    pub fn save(&self, path: &Path) -> Result<(), LearnError> {
        let header = ModelHeader {
            format_version: MODEL_FORMAT_VERSION,
            written_by: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).to_owned(),
            model: *self.config(),
            leaky_relu_slope: LEAKY_RELU_SLOPE,
            readout: READOUT.to_owned(),
            signature: self.signature().clone(),
            labels: self.label_scale(),
            origin: self.origin().clone(),
            training: self.training().cloned(),
        };
        let header_json = serde_json::to_string(&header)
            .map_err(|error| format_error(path, ModelFormatProblem::Header(error.to_string())))?;
        let parameters = self.parameters()?;
        let bytes: Vec<(String, Vec<usize>, Vec<u8>)> = parameters
            .into_iter()
            .map(|parameter| {
                let shape = parameter.shape.iter().map(|&dim| dim.max(0) as usize).collect();
                let data = parameter.values.iter().flat_map(|value| value.to_le_bytes()).collect();
                (parameter.name, shape, data)
            })
            .collect();
        let views = bytes
            .iter()
            .map(|(name, shape, data)| Ok((name.as_str(), TensorView::new(Dtype::F32, shape.clone(), data)?)))
            .collect::<Result<Vec<_>, safetensors::SafeTensorError>>()
            .map_err(|error| container_error(path, error))?;
        let metadata = Some(HashMap::from([(HEADER_KEY.to_owned(), header_json)]));
        let file = safetensors::serialize(views, &metadata).map_err(|error| container_error(path, error))?;
        std::fs::write(path, file).map_err(|source| LearnError::Io {
            action: "write",
            path: path.into(),
            source,
        })
    }

    /// Reads an estimator from `path`, checking that it was trained for `expected` features.
    pub fn load(path: &Path, expected: &FeatureSignature) -> Result<Estimator, LearnError> {
        let bytes = read(path)?;
        let header = parse_header(path, &bytes)?;
        header.signature.check(expected)?;
        let mut estimator = Estimator::new(header.model, header.signature.clone(), 0)?;
        let tensors = SafeTensors::deserialize(&bytes).map_err(|error| container_error(path, error))?;
        let mut parameters = Vec::with_capacity(tensors.len());
        for (name, view) in tensors.tensors() {
            if view.dtype() != Dtype::F32 {
                let dtype = format!("{:?}", view.dtype());
                return Err(format_error(path, ModelFormatProblem::ParameterType { name, dtype }));
            }
            let values = view
                .data()
                .chunks_exact(4)
                .map(|chunk| f32::from_le_bytes([chunk[0], chunk[1], chunk[2], chunk[3]]))
                .collect();
            let shape = view.shape().iter().map(|&dim| dim as i64).collect();
            parameters.push(NamedParameter { name, shape, values });
        }
        parameters.sort_by(|a, b| a.name.cmp(&b.name));
        estimator.set_parameters(&parameters).map_err(|error| match error {
            LearnError::Parameters(problem) => format_error(path, problem),
            other => other,
        })?;
        estimator.set_label_scale(header.labels);
        estimator.set_origin(header.origin);
        if let Some(training) = header.training {
            estimator.set_training_record(training);
        }
        Ok(estimator)
    }
}

/// Reads only the header of the model file at `path`: its architecture, signature and training.
pub fn read_header(path: &Path) -> Result<ModelHeader, LearnError> {
    parse_header(path, &read(path)?)
}

fn read(path: &Path) -> Result<Vec<u8>, LearnError> {
    std::fs::read(path).map_err(|source| LearnError::Io { action: "read", path: path.into(), source })
}

fn parse_header(path: &Path, bytes: &[u8]) -> Result<ModelHeader, LearnError> {
    let (_, metadata) = SafeTensors::read_metadata(bytes).map_err(|error| container_error(path, error))?;
    let Some(json) = metadata.metadata().as_ref().and_then(|metadata| metadata.get(HEADER_KEY)) else {
        return Err(format_error(path, ModelFormatProblem::MissingHeader { key: HEADER_KEY }));
    };
    // The version is read on its own first, so that a later format's header, whatever its other
    // fields, is reported as a version to upgrade to rather than as a parse error.
    #[derive(Deserialize)]
    struct Version {
        format_version: u32,
    }
    let version: Version = serde_json::from_str(json)
        .map_err(|error| format_error(path, ModelFormatProblem::Header(error.to_string())))?;
    if version.format_version != MODEL_FORMAT_VERSION {
        return Err(format_error(
            path,
            ModelFormatProblem::Version { found: version.format_version, expected: MODEL_FORMAT_VERSION },
        ));
    }
    serde_json::from_str(json)
        .map_err(|error| format_error(path, ModelFormatProblem::Header(error.to_string())))
}

fn format_error(path: &Path, problem: ModelFormatProblem) -> LearnError {
    LearnError::ModelFormat { path: path.into(), problem }
}

fn container_error(path: &Path, error: safetensors::SafeTensorError) -> LearnError {
    format_error(path, ModelFormatProblem::Container(format!("{error:?}")))
}
