//! The estimator's architecture as data: hyperparameters, the label map and its floor, the names
//! of what it was trained for, and the parameters (names and shapes) an architecture has.
//!
//! These are what a model file records and what both forward passes (libtorch's in
//! `atamp-learn`, the plain-Rust one in [`crate::CompiledEstimator`]) are built from, so they
//! live here, below both.

use serde::{Deserialize, Serialize};

use crate::error::{EstimatorError, ModelFormatProblem};
use crate::signature::FeatureSignature;

/// The architecture's hyperparameters, recorded in every model file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelConfig {
    /// How many TransformerConv layers (the paper's estimator has 3).
    pub layers: usize,
    /// Each layer's options: the first reads the node features, the others the previous output.
    pub conv: ConvConfig,
}

impl Default for ModelConfig {
    /// Three layers of four concatenated heads 16 wide (64 columns), root weight, no gate.
    fn default() -> ModelConfig {
        ModelConfig {
            layers: 3,
            conv: ConvConfig { out_channels: 16, heads: 4, concat: true, beta: false, root_weight: true },
        }
    }
}

/// The most layers a model may have: far more than any estimator trained here.
pub const MAX_LAYERS: usize = 1024;

/// The widest a layer's projections may be (`heads × out_channels`): far wider than any
/// estimator trained here.
pub const MAX_LAYER_WIDTH: usize = 1 << 16;

impl ModelConfig {
    /// Checks that every width is positive, that there are at most [`MAX_LAYERS`] layers and
    /// that `heads × out_channels` is at most [`MAX_LAYER_WIDTH`].
    pub fn validate(&self) -> Result<(), EstimatorError> {
        let positive = |name, value: usize| match value {
            0 => Err(EstimatorError::InvalidOption {
                name,
                value: "0".into(),
                requirement: "it must be positive",
            }),
            _ => Ok(()),
        };
        positive("layers", self.layers)?;
        positive("heads", self.conv.heads)?;
        positive("out_channels", self.conv.out_channels)?;
        // A model file's header is untrusted: the parameter shapes are computed from it before
        // any tensor is compared, so a header claiming 10^11 layers allocated until out of
        // memory, and 2^62 heads overflowed the widths (found by fuzz/fuzz_targets/model_file.rs).
        if self.layers > MAX_LAYERS {
            return Err(EstimatorError::InvalidOption {
                name: "layers",
                value: self.layers.to_string(),
                requirement: "it must be at most 1024",
            });
        }
        match self.conv.heads.checked_mul(self.conv.out_channels) {
            Some(width) if width <= MAX_LAYER_WIDTH => Ok(()),
            _ => Err(EstimatorError::InvalidOption {
                name: "heads",
                value: self.conv.heads.to_string(),
                requirement: "heads × out_channels must be at most 65536",
            }),
        }
    }

    /// Every parameter the architecture has for graphs of `signature`, with its shape, sorted
    /// by name: the names and shapes of PyTorch Geometric's `TransformerConv` under
    /// `layers.{l}.`, then `output.weight` and `output.bias`.
    pub fn parameter_shapes(&self, signature: &FeatureSignature) -> Vec<(String, Vec<i64>)> {
        let conv = self.conv;
        let (inner, output_width) = ((conv.heads * conv.out_channels) as i64, conv.output_width() as i64);
        let edge_width = signature.edge_width() as i64;
        let mut in_width = signature.node_width() as i64;
        let mut shapes = Vec::new();
        for layer in 0..self.layers {
            let mut add =
                |name: &str, shape: Vec<i64>| shapes.push((format!("layers.{layer}.{name}"), shape));
            for projection in ["lin_key", "lin_query", "lin_value"] {
                add(&format!("{projection}.weight"), vec![inner, in_width]);
                add(&format!("{projection}.bias"), vec![inner]);
            }
            // As in `TransformerConv::new`: no edge projection without edge features, and a
            // `lin_skip` even without `root_weight`.
            if edge_width > 0 {
                add("lin_edge.weight", vec![inner, edge_width]);
            }
            add("lin_skip.weight", vec![output_width, in_width]);
            add("lin_skip.bias", vec![output_width]);
            if conv.beta && conv.root_weight {
                add("lin_beta.weight", vec![1, 3 * output_width]);
            }
            in_width = output_width;
        }
        shapes.push(("output.weight".into(), vec![1, 2 * in_width]));
        shapes.push(("output.bias".into(), vec![1]));
        shapes.sort_by(|a, b| a.0.cmp(&b.0));
        shapes
    }

    /// Checks that `parameters` name every parameter of the architecture exactly once, each with
    /// its shape and as many values: the first unknown or misshapen parameter in the order
    /// given, else the first missing one by name.
    pub fn check_parameters(
        &self,
        signature: &FeatureSignature,
        parameters: &[NamedParameter],
    ) -> Result<(), ModelFormatProblem> {
        let shapes = self.parameter_shapes(signature);
        for parameter in parameters {
            let Some((_, expected)) = shapes.iter().find(|(name, _)| *name == parameter.name) else {
                return Err(ModelFormatProblem::UnknownParameter { name: parameter.name.clone() });
            };
            if *expected != parameter.shape
                || parameter.values.len() as i64 != expected.iter().product::<i64>()
            {
                return Err(ModelFormatProblem::ParameterShape {
                    name: parameter.name.clone(),
                    found: parameter.shape.iter().map(|&dim| dim.max(0) as usize).collect(),
                    expected: expected.clone(),
                });
            }
        }
        match shapes.into_iter().find(|(name, _)| !parameters.iter().any(|parameter| parameter.name == *name))
        {
            Some((name, _)) => Err(ModelFormatProblem::MissingParameter { name }),
            None => Ok(()),
        }
    }
}

