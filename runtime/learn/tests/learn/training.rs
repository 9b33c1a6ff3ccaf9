//! Training lowers the held-out error on a learnable synthetic task, and is reproducible.

use atamp_learn::{train, Estimator, LearnError, TrainOptions};

use crate::support::{total_mass_dataset, TestResult};

#[test]
fn training_lowers_the_held_out_error() -> TestResult {
    let dataset = total_mass_dataset(200, 1)?;
    let mut seen = Vec::new();
    let (_, report) = train(&dataset, &TrainOptions::default(), 7, |epoch| seen.push(*epoch))?;
    for epoch in &report.epochs {
        println!(
            "epoch {:2}: train MAE {:.4}, held-out MAE {:?}",
            epoch.epoch, epoch.train_mae, epoch.held_out_mae
        );
    }
    // The callback saw every report: the untrained model's, then one per epoch.
    assert_eq!(seen, report.epochs);
    assert_eq!(report.epochs.len(), 11);
    assert_eq!((report.n_train, report.n_held_out), (180, 20));
    let held_out = |index: usize| report.epochs[index].held_out_mae.ok_or("no held-out error");
    let (before, after) = (held_out(0)?, held_out(10)?);
    // Labels lie between 0 and 8 (a mean near 2.5). The untrained network, mapped to the
    // labels' mean and spread through the output floor, is off by 2.4 today; MAE under AdaGrad at
    // 0.05 is noisy from epoch to epoch (0.42 to 1.0 over the last four today), and libtorch's
    // CPU kernels differ from processor to processor, so the margins are wide: the trained model
    // must halve that and be within about one unit of mass.
    assert!(after < 0.5 * before && after < 1.25, "held-out MAE went from {before} to {after}");
    // Without standardised labels the same run learns too.
    let raw = TrainOptions { normalise_labels: false, ..TrainOptions::default() };
    let (_, report) = train(&dataset, &raw, 7, |_| {})?;
    let errors: Vec<f64> = report.epochs.iter().filter_map(|e| e.held_out_mae).collect();
    assert!(errors[10] < 0.25 * errors[0] && errors[10] < 1.0, "raw labels: {errors:?}");
    Ok(())
}

fn train_small(seed: u64) -> Result<Estimator, LearnError> {
    let options = TrainOptions { epochs: 2, ..TrainOptions::default() };
    Ok(train(&total_mass_dataset(40, 2)?, &options, seed, |_| {})?.0)
}

#[test]
fn the_same_seed_gives_the_same_bits() -> TestResult {
    let (first, second) = (train_small(3)?, train_small(3)?);
    let bits = |estimator: &Estimator| -> Result<Vec<(String, Vec<u32>)>, LearnError> {
        Ok(estimator
            .parameters()?
            .into_iter()
            .map(|parameter| (parameter.name, parameter.values.iter().map(|value| value.to_bits()).collect()))
            .collect())
    };
    assert_eq!(bits(&first)?, bits(&second)?);
    let graphs = total_mass_dataset(10, 4)?;
    let predictions = |estimator: &Estimator| -> Result<Vec<u64>, LearnError> {
        Ok(estimator.predict_batch(graphs.graphs())?.into_iter().map(f64::to_bits).collect())
    };
    assert_eq!(predictions(&first)?, predictions(&second)?);

    // The model files are byte for byte the same too.
    let directory = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let (first_path, second_path) =
        (directory.join("same-seed-1.safetensors"), directory.join("same-seed-2.safetensors"));
    first.save(&first_path)?;
    second.save(&second_path)?;
    assert!(std::fs::read(&first_path)? == std::fs::read(&second_path)?);

    // Another seed gives another model.
    assert_ne!(bits(&first)?, bits(&train_small(4)?)?);
    Ok(())
}

#[test]
fn trainings_on_several_threads_match_one_alone() -> TestResult {
    let alone = train_small(5)?.parameters()?;
    let together = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..3).map(|_| scope.spawn(|| train_small(5)?.parameters())).collect();
        handles
            .into_iter()
            .map(|handle| handle.join().map_err(|_| "a training thread panicked"))
            .collect::<Vec<_>>()
    });
    for parameters in together {
        assert!(parameters?? == alone);
    }
    Ok(())
}
