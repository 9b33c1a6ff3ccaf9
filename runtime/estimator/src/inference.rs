//! The estimator's forward pass in plain Rust, for predicting one small graph at a time.
//!
//! Preparation (the paper's Algorithm 2) asks for one estimate per annealing step, thousands in
//! a row, each of a graph of a dozen nodes; libtorch spends far longer dispatching its dozens of
//! operators than computing them, and planning should not link libtorch at all.
//! [`CompiledEstimator`] holds the parameters of a model file and computes the function
//! `atamp-learn`'s `Estimator` computes — TransformerConv layers as its `TransformerConv`
//! computes them, leaky ReLU, mean‖sum readout, linear output, output floor and label scale — in single
//! precision, equal to libtorch's up to the order of floating-point sums (a test of
//! `atamp-learn` holds them within 1e-5 relative).

use std::path::Path;

use crate::architecture::{
    ConvConfig, LabelScale, ModelConfig, NamedParameter, Origin, OutputFloor, LEAKY_RELU_SLOPE,
};
use crate::error::{EstimatorError, ModelFormatProblem};
use crate::graph::Graph;
use crate::model_file::{read_model_file, ModelHeader};
use crate::record::TrainingRecord;
use crate::signature::FeatureSignature;

/// `y = W x + b` over rows. The weight is kept transposed, `[in, out]` row-major, so that each
/// input adds a scaled weight row to the whole output row: loops over the outputs, which the
/// compiler vectorises whatever the input width (NAMO's edge rows are 2 wide).
#[derive(Clone, Debug)]
struct Dense {
    transposed: Vec<f32>,
    bias: Option<Vec<f32>>,
    in_width: usize,
    out_width: usize,
}

impl Dense {
    /// The layer of a `[out, in]` row-major weight.
    fn new(weight: &[f32], bias: Option<Vec<f32>>, in_width: usize, out_width: usize) -> Dense {
        let mut transposed = vec![0.0_f32; weight.len()];
        for o in 0..out_width {
            for i in 0..in_width {
                transposed[i * out_width + o] = weight[o * in_width + i];
            }
        }
        Dense { transposed, bias, in_width, out_width }
    }

    /// Applies the layer to `rows` (row-major, `in_width` wide).
    fn apply(&self, rows: &[f32]) -> Vec<f32> {
        let (width, n) = (self.out_width, rows.len() / self.in_width.max(1));
        let mut out = vec![0.0_f32; n * width];
        for (row, y) in rows.chunks_exact(self.in_width.max(1)).zip(out.chunks_exact_mut(width.max(1))) {
            if let Some(bias) = &self.bias {
                y.copy_from_slice(bias);
            }
            for (x, weights) in row.iter().zip(self.transposed.chunks_exact(width.max(1))) {
                for (y, w) in y.iter_mut().zip(weights) {
                    *y += x * w;
                }
            }
        }
        out
    }
}

/// `a · b` over eight running sums, which the compiler turns into vector instructions (a single
/// running sum would fix the order of additions and keep it scalar).
fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut lanes = [0.0_f32; 8];
    let (a_chunks, b_chunks) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f32 = a_chunks.remainder().iter().zip(b_chunks.remainder()).map(|(x, y)| x * y).sum();
    for (x, y) in a_chunks.zip(b_chunks) {
        for lane in 0..8 {
            lanes[lane] += x[lane] * y[lane];
        }
    }
    lanes.iter().sum::<f32>() + tail
}

#[derive(Clone, Debug)]
struct Layer {
    config: ConvConfig,
    query: Dense,
    key: Dense,
    value: Dense,
    edge: Option<Dense>,
    skip: Dense,
    beta: Option<Dense>,
}

/// A trained estimator's forward pass in plain Rust: a model file's header and its parameters,
/// laid out for [`CompiledEstimator::predict`].
#[derive(Clone, Debug)]
pub struct CompiledEstimator {
    header: ModelHeader,
    layers: Vec<Layer>,
    output: Dense,
}

impl CompiledEstimator {
    /// Reads the model file at `path`, checking that it was trained for `expected` features,
    /// without libtorch; it fails as `atamp-learn`'s `Estimator::load` does (see
    /// [`read_model_file`]).
    pub fn load(path: &Path, expected: &FeatureSignature) -> Result<CompiledEstimator, EstimatorError> {
        let (header, parameters) = read_model_file(path, expected)?;
        CompiledEstimator::from_parameters(header, &parameters).map_err(|error| match error {
            EstimatorError::Parameters(problem) => EstimatorError::ModelFormat { path: path.into(), problem },
            other => other,
        })
    }

