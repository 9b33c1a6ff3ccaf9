//! How a model was trained, as its file records it: the options (loss, optimiser, learning rate,
//! batches, epochs, split), the errors after every epoch, the epoch kept and its held-out
//! measures.
//!
//! `atamp-learn` trains with these options and fills in the report; they are plain data here so
//! that reading a model file, and checking options before training, need no libtorch.

use serde::{Deserialize, Serialize};

use crate::architecture::ModelConfig;
use crate::error::EstimatorError;
use crate::held_out::OrderAccuracy;

/// The loss minimised in training.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Loss {
    /// Mean absolute error (`L1Loss`).
    #[default]
    Mae,
    /// Mean squared error (`MSELoss`).
    Mse,
}

/// Which update rule training uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Optimiser {
    /// `torch.optim.Adagrad` with `lr_decay = 0`, `weight_decay = 0`,
    /// `initial_accumulator_value = 0`, `eps = 1e-10`.
    #[default]
    Adagrad,
    /// `torch.optim.Adam` with `betas = (0.9, 0.999)`, `eps = 1e-8`, no weight decay.
    Adam,
    /// Plain gradient descent: `torch.optim.SGD` without momentum.
    Sgd,
}

/// Everything that shapes a training run besides the data and the seed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainOptions {
    /// The architecture.
    pub model: ModelConfig,
    /// The loss.
    pub loss: Loss,
    /// The update rule.
    pub optimiser: Optimiser,
    /// The learning rate.
    pub learning_rate: f64,
    /// Graphs per gradient step.
    pub batch_size: usize,
    /// Passes over the training graphs.
    pub epochs: usize,
    /// The share of graphs held out from training to measure it, in `[0, 1)`.
    pub held_out_fraction: f64,
    /// Whether the network learns labels standardised by the training labels' mean and
    /// standard deviation ([`crate::LabelScale`]); records of older files, without it, did not.
    #[serde(default)]
    pub normalise_labels: bool,
}

impl Default for TrainOptions {
    /// The paper's settings: MAE, AdaGrad at 0.05, batches of 8, 10 epochs; 10% held out, and
    /// standardised labels.
    fn default() -> TrainOptions {
        TrainOptions {
            model: ModelConfig::default(),
            loss: Loss::Mae,
            optimiser: Optimiser::Adagrad,
            learning_rate: 0.05,
            batch_size: 8,
            epochs: 10,
            held_out_fraction: 0.1,
            normalise_labels: true,
        }
    }
}

impl TrainOptions {
    /// Checks the ranges of the numeric options and the model's.
    pub fn validate(&self) -> Result<(), EstimatorError> {
        self.model.validate()?;
        let invalid = |name, value: String, requirement| {
            Err(EstimatorError::InvalidOption { name, value, requirement })
        };
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return invalid("learning_rate", self.learning_rate.to_string(), "it must be positive");
        }
        if self.batch_size == 0 {
            return invalid("batch_size", "0".into(), "it must be positive");
        }
        if !(0.0..1.0).contains(&self.held_out_fraction) {
            return invalid("held_out_fraction", self.held_out_fraction.to_string(), "it must lie in [0, 1)");
        }
        Ok(())
    }
}

/// The errors after one epoch.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpochReport {
    /// The epoch, from 1; 0 is the untrained model.
    pub epoch: usize,
    /// The mean absolute error over the training graphs, after the epoch.
    pub train_mae: f64,
    /// The mean absolute error over the held-out graphs, after the epoch; `None` without any.
    pub held_out_mae: Option<f64>,
}

/// What a training run did: the split and every epoch's errors, the untrained model's first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainReport {
    /// The seed of the split, the shuffles and the initial parameters.
    pub seed: u64,
    /// The number of graphs trained on.
    pub n_train: usize,
    /// The number of graphs held out.
    pub n_held_out: usize,
    /// Epoch 0 (before training), then one report per epoch.
    pub epochs: Vec<EpochReport>,
    /// The epoch whose parameters training kept: the one of the lowest held-out MAE (the
    /// earliest of equals; epoch 0, untrained, counts), or the last without held-out graphs.
    pub best_epoch: usize,
    /// The kept parameters' measures on the held-out graphs, beside the constant baseline's;
    /// `None` where none were held out or they were not measured.
    pub held_out: Option<HeldOutMeasures>,
}

/// How well the kept parameters estimate the held-out graphs, and how well the constant
/// baseline does.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeldOutMeasures {
    /// The mean absolute error of the kept parameters (the best epoch's).
    pub mae: f64,
    /// How often their estimates order pairs of held-out graphs as the labels do
    /// (`crate::order_accuracy`); `None` where no pair has unequal labels.
    pub order: Option<OrderAccuracy>,
    /// The constant baseline: the median training label, predicted for every held-out graph.
    pub constant_label: f64,
    /// The baseline's mean absolute error (its order accuracy is 0.5: every pair is a tie).
    pub constant_mae: f64,
}

/// The options and outcome of the run that trained a model, kept in its file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainingRecord {
    /// The options trained with.
    pub options: TrainOptions,
    /// The split and the errors per epoch.
    pub report: TrainReport,
}
