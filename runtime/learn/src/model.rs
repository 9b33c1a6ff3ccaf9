//! The estimator: TransformerConv layers with leaky ReLU, mean-and-sum readout, one linear output
//! under a smooth floor at zero.

use atamp_estimator::{
    EstimatorError, FeatureSignature, Graph, LabelScale, ModelConfig, ModelFormatProblem, NamedParameter,
    Origin, OutputFloor, TrainingRecord,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use tch::{nn, Device, Kind, Tensor};

use crate::batch::Batch;
use crate::error::LearnError;
use crate::linear::Linear;
use crate::transformer_conv::TransformerConv;

/// A graph-level regressor: a model, the signature it reads, and its parameters.
#[derive(Debug)]
pub struct Estimator {
    config: ModelConfig,
    signature: FeatureSignature,
    var_store: nn::VarStore,
    layers: Vec<TransformerConv>,
    output: Linear,
    labels: LabelScale,
    floor: OutputFloor,
    origin: Origin,
    training: Option<TrainingRecord>,
}

impl Estimator {
    /// A freshly initialised estimator for graphs of `signature`, its parameters drawn from a
    /// ChaCha8 generator seeded with `seed`.
    pub fn new(config: ModelConfig, signature: FeatureSignature, seed: u64) -> Result<Estimator, LearnError> {
        crate::init_threads();
        config.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let var_store = nn::VarStore::new(Device::Cpu);
        let root = var_store.root();
        let mut layers = Vec::with_capacity(config.layers);
        let mut in_width = signature.node_width();
        for layer in 0..config.layers {
            let path = &root / "layers" / layer;
            layers.push(TransformerConv::new(
                &path,
                in_width,
                signature.edge_width(),
                config.conv,
                &mut rng,
            )?);
            in_width = config.conv.output_width();
        }
        let output = Linear::new(&(&root / "output"), 2 * in_width, 1, true, &mut rng)?;
        Ok(Estimator {
            config,
            signature,
            var_store,
            layers,
            output,
            labels: LabelScale::default(),
            floor: OutputFloor::default(),
            origin: Origin::default(),
            training: None,
        })
    }

    /// The architecture.
    pub fn config(&self) -> &ModelConfig {
        &self.config
    }

    /// The featurisation signature the estimator reads.
    pub fn signature(&self) -> &FeatureSignature {
        &self.signature
    }

    /// How the parameters were trained, where [`crate::train`] made them (or the file they were
    /// loaded from says).
    pub fn training(&self) -> Option<&TrainingRecord> {
        self.training.as_ref()
    }

    /// The map from the network's output to labels.
    pub fn label_scale(&self) -> LabelScale {
        self.labels
    }

    /// Sets the map from the network's output to labels.
    pub fn set_label_scale(&mut self, labels: LabelScale) {
        self.labels = labels;
    }

    /// The floor under the labels.
    pub fn output_floor(&self) -> OutputFloor {
        self.floor
    }

    /// Sets the floor under the labels (a model file's, when loading one).
    pub fn set_output_floor(&mut self, floor: OutputFloor) {
        self.floor = floor;
    }

    /// The domain and featurisation the estimator was trained for, where recorded.
    pub fn origin(&self) -> &Origin {
        &self.origin
    }

    /// Records the domain and featurisation the estimator is trained for, for the model file.
    pub fn set_origin(&mut self, origin: Origin) {
        self.origin = origin;
    }

    /// Records how the parameters were trained, for the model file.
    pub(crate) fn set_training_record(&mut self, training: TrainingRecord) {
        self.training = Some(training);
    }

    /// The variables training updates, in a fixed order (sorted by name).
    pub(crate) fn trainable(&self) -> Vec<Tensor> {
        let mut variables: Vec<(String, Tensor)> = self.var_store.variables().into_iter().collect();
        variables.sort_by(|a, b| a.0.cmp(&b.0));
        variables.into_iter().map(|(_, tensor)| tensor).collect()
    }

    /// Predicts one graph's label.
    pub fn predict(&self, graph: &Graph) -> Result<f64, LearnError> {
        let predictions = self.predict_batch(std::slice::from_ref(graph))?;
        Ok(predictions.first().copied().unwrap_or(f64::NAN))
    }

    /// Predicts the labels of many graphs in one forward pass.
    pub fn predict_batch(&self, graphs: &[Graph]) -> Result<Vec<f64>, LearnError> {
        let graphs: Vec<&Graph> = graphs.iter().collect();
        self.predict_refs(&graphs)
    }

    pub(crate) fn predict_refs(&self, graphs: &[&Graph]) -> Result<Vec<f64>, LearnError> {
        if graphs.is_empty() {
            return Ok(Vec::new());
        }
        let batch = self.batch(graphs)?;
        let predictions = tch::no_grad(|| self.forward(&batch))?;
        // The floor is taken in double precision on the single-precision outputs, exactly as
        // `CompiledEstimator` takes it, so that the two passes differ only by their sums' order.
        Ok(Vec::<f32>::try_from(&predictions)?
            .into_iter()
            .map(|z| self.floor.label(self.labels, f64::from(z)))
            .collect())
    }

    /// Stacks graphs after checking their widths against the signature.
    pub(crate) fn batch(&self, graphs: &[&Graph]) -> Result<Batch, LearnError> {
        for (position, graph) in graphs.iter().enumerate() {
            graph.check_widths(position, &self.signature)?;
        }
        Batch::new(graphs, self.signature.node_width(), self.signature.edge_width())
    }

    /// The network's outputs `[graphs]` for a batch (labels before [`LabelScale`]), differentiable.
    pub(crate) fn forward(&self, batch: &Batch) -> Result<Tensor, LearnError> {
        let mut hidden = batch.nodes.shallow_clone();
        for layer in &self.layers {
            hidden = layer.forward(&hidden, &batch.edge_index, &batch.edge_features)?.f_leaky_relu()?;
        }
        let width = hidden.size().get(1).copied().unwrap_or(0);
        let n_graphs = batch.n_graphs as i64;
        let options = (hidden.kind(), hidden.device());
        let sums = Tensor::f_zeros([n_graphs, width], options)?.f_index_add(0, &batch.node_graph, &hidden)?;
        let counts = Tensor::f_zeros([n_graphs], options)?.f_index_add(
            0,
            &batch.node_graph,
            &Tensor::f_ones([batch.node_graph.size().first().copied().unwrap_or(0)], options)?,
        )?;
        let means = sums.f_div(&counts.f_unsqueeze(1)?)?;
        let readout = Tensor::f_cat(&[&means, &sums], 1)?;
        Ok(self.output.forward(&readout)?.f_view([-1])?)
    }

    /// The floored outputs `p = f + (√(x² + 1) − 1) / β`, `x = β (z − f)`, of the outputs `z`, in
    /// standardised units (what training's loss compares with the standardised labels),
    /// differentiable.
    pub(crate) fn floored(&self, outputs: &Tensor) -> Result<Tensor, LearnError> {
        let floor = self.floor.standardised(self.labels);
        let beta = self.floor.sharpness;
        // x² / (√(x² + 1) + 1), as `OutputFloor::label` computes √(x² + 1) − 1.
        let x = outputs.f_sub_scalar(floor)?.f_mul_scalar(beta)?;
        let squared = x.f_square()?;
        let bend = squared.f_div(&squared.f_add_scalar(1.0)?.f_sqrt()?.f_add_scalar(1.0)?)?;
        Ok(bend.f_div_scalar(beta)?.f_add_scalar(floor)?)
    }

    /// Every parameter's values, sorted by name.
    pub fn parameters(&self) -> Result<Vec<NamedParameter>, LearnError> {
        let mut variables: Vec<(String, Tensor)> = self.var_store.variables().into_iter().collect();
        variables.sort_by(|a, b| a.0.cmp(&b.0));
        variables
            .into_iter()
            .map(|(name, tensor)| {
                let values = Vec::<f32>::try_from(&tensor.f_to_kind(Kind::Float)?.f_flatten(0, -1)?)?;
                Ok(NamedParameter { name, shape: tensor.size(), values })
            })
            .collect()
    }

    /// Overwrites every parameter: `parameters` must name each exactly once, with its shape
    /// ([`ModelConfig::check_parameters`]).
    pub fn set_parameters(&mut self, parameters: &[NamedParameter]) -> Result<(), LearnError> {
        let problem = |problem| LearnError::Estimator(EstimatorError::Parameters(problem));
        self.config.check_parameters(&self.signature, parameters).map_err(problem)?;
        let mut variables = self.var_store.variables();
        for parameter in parameters {
            // `check_parameters` knows the names the layers register (a test holds the two
            // equal), so every name is found.
            let Some(variable) = variables.get_mut(&parameter.name) else {
                return Err(problem(ModelFormatProblem::UnknownParameter { name: parameter.name.clone() }));
            };
            let values = Tensor::f_from_slice(&parameter.values)?.f_view(parameter.shape.as_slice())?;
            tch::no_grad(|| variable.f_copy_(&values))?;
        }
        Ok(())
    }
}