    /// The forward pass of the model `header` describes with `parameters` (in any order), which
    /// must be every parameter of its architecture with its shape
    /// ([`ModelConfig::check_parameters`]), else [`EstimatorError::Parameters`].
    pub fn from_parameters(
        header: ModelHeader,
        parameters: &[NamedParameter],
    ) -> Result<CompiledEstimator, EstimatorError> {
        let config = header.model;
        config.validate()?;
        header.output_floor.check(header.labels).map_err(EstimatorError::Parameters)?;
        config.check_parameters(&header.signature, parameters).map_err(EstimatorError::Parameters)?;
        let find = |name: String| -> Result<&NamedParameter, EstimatorError> {
            parameters
                .iter()
                .find(|p| p.name == name)
                .ok_or(EstimatorError::Parameters(ModelFormatProblem::MissingParameter { name }))
        };
        // The shapes were checked above, so each weight is `[out, in]`.
        let dense = |prefix: &str, bias: bool| -> Result<Dense, EstimatorError> {
            let weight = find(format!("{prefix}.weight"))?;
            let (out_width, in_width) = match weight.shape.as_slice() {
                [o, i] => (*o as usize, *i as usize),
                _ => {
                    return Err(EstimatorError::Parameters(ModelFormatProblem::ParameterShape {
                        name: weight.name.clone(),
                        found: weight.shape.iter().map(|&d| d.max(0) as usize).collect(),
                        expected: vec![0, 0],
                    }))
                }
            };
            let bias = match bias {
                true => Some(find(format!("{prefix}.bias"))?.values.clone()),
                false => None,
            };
            Ok(Dense::new(&weight.values, bias, in_width, out_width))
        };
        let mut layers = Vec::with_capacity(config.layers);
        for l in 0..config.layers {
            let prefix = format!("layers.{l}");
            let conv = config.conv;
            layers.push(Layer {
                config: conv,
                query: dense(&format!("{prefix}.lin_query"), true)?,
                key: dense(&format!("{prefix}.lin_key"), true)?,
                value: dense(&format!("{prefix}.lin_value"), true)?,
                edge: match header.signature.edge_width() {
                    0 => None,
                    _ => Some(dense(&format!("{prefix}.lin_edge"), false)?),
                },
                skip: dense(&format!("{prefix}.lin_skip"), true)?,
                beta: match conv.beta && conv.root_weight {
                    true => Some(dense(&format!("{prefix}.lin_beta"), false)?),
                    false => None,
                },
            });
        }
        let output = dense("output", true)?;
        Ok(CompiledEstimator { header, layers, output })
    }

    /// The header of the model: architecture, signature, label scale, origin, training.
    pub fn header(&self) -> &ModelHeader {
        &self.header
    }

    /// The architecture.
    pub fn config(&self) -> &ModelConfig {
        &self.header.model
    }

    /// The featurisation signature the estimator reads.
    pub fn signature(&self) -> &FeatureSignature {
        &self.header.signature
    }

    /// The map from the network's output to labels.
    pub fn label_scale(&self) -> LabelScale {
        self.header.labels
    }

    /// The floor under the labels.
    pub fn output_floor(&self) -> OutputFloor {
        self.header.output_floor
    }

    /// The domain and featurisation the estimator was trained for, where recorded.
    pub fn origin(&self) -> &Origin {
        &self.header.origin
    }

    /// How the parameters were trained, where the model file says.
    pub fn training(&self) -> Option<&TrainingRecord> {
        self.header.training.as_ref()
    }

    /// Predicts one graph's label.
    pub fn predict(&self, graph: &Graph) -> Result<f64, EstimatorError> {
        graph.check_widths(0, &self.header.signature)?;
        Ok(self.forward(graph))
    }

    /// Predicts each graph's label, one at a time; a graph of the wrong widths is named by its
    /// position.
    pub fn predict_batch(&self, graphs: &[Graph]) -> Result<Vec<f64>, EstimatorError> {
        graphs
            .iter()
            .enumerate()
            .map(|(position, graph)| {
                graph.check_widths(position, &self.header.signature)?;
                Ok(self.forward(graph))
            })
            .collect()
    }