/// The options of one `TransformerConv` layer, named as PyTorch Geometric's constructor names
/// them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ConvConfig {
    /// The width of each head's output (`out_channels`).
    pub out_channels: usize,
    /// The number of attention heads (`heads`).
    pub heads: usize,
    /// Whether heads are concatenated (`heads × out_channels` wide) or averaged.
    pub concat: bool,
    /// Whether a learnt gate mixes the root term and the message (`beta`; needs `root_weight`).
    pub beta: bool,
    /// Whether the node's own transformed features are added (`root_weight`).
    pub root_weight: bool,
}

impl ConvConfig {
    /// The width of the layer's output rows.
    pub fn output_width(&self) -> usize {
        match self.concat {
            true => self.heads * self.out_channels,
            false => self.out_channels,
        }
    }
}

/// The slope of the leaky ReLU after each layer: PyTorch's default.
pub const LEAKY_RELU_SLOPE: f64 = 0.01;

/// A named parameter's values, row-major, with its shape.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedParameter {
    /// The parameter's name in the `VarStore` (`layers.0.lin_query.weight`, `output.bias`, …).
    pub name: String,
    /// Its shape.
    pub shape: Vec<i64>,
    /// Its values, row-major.
    pub values: Vec<f32>,
}

/// The affine map from the network's output to a label: `label = offset + scale × output`, taken
/// after the [`OutputFloor`].
///
/// Training sets it to the training labels' mean and standard deviation, so that the network
/// learns numbers of order one whatever the units of the costs (NAMO's run to hundreds); an
/// untrained estimator has the identity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LabelScale {
    /// Added to the scaled output.
    pub offset: f64,
    /// The output's factor.
    pub scale: f64,
}

impl Default for LabelScale {
    fn default() -> LabelScale {
        LabelScale { offset: 0.0, scale: 1.0 }
    }
}

impl LabelScale {
    /// A label from the network's output.
    pub fn label(&self, output: f64) -> f64 {
        self.offset + self.scale * output
    }
}

/// The smooth floor under the estimator's labels: costs are never negative, and a linear output
/// that goes below zero is one preparation exploits (states estimated at −119).
///
/// With `z` the network's standardised output, `f = (label − offset) / scale` the floor in the
/// same units and `x = β (z − f)`, the network's prediction is `p = f + (√(x² + 1) − 1) / β` and
/// its label `offset + scale × p`: smooth, never below `label` and equal to it at `z = f`, and
/// within `1 / (2 β² (z − f))` of `z − 1/β` above the floor (0.03 standard deviations one above
/// it, for `β = 4`). Below the floor it mirrors what is above, so its slope never fades: the
/// softplus floor `f + softplus(x) / β`, whose slope falls as `eˣ`, stalled training for good
/// in one epoch of AdaGrad at 0.05 (its first steps throw the outputs tens of standard
/// deviations under the floor, where no gradient reaches them), on NAMO's data and on the tests'.
/// Training minimises its loss on `p`, so the network learns through the floor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OutputFloor {
    /// The lowest label (0: labels are costs).
    pub label: f64,
    /// `β`, in inverse standardised units: how sharply the floor bends (over `1/β` standard
    /// deviations).
    pub sharpness: f64,
}

impl Default for OutputFloor {
    /// A floor at 0 bending with `β = 4`.
    fn default() -> OutputFloor {
        OutputFloor { label: 0.0, sharpness: 4.0 }
    }
}

impl OutputFloor {
    /// The floor `f` in the network's standardised units under `labels`.
    pub fn standardised(&self, labels: LabelScale) -> f64 {
        (self.label - labels.offset) / labels.scale
    }

    /// The label of the network's standardised output `z`: `offset + scale × p`, and never
    /// below the floor (`max` only absorbs the rounding of `offset + scale × f`).
    pub fn label(&self, labels: LabelScale, z: f64) -> f64 {
        let floor = self.standardised(labels);
        let x = self.sharpness * (z - floor);
        // √(x² + 1) − 1, written as x² / (√(x² + 1) + 1) so that a small x keeps its digits.
        let bend = x * x / (x.hypot(1.0) + 1.0);
        labels.label(floor + bend / self.sharpness).max(self.label)
    }

    /// Checks that the floor and the sharpness are finite and the sharpness positive, with a
    /// label map of positive scale (else the floor would be a ceiling).
    pub fn check(&self, labels: LabelScale) -> Result<(), ModelFormatProblem> {
        let fine = self.label.is_finite()
            && self.sharpness.is_finite()
            && self.sharpness > 0.0
            && labels.offset.is_finite()
            && labels.scale.is_finite()
            && labels.scale > 0.0;
        match fine {
            true => Ok(()),
            false => Err(ModelFormatProblem::LabelMap {
                offset: labels.offset,
                scale: labels.scale,
                floor: self.label,
                sharpness: self.sharpness,
            }),
        }
    }
}

/// What the estimator was trained for, by name, as the model file records it.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Origin {
    /// The domain whose states it estimates.
    pub domain: Option<String>,
    /// The featurisation it reads.
    pub featurisation: Option<String>,
}
