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

use crate::architecture::{LabelScale, ModelConfig, NamedParameter, Origin, OutputFloor, LEAKY_RELU_SLOPE};
use crate::error::{EstimatorError, ModelFormatProblem};
use crate::record::TrainingRecord;
use crate::signature::FeatureSignature;

/// The version of the model-file format this build reads and writes.
///
/// Version 2 added the output floor ([`OutputFloor`]) and the best-epoch and held-out measures
/// of the training record; a version-1 file, whose network predicts through no floor, is refused
/// rather than read as a different function.
pub const MODEL_FORMAT_VERSION: u32 = 2;

/// The metadata key of the JSON header.
pub const HEADER_KEY: &str = "atamp_estimator";

/// The readout this format version fixes: the mean and the sum of each graph's node rows,
/// concatenated.
pub const READOUT: &str = "mean,sum";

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
    /// The readout, fixed by this format version: [`READOUT`].
    pub readout: String,
    /// The featurisation the parameters were trained for.
    pub signature: FeatureSignature,
    /// The map from the network's output to labels.
    pub labels: LabelScale,
    /// The floor under the labels, applied before the label map.
    pub output_floor: OutputFloor,
    /// The domain and featurisation trained for, by name (absent from older files).
    #[serde(default)]
    pub origin: Origin,
    /// How the parameters were trained, where they were.
    pub training: Option<TrainingRecord>,
}

impl ModelHeader {
    /// The header of this format version for an untrained model of `model` reading `signature`,
    /// written by `written_by` (a crate name and version): the identity label scale, no origin,
    /// no training record; set those fields where known.
    pub fn new(
        written_by: impl Into<String>,
        model: ModelConfig,
        signature: FeatureSignature,
    ) -> ModelHeader {
        ModelHeader {
            format_version: MODEL_FORMAT_VERSION,
            written_by: written_by.into(),
            model,
            leaky_relu_slope: LEAKY_RELU_SLOPE,
            readout: READOUT.to_owned(),
            signature,
            labels: LabelScale::default(),
            output_floor: OutputFloor::default(),
            origin: Origin::default(),
            training: None,
        }
    }
}

/// Writes a model file at `path`: `header` as it is, and `parameters` as `F32` tensors.
pub fn write_model_file(
    path: &Path,
    header: &ModelHeader,
    parameters: &[NamedParameter],
) -> Result<(), EstimatorError> {
    let header_json = serde_json::to_string(header)
        .map_err(|error| format_error(path, ModelFormatProblem::Header(error.to_string())))?;
    let bytes: Vec<(&str, Vec<usize>, Vec<u8>)> = parameters
        .iter()
        .map(|parameter| {
            let shape = parameter.shape.iter().map(|&dim| dim.max(0) as usize).collect();
            let data = parameter.values.iter().flat_map(|value| value.to_le_bytes()).collect();
            (parameter.name.as_str(), shape, data)
        })
        .collect();
    let views = bytes
        .iter()
        .map(|(name, shape, data)| Ok((*name, TensorView::new(Dtype::F32, shape.clone(), data)?)))
        .collect::<Result<Vec<_>, safetensors::SafeTensorError>>()
        .map_err(|error| container_error(path, error))?;
    let metadata = Some(HashMap::from([(HEADER_KEY.to_owned(), header_json)]));
    let file = safetensors::serialize(views, &metadata).map_err(|error| container_error(path, error))?;
    std::fs::write(path, file).map_err(|source| EstimatorError::Io {
        action: "write",
        path: path.into(),
        source,
    })
}

/// Reads the model file at `path`, trained for `expected` features: its header and its
/// parameters, sorted by name, each one the architecture has, with its shape.
///
/// The checks run in this order, so that each file reports the problem a user can act on first:
/// the format version (before the rest of the header is parsed), the signature (a mismatch names
/// the differing feature), the architecture's options and the label map, then the parameters (element type,
/// unknown, misshapen, missing).
pub fn read_model_file(
    path: &Path,
    expected: &FeatureSignature,
) -> Result<(ModelHeader, Vec<NamedParameter>), EstimatorError> {
    let bytes = read(path)?;
    let header = parse_header(path, &bytes)?;
    header.signature.check(expected)?;
    header.model.validate()?;
    header.output_floor.check(header.labels).map_err(|problem| format_error(path, problem))?;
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
    header
        .model
        .check_parameters(&header.signature, &parameters)
        .map_err(|problem| format_error(path, problem))?;
    Ok((header, parameters))
}

/// Reads only the header of the model file at `path`: its architecture, signature and training.
pub fn read_header(path: &Path) -> Result<ModelHeader, EstimatorError> {
    parse_header(path, &read(path)?)
}

fn read(path: &Path) -> Result<Vec<u8>, EstimatorError> {
    std::fs::read(path).map_err(|source| EstimatorError::Io { action: "read", path: path.into(), source })
}

fn parse_header(path: &Path, bytes: &[u8]) -> Result<ModelHeader, EstimatorError> {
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

fn format_error(path: &Path, problem: ModelFormatProblem) -> EstimatorError {
    EstimatorError::ModelFormat { path: path.into(), problem }
}

fn container_error(path: &Path, error: safetensors::SafeTensorError) -> EstimatorError {
    format_error(path, ModelFormatProblem::Container(container_problem(&error)))
}

/// What a damaged safetensors container's error means, in words a user knows rather than the
/// library's variant names.
fn container_problem(error: &safetensors::SafeTensorError) -> String {
    use safetensors::SafeTensorError as E;
    match error {
        E::HeaderTooLarge | E::HeaderTooSmall | E::InvalidHeaderLength | E::InvalidHeaderStart => {
            "its first bytes are not a model file's header (is it a model file, and whole?)".into()
        }
        E::InvalidHeader | E::InvalidHeaderDeserialization | E::JsonError(_) => {
            "its header is damaged (the file may be truncated or overwritten)".into()
        }
        E::MetadataIncompleteBuffer | E::InvalidOffset(_) | E::TensorInvalidInfo | E::ValidationOverflow => {
            "it is shorter than its header says: the file is truncated".into()
        }
        E::TensorNotFound(name) => format!("it lacks the tensor `{name}`"),
        E::IoError(error) => format!("reading it failed: {error}"),
        other => format!("its tensors do not match its header ({other})"),
    }
}
