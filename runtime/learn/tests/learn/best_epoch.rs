//! Training keeps the epoch of the lowest held-out error, records which, and measures the kept
//! parameters on the held-out graphs of the split `Split::of_training` draws.

use atamp_estimator::{constant_error, median, order_accuracy};
use atamp_learn::{mean_absolute_error, train, Estimator, Graph, OutputFloor, Split, TrainOptions};

use crate::support::{total_mass_dataset, TestResult};

/// The graphs of `indices`.
fn pick<'a>(graphs: &'a [Graph], indices: &[usize]) -> Vec<&'a Graph> {
    indices.iter().map(|&i| &graphs[i]).collect()
}

#[test]
fn the_kept_epoch_is_the_one_of_the_lowest_held_out_error() -> TestResult {
    let dataset = total_mass_dataset(120, 6)?;
    let options = TrainOptions { epochs: 6, ..TrainOptions::default() };
    let (estimator, report) = train(&dataset, &options, 9, |_| {})?;
    let errors: Vec<f64> = report.epochs.iter().filter_map(|e| e.held_out_mae).collect();
    let lowest = errors.iter().copied().fold(f64::INFINITY, f64::min);
    let first_lowest = errors.iter().position(|&e| e == lowest).ok_or("no lowest error")?;
    assert_eq!(report.best_epoch, first_lowest, "{errors:?}");
    let measures = report.held_out.ok_or("no held-out measures")?;
    assert_eq!(measures.mae, lowest);
    // The split training held out is the one `Split::of_training` draws (what `atamp-train
    // --export-graphs` writes for the peer): the kept parameters have the best epoch's error
    // on it, bit for bit.
    let split = Split::of_training(dataset.len(), options.held_out_fraction, 9);
    let held_out = pick(dataset.graphs(), &split.held_out);
    assert_eq!((split.train.len(), held_out.len()), (report.n_train, report.n_held_out));
    assert_eq!(mean_absolute_error(&estimator, &held_out)?, lowest);
    assert_eq!(estimator.training().map(|t| t.report.best_epoch), Some(report.best_epoch));

    // The order accuracy is over the held-out predictions, the baseline the median train label.
    let labels: Vec<f64> = held_out.iter().map(|g| g.label()).collect();
    let predictions = estimator.predict_batch(&held_out.iter().map(|g| (*g).clone()).collect::<Vec<_>>())?;
    assert_eq!(measures.order, order_accuracy(&predictions, &labels, 9));
    let accuracy = measures.order.ok_or("no order accuracy")?.accuracy;
    assert!(accuracy > 0.5 && accuracy <= 1.0, "{accuracy}");
    let train_labels: Vec<f64> = pick(dataset.graphs(), &split.train).iter().map(|g| g.label()).collect();
    assert_eq!(Some(measures.constant_label), median(&train_labels));
    assert_eq!(measures.constant_mae, constant_error(measures.constant_label, &labels));
    Ok(())
}

/// A learning rate of a thousand throws every weight far off in one AdaGrad step, so the
/// untrained network (epoch 0) is the best and its parameters are the ones returned.
#[test]
fn an_untrained_network_that_stays_best_is_returned() -> TestResult {
    let dataset = total_mass_dataset(60, 7)?;
    let options = TrainOptions { epochs: 3, learning_rate: 1e3, ..TrainOptions::default() };
    let (estimator, report) = train(&dataset, &options, 2, |_| {})?;
    let errors: Vec<f64> = report.epochs.iter().filter_map(|e| e.held_out_mae).collect();
    assert_eq!(report.best_epoch, 0, "{errors:?}");
    let untrained = Estimator::new(options.model, dataset.signature().clone(), 2)?;
    assert!(untrained.parameters()? == estimator.parameters()?);
    Ok(())
}

/// Without held-out graphs there is nothing to choose by: the last epoch is kept, unmeasured.
#[test]
fn without_held_out_graphs_the_last_epoch_is_kept() -> TestResult {
    let dataset = total_mass_dataset(30, 8)?;
    let options = TrainOptions { epochs: 2, held_out_fraction: 0.0, ..TrainOptions::default() };
    let (_, report) = train(&dataset, &options, 1, |_| {})?;
    assert_eq!((report.best_epoch, report.held_out), (2, None));
    Ok(())
}

/// The floor holds for the trained network: no graph, however far from the training ones, is
/// estimated below zero, where a linear output would go negative.
#[test]
fn trained_estimates_never_go_below_zero() -> TestResult {
    let dataset = total_mass_dataset(80, 9)?;
    let (estimator, _) = train(&dataset, &TrainOptions { epochs: 2, ..TrainOptions::default() }, 4, |_| {})?;
    assert_eq!(estimator.output_floor(), OutputFloor::default());
    // Negative masses, far outside the training range, drive the linear output negative.
    let light: Vec<Graph> = (1..6)
        .map(|n| {
            let nodes: Vec<f32> = (0..n).flat_map(|_| [-40.0_f32, 0.0, 0.0]).collect();
            Graph::new(3, nodes, 1, [vec![], vec![]], vec![], 0.0)
        })
        .collect::<Result<_, _>>()?;
    let estimates = estimator.predict_batch(&light)?;
    assert!(estimates.iter().all(|&e| e >= 0.0), "{estimates:?}");
    Ok(())
}