    /// The label of a graph whose widths are the signature's.
    fn forward(&self, graph: &Graph) -> f64 {
        let (sources, targets, edges) = (graph.sources(), graph.targets(), graph.edge_features());
        let n = graph.n_nodes();
        let mut hidden = graph.nodes().to_vec();
        for layer in &self.layers {
            hidden = layer.forward(&hidden, n, sources, targets, edges);
            for x in &mut hidden {
                if *x < 0.0 {
                    *x *= LEAKY_RELU_SLOPE as f32;
                }
            }
        }
        let width = hidden.len() / n;
        let mut readout = vec![0.0_f32; 2 * width];
        for row in hidden.chunks_exact(width) {
            for (c, x) in row.iter().enumerate() {
                readout[width + c] += x;
            }
        }
        for c in 0..width {
            readout[c] = readout[width + c] / n as f32;
        }
        // The floor is taken in double precision on the single-precision output, as
        // `atamp-learn`'s `Estimator` takes it, so that the two stay equal within rounding.
        self.header.output_floor.label(self.header.labels, f64::from(self.output.apply(&readout)[0]))
    }
}

impl Layer {
    fn forward(&self, nodes: &[f32], n: usize, sources: &[i64], targets: &[i64], edges: &[f32]) -> Vec<f32> {
        let (heads, channels) = (self.config.heads, self.config.out_channels);
        let inner = heads * channels;
        let (query, key, value) = (self.query.apply(nodes), self.key.apply(nodes), self.value.apply(nodes));
        let edge = self.edge.as_ref().map(|d| d.apply(edges));
        let scale = (channels as f32).sqrt();
        let n_edges = sources.len();
        // Each edge's keys and values with the edge term added, and its score per head.
        let mut keyed = vec![0.0_f32; n_edges * inner];
        let mut valued = vec![0.0_f32; n_edges * inner];
        let mut scores = vec![0.0_f32; n_edges * heads];
        for k in 0..n_edges {
            let (s, t) = (sources[k] as usize, targets[k] as usize);
            for i in 0..inner {
                let e = edge.as_ref().map_or(0.0, |e| e[k * inner + i]);
                keyed[k * inner + i] = key[s * inner + i] + e;
                valued[k * inner + i] = value[s * inner + i] + e;
            }
            for h in 0..heads {
                let range = h * channels..(h + 1) * channels;
                scores[k * heads + h] =
                    dot(&query[t * inner..][range.clone()], &keyed[k * inner..][range]) / scale;
            }
        }
        // The softmax over each target's incoming edges, shifted by their maximum.
        let mut maxima = vec![f32::NEG_INFINITY; n * heads];
        for k in 0..n_edges {
            let t = targets[k] as usize;
            for h in 0..heads {
                maxima[t * heads + h] = maxima[t * heads + h].max(scores[k * heads + h]);
            }
        }
        let mut sums = vec![0.0_f32; n * heads];
        for k in 0..n_edges {
            let t = targets[k] as usize;
            for h in 0..heads {
                let e = (scores[k * heads + h] - maxima[t * heads + h]).exp();
                scores[k * heads + h] = e;
                sums[t * heads + h] += e;
            }
        }
        let mut aggregated = vec![0.0_f32; n * inner];
        for k in 0..n_edges {
            let t = targets[k] as usize;
            for h in 0..heads {
                let alpha = scores[k * heads + h] / (sums[t * heads + h] + 1e-16);
                for c in 0..channels {
                    aggregated[t * inner + h * channels + c] += alpha * valued[k * inner + h * channels + c];
                }
            }
        }
        let mut out = match self.config.concat {
            true => aggregated,
            false => aggregated
                .chunks_exact(inner)
                .flat_map(|row| {
                    (0..channels)
                        .map(move |c| (0..heads).map(|h| row[h * channels + c]).sum::<f32>() / heads as f32)
                })
                .collect(),
        };
        if self.config.root_weight {
            let root = self.skip.apply(nodes);
            match &self.beta {
                Some(beta) => {
                    let width = out.len() / n;
                    for i in 0..n {
                        let (o, r) =
                            (out[i * width..(i + 1) * width].to_vec(), &root[i * width..(i + 1) * width]);
                        let input: Vec<f32> =
                            o.iter().chain(r).copied().chain(o.iter().zip(r).map(|(a, b)| a - b)).collect();
                        // β·root + (1 − β)·message, as the libtorch layer writes it.
                        let gate = 1.0 / (1.0 + (-beta.apply(&input)[0]).exp());
                        for c in 0..width {
                            out[i * width + c] = gate * r[c] + (1.0 - gate) * o[c];
                        }
                    }
                }
                None => out.iter_mut().zip(&root).for_each(|(o, r)| *o += r),
            }
        }
        out
    }
}
