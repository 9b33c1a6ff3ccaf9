//! The report's estimator table: atamp's row and the constant baseline's from a training record,
//! the peer's from its file, and a line on how to get what is missing.

use atamp_estimator::{HeldOutMeasures, OrderAccuracy, TrainOptions, TrainReport, TrainingRecord};
use atamp_experiment::estimator_report::{estimator_table, read_peer, PeerFigures, PEER_FILE};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

const HEADER: &str = "| estimator | held-out MAE | pairwise order accuracy |\n|---|---|---|\n";

fn record(held_out: Option<HeldOutMeasures>) -> TrainingRecord {
    TrainingRecord {
        options: TrainOptions::default(),
        report: TrainReport {
            seed: 0,
            n_train: 540,
            n_held_out: 60,
            epochs: Vec::new(),
            best_epoch: 7,
            held_out,
        },
    }
}

fn measured() -> TrainingRecord {
    record(Some(HeldOutMeasures {
        mae: 21.456,
        order: Some(OrderAccuracy { accuracy: 0.81234, pairs: 9_870 }),
        constant_label: 140.0,
        constant_mae: 55.5,
    }))
}

/// The peer's file as `bench/estimator/pyg_peer.py` writes it, with fields the report ignores.
const PEER_JSON: &str = r#"{
  "format_version": 1,
  "estimator": "PyTorch Geometric, same architecture and data",
  "held_out_mae": 22.0449,
  "order_accuracy": 0.7996,
  "order_pairs": 9870,
  "seed": 0,
  "n_train": 540,
  "n_held_out": 60,
  "best_epoch": 9,
  "epochs": [{"epoch": 0, "train_mae": 60.1, "held_out_mae": 58.2}],
  "torch_version": "2.13.0",
  "torch_geometric_version": "2.8.1",
  "command": "make estimator-peer"
}"#;

#[test]
fn the_table_has_atamp_the_peer_and_the_constant() -> Result {
    let dir = std::env::temp_dir().join(format!("atamp-estimator-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let path = dir.join(PEER_FILE);
    std::fs::write(&path, PEER_JSON)?;
    let peer = read_peer(&path)?.ok_or("no peer figures")?;
    assert_eq!((peer.held_out_mae, peer.order_accuracy, peer.best_epoch), (22.0449, Some(0.7996), 9));
    let table = estimator_table(Some(&measured()), Some(&peer));
    let expected_rows = "| atamp (tch) | 21.46 | 0.812 |\n\
         | PyTorch Geometric, same architecture and data | 22.04 | 0.800 |\n\
         | constant (median label) | 55.50 | 0.500 |\n";
    assert!(table.starts_with(&format!("{HEADER}{expected_rows}")), "{table}");
    assert!(table.contains("9870 pairs"), "{table}");
    assert!(table.contains("atamp kept epoch 7 of 10"), "{table}");
    assert!(table.contains("PyTorch 2.13.0, PyTorch Geometric 2.8.1) kept epoch 9"), "{table}");
    assert!(table.contains("`make estimator-peer`"), "{table}");
    std::fs::remove_dir_all(&dir)?;
    Ok(())
}

#[test]
fn a_missing_peer_file_says_how_to_make_it() -> Result {
    let missing = std::env::temp_dir().join("atamp-no-such-folder").join(PEER_FILE);
    assert_eq!(read_peer(&missing)?, None);
    let table = estimator_table(Some(&measured()), None);
    assert!(
        table.contains(
            "| PyTorch Geometric, same architecture and data | not measured: run `make estimator-peer` | — |\n"
        ),
        "{table}"
    );
    assert!(table.contains(&format!("written to `{PEER_FILE}`")), "{table}");
    Ok(())
}

#[test]
fn a_peer_of_another_split_and_a_record_without_measures_are_named() {
    let other = PeerFigures {
        held_out_mae: 1.0,
        order_accuracy: None,
        seed: 5,
        n_held_out: 60,
        best_epoch: 0,
        torch_version: "2.13.0".into(),
        torch_geometric_version: "2.8.1".into(),
        command: "make estimator-peer".into(),
    };
    let table = estimator_table(Some(&measured()), Some(&other));
    assert!(table.contains("| another split: run `make estimator-peer` again | — |"), "{table}");
    let unmeasured = estimator_table(Some(&record(None)), None);
    assert!(unmeasured.contains("| atamp (tch) | not recorded: train the model again | — |"), "{unmeasured}");
    assert!(unmeasured.contains("| constant (median label) | not recorded"), "{unmeasured}");
}

#[test]
fn a_damaged_peer_file_is_an_error() -> Result {
    let dir = std::env::temp_dir().join(format!("atamp-estimator-report-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let path = dir.join(PEER_FILE);
    std::fs::write(&path, "{\"held_out_mae\": \"many\"}")?;
    let error = read_peer(&path).err().ok_or("read a damaged file")?;
    assert!(error.contains(PEER_FILE), "{error}");
    std::fs::remove_dir_all(&dir)?;
    Ok(())
}
