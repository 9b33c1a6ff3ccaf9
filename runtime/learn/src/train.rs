//! Training: a seeded split, shuffled mini-batches, per-epoch errors on both halves, the best
//! held-out epoch kept, and its held-out measures beside the constant baseline's.

use atamp_estimator::{
    constant_error, median, order_accuracy, training_stream, Dataset, EpochReport, EstimatorError, Graph,
    HeldOutMeasures, LabelScale, Loss, NamedParameter, Split, TrainOptions, TrainReport, TrainingRecord,
};
use rand::seq::SliceRandom;
use tch::Reduction;

use crate::error::LearnError;
use crate::model::Estimator;
use crate::optimiser::OptimiserState;

/// Graphs per forward pass when only measuring errors.
const EVALUATION_BATCH: usize = 256;

/// Trains an estimator on `dataset`, calling `progress` after the untrained model's evaluation
/// and after every epoch, and returns it with the parameters of the epoch of the lowest
/// held-out error (the earliest of equals, epoch 0 included; the last without held-out graphs).
/// The same dataset, options and seed give the same parameters, bit for bit, whatever else the
/// process does at the same time.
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
    // The parameters draw from stream 0 of the seed; the split and the shuffles from stream 1
    // (`Split::of_training` draws the same split, for the PyTorch Geometric peer's export).
    let mut rng = training_stream(seed);
    let split = Split::draw(dataset.len(), options.held_out_fraction, &mut rng);
    let pick =
        |indices: &[usize]| indices.iter().filter_map(|&i| dataset.graphs().get(i)).collect::<Vec<_>>();
    let (mut train_graphs, held_out_graphs) = (pick(&split.train), pick(&split.held_out));

    let mut epochs = Vec::with_capacity(options.epochs + 1);
    let mut best: Option<(usize, f64, Vec<NamedParameter>)> = None;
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
        epochs.push(epoch_report);
        // Without held-out graphs every epoch is "best", so the last is kept.
        let error = epoch_report.held_out_mae.unwrap_or(f64::NEG_INFINITY);
        if best.as_ref().is_none_or(|(_, lowest, _)| error < *lowest || error == f64::NEG_INFINITY) {
            best = Some((epoch, error, estimator.parameters()?));
        }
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
    let best_epoch = match best {
        Some((epoch, _, parameters)) => {
            estimator.set_parameters(&parameters)?;
            epoch
        }
        None => options.epochs,
    };
    let report = TrainReport {
        seed,
        n_train: train_graphs.len(),
        n_held_out: held_out_graphs.len(),
        epochs,
        best_epoch,
        held_out: held_out_measures(&estimator, &train_graphs, &held_out_graphs, seed)?,
    };
    estimator.set_training_record(TrainingRecord { options: *options, report: report.clone() });
    Ok((estimator, report))
}

/// The kept parameters' error and order accuracy on the held-out graphs, and the constant
/// baseline's error; `None` without held-out graphs.
fn held_out_measures(
    estimator: &Estimator,
    train_graphs: &[&Graph],
    held_out_graphs: &[&Graph],
    seed: u64,
) -> Result<Option<HeldOutMeasures>, LearnError> {
    let train_labels: Vec<f64> = train_graphs.iter().map(|graph| graph.label()).collect();
    let Some(constant_label) = median(&train_labels).filter(|_| !held_out_graphs.is_empty()) else {
        return Ok(None);
    };
    let labels: Vec<f64> = held_out_graphs.iter().map(|graph| graph.label()).collect();
    let predictions = predictions(estimator, held_out_graphs)?;
    Ok(Some(HeldOutMeasures {
        // Measured as the epochs' errors are, so that it is the best epoch's error bit for bit.
        mae: mean_absolute_error(estimator, held_out_graphs)?,
        order: order_accuracy(&predictions, &labels, seed),
        constant_label,
        constant_mae: constant_error(constant_label, &labels),
    }))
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

/// The estimator's predictions of `graphs`, in batches of [`EVALUATION_BATCH`].
fn predictions(estimator: &Estimator, graphs: &[&Graph]) -> Result<Vec<f64>, LearnError> {
    let mut all = Vec::with_capacity(graphs.len());
    for chunk in graphs.chunks(EVALUATION_BATCH) {
        all.extend(estimator.predict_refs(chunk)?);
    }
    Ok(all)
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
