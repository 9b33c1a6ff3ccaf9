//! The estimator's table in the report: atamp's network (from the model file's training
//! record), the PyTorch Geometric peer on the same data and split (from the file
//! `bench/estimator/pyg_peer.py` writes), and the constant baseline, by held-out MAE and
//! pairwise order accuracy.

use std::fmt::Write;
use std::path::Path;

use atamp_estimator::TrainingRecord;
use serde::Deserialize;

/// The peer's file in a pipeline's output folder.
pub const PEER_FILE: &str = "estimator-peer.json";

/// How to produce the peer's file, for the report where it is missing.
pub const PEER_COMMAND: &str = "make estimator-peer";

/// What `bench/estimator/pyg_peer.py` measured (the fields the report uses).
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct PeerFigures {
    /// The peer's held-out MAE at its best held-out epoch.
    pub held_out_mae: f64,
    /// Its pairwise order accuracy on the exported pairs; `None` where no pair counted.
    pub order_accuracy: Option<f64>,
    /// The seed of the split it trained on.
    pub seed: u64,
    /// The graphs it held out.
    pub n_held_out: usize,
    /// The epoch it kept.
    pub best_epoch: usize,
    /// The PyTorch it ran on.
    pub torch_version: String,
    /// The PyTorch Geometric it ran on.
    pub torch_geometric_version: String,
    /// The command that wrote the file.
    pub command: String,
}

/// Reads the peer's file at `path`: `None` where there is none, an error message where it does
/// not parse.
pub fn read_peer(path: &Path) -> Result<Option<PeerFigures>, String> {
    match std::fs::read_to_string(path) {
        Ok(text) => {
            serde_json::from_str(&text).map(Some).map_err(|error| format!("{}: {error}", path.display()))
        }
        Err(error) if error.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(error) => Err(format!("cannot read {}: {error}", path.display())),
    }
}

/// `| estimator | held-out MAE | pairwise order accuracy |`, one row each for atamp's network,
/// the peer and the constant baseline, and a line on where the figures come from. A peer file
/// of another split (seed or held-out count) is not shown as comparable.
pub fn estimator_table(training: Option<&TrainingRecord>, peer: Option<&PeerFigures>) -> String {
    let measures = training.and_then(|t| t.report.held_out.map(|m| (t, m)));
    let mut text = String::from("| estimator | held-out MAE | pairwise order accuracy |\n|---|---|---|\n");
    let order = |accuracy: Option<f64>| accuracy.map_or("—".to_string(), |a| format!("{a:.3}"));
    match measures {
        Some((_, m)) => {
            let _ = writeln!(text, "| atamp (tch) | {:.2} | {} |", m.mae, order(m.order.map(|o| o.accuracy)));
        }
        None => text.push_str("| atamp (tch) | not recorded: train the model again | — |\n"),
    }
    let same_split = |p: &PeerFigures| {
        measures.is_none_or(|(t, _)| t.report.seed == p.seed && t.report.n_held_out == p.n_held_out)
    };
    match peer {
        Some(p) if same_split(p) => {
            let _ = writeln!(
                text,
                "| PyTorch Geometric, same architecture and data | {:.2} | {} |",
                p.held_out_mae,
                order(p.order_accuracy)
            );
        }
        Some(_) => {
            let _ = writeln!(
                text,
                "| PyTorch Geometric, same architecture and data | another split: run `{PEER_COMMAND}` again | — |"
            );
        }
        None => {
            let _ = writeln!(
                text,
                "| PyTorch Geometric, same architecture and data | not measured: run `{PEER_COMMAND}` | — |"
            );
        }
    }
    match measures {
        Some((_, m)) => {
            let _ = writeln!(text, "| constant (median label) | {:.2} | 0.500 |", m.constant_mae);
        }
        None => text.push_str("| constant (median label) | not recorded: train the model again | 0.500 |\n"),
    }
    let _ =
        write!(text, "\n{}", provenance(measures.map(|(t, m)| (t, m.order.map_or(0, |o| o.pairs))), peer));
    text
}

/// Where the rows come from: the split, the pairs, the kept epochs, the peer's versions and
/// command.
fn provenance(training: Option<(&TrainingRecord, usize)>, peer: Option<&PeerFigures>) -> String {
    let mut text = String::new();
    if let Some((t, pairs)) = training {
        let _ = write!(
            text,
            "Over the {} held-out states of the training split (seed {}); order accuracy over {} pairs of them \
             with unequal labels, a tie counting half; atamp kept epoch {} of {}. ",
            t.report.n_held_out,
            t.report.seed,
            pairs,
            t.report.best_epoch,
            t.options.epochs
        );
    }
    match peer {
        Some(p) => {
            let _ = writeln!(
                text,
                "The peer (PyTorch {}, PyTorch Geometric {}) kept epoch {}; it was measured by `{}`.",
                p.torch_version, p.torch_geometric_version, p.best_epoch, p.command
            );
        }
        None => {
            let _ = writeln!(
                text,
                "The peer's figures are written to `{PEER_FILE}` beside the model by `{PEER_COMMAND}`."
            );
        }
    }
    text
}
