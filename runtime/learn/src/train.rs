//! Training: a seeded split, shuffled mini-batches, per-epoch errors on both halves.

use atamp_estimator::{
    Dataset, EpochReport, EstimatorError, Graph, LabelScale, Loss, TrainOptions, TrainReport, TrainingRecord,
};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use tch::Reduction;

use crate::error::LearnError;
use crate::model::Estimator;
use crate::optimiser::OptimiserState;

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
        return Err(EstimatorError::DatasetTooSmall { n_graphs: dataset.len() }.into());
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
            let outputs = estimator.floored(&estimator.forward(&batch)?)?;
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
