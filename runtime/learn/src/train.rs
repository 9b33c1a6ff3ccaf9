//! Training: a seeded split, shuffled mini-batches, per-epoch errors on both halves.

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use tch::Reduction;

use crate::error::LearnError;
use crate::graph::{Dataset, Graph};
use crate::model::{Estimator, LabelScale, ModelConfig};
use crate::optimiser::{Optimiser, OptimiserState};

/// The loss minimised in training.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Loss {
    /// Mean absolute error (`L1Loss`).
    #[default]
    Mae,
    /// Mean squared error (`MSELoss`).
    Mse,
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
    pub fn validate(&self) -> Result<(), LearnError> {
        self.model.validate()?;
        let invalid =
            |name, value: String, requirement| Err(LearnError::InvalidOption { name, value, requirement });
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
}

/// The options and outcome of the run that trained a model, kept in its file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainingRecord {
    /// The options trained with.
    pub options: TrainOptions,
    /// The split and the errors per epoch.
    pub report: TrainReport,
}

/// Graphs per forward pass when only measuring errors.
const EVALUATION_BATCH: usize = 256;

/// Trains an estimator on `dataset`, calling `progress` after the untrained model's evaluation
/// and after every epoch. The same dataset, options and seed give the same parameters, bit for
/// bit, whatever else the process does at the same time.
pub fn train(
    dataset: &Dataset,
    options: &TrainOptions,
    seed: u64,
    mut progress: impl FnMut(&EpochReport),
) -> Result<(Estimator, TrainReport), LearnError> {
    options.validate()?;
    if dataset.len() < 2 {
        return Err(LearnError::DatasetTooSmall { n_graphs: dataset.len() });
    }
    let mut estimator = Estimator::new(options.model, dataset.signature().clone(), seed)?;
    // The parameters draw from stream 0 of the seed; the split and the shuffles from stream 1.
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    let (mut train_graphs, held_out_graphs) = split(dataset.graphs(), options.held_out_fraction, &mut rng);

    let mut report = TrainReport {
        seed,
        n_train: train_graphs.len(),
        n_held_out: held_out_graphs.len(),
        epochs: Vec::with_capacity(options.epochs + 1),
    };
    let mut record = |estimator: &Estimator, epoch, train_graphs: &[&Graph]| -> Result<(), LearnError> {
        let epoch_report = EpochReport {
            epoch,
            train_mae: mean_absolute_error(estimator, train_graphs)?,
            held_out_mae: match held_out_graphs.is_empty() {
                true => None,
                false => Some(mean_absolute_error(estimator, &held_out_graphs)?),
            },
        };
        progress(&epoch_report);
        report.epochs.push(epoch_report);
        Ok(())
    };
    // Epoch 0 is the untrained network, already mapped to the labels' scale.
    let labels = match options.normalise_labels {
        true => standardising(&train_graphs),
        false => LabelScale::default(),
    };
    estimator.set_label_scale(labels);
    record(&estimator, 0, &train_graphs)?;

    let mut optimiser = OptimiserState::new(options.optimiser, options.learning_rate, estimator.trainable())?;
    for epoch in 1..=options.epochs {
        train_graphs.shuffle(&mut rng);
        for chunk in train_graphs.chunks(options.batch_size) {
            let batch = estimator.batch(chunk)?;
            let outputs = estimator.forward(&batch)?;
            let targets = batch.labels.f_sub_scalar(labels.offset)?.f_div_scalar(labels.scale)?;
            let loss = match options.loss {
                Loss::Mae => outputs.f_l1_loss(&targets, Reduction::Mean)?,
                Loss::Mse => outputs.f_mse_loss(&targets, Reduction::Mean)?,
            };
            optimiser.zero_grad()?;
            loss.f_backward()?;
            optimiser.step()?;
        }
        record(&estimator, epoch, &train_graphs)?;
    }
    estimator.set_training_record(TrainingRecord { options: *options, report: report.clone() });
    Ok((estimator, report))
}

/// The scale that standardises the labels of `graphs`: their mean, and their standard
/// deviation (1 where they are all equal).
fn standardising(graphs: &[&Graph]) -> LabelScale {
    let n = graphs.len().max(1) as f64;
    let mean = graphs.iter().map(|g| g.label()).sum::<f64>() / n;
    let variance = graphs.iter().map(|g| (g.label() - mean).powi(2)).sum::<f64>() / n;
    let deviation = variance.sqrt();
    LabelScale { offset: mean, scale: if deviation > 1e-9 { deviation } else { 1.0 } }
}

/// Shuffles the graphs and holds out `fraction` of them (at least one, and never all, where the
/// fraction is positive).
fn split<'a>(graphs: &'a [Graph], fraction: f64, rng: &mut ChaCha8Rng) -> (Vec<&'a Graph>, Vec<&'a Graph>) {
    let mut order: Vec<&Graph> = graphs.iter().collect();
    order.shuffle(rng);
    let n_held_out = match fraction > 0.0 {
        true => ((graphs.len() as f64 * fraction).round() as usize).clamp(1, graphs.len() - 1),
        false => 0,
    };
    let train = order.split_off(n_held_out);
    (train, order)
}

/// The mean absolute error of the estimator's predictions over `graphs` (0 for none).
pub fn mean_absolute_error(estimator: &Estimator, graphs: &[&Graph]) -> Result<f64, LearnError> {
    let mut total = 0.0;
    for chunk in graphs.chunks(EVALUATION_BATCH) {
        let predictions = estimator.predict_refs(chunk)?;
        total += predictions
            .iter()
            .zip(chunk)
            .map(|(prediction, graph)| (prediction - graph.label()).abs())
            .sum::<f64>();
    }
    Ok(match graphs.len() {
        0 => 0.0,
        n => total / n as f64,
    })
}
