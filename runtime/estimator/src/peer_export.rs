//! What `atamp-train --export-graphs` writes for the PyTorch Geometric peer
//! (`bench/estimator/pyg_peer.py`): the featurised graphs, the training options, the split that
//! training draws and the order pairs it measures, so that the peer trains and measures on
//! exactly the same data.

use serde::Serialize;

use crate::architecture::OutputFloor;
use crate::graph::{Dataset, Graph};
use crate::held_out::{order_pairs, Split, ORDER_PAIRS};
use crate::record::TrainOptions;

/// The version of the export's JSON shape, which the peer script checks.
pub const PEER_EXPORT_VERSION: u32 = 1;

/// A dataset and a training run's settings, as the peer reads them (JSON).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PeerExport {
    /// [`PEER_EXPORT_VERSION`].
    pub format_version: u32,
    /// The training options (architecture, optimiser, learning rate, batch size, epochs, loss,
    /// held-out share, standardised labels).
    pub options: TrainOptions,
    /// The seed of the split and the order pairs.
    pub seed: u64,
    /// The floor under the labels.
    pub output_floor: OutputFloor,
    /// The leaky ReLU's negative slope.
    pub leaky_relu_slope: f64,
    /// The width of a node row.
    pub node_width: usize,
    /// The width of an edge row.
    pub edge_width: usize,
    /// Every graph, by its index in the dataset.
    pub graphs: Vec<ExportedGraph>,
    /// The split training draws, by graph index.
    pub split: Split,
    /// The [`ORDER_PAIRS`] pairs of held-out graphs the order accuracy is over, by graph index
    /// (pairs of equal labels are in the list and left out when counting).
    pub pairs: Vec<[usize; 2]>,
}

/// One graph: node rows, edge index, edge rows and label.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExportedGraph {
    /// Node rows, `node_width` wide.
    pub nodes: Vec<Vec<f32>>,
    /// The edges' sources, then their targets.
    pub edge_index: [Vec<i64>; 2],
    /// Edge rows, `edge_width` wide.
    pub edge_features: Vec<Vec<f32>>,
    /// The label.
    pub label: f64,
}

impl PeerExport {
    /// The export of `dataset` for a training run of `options` and `seed`.
    pub fn new(dataset: &Dataset, options: &TrainOptions, seed: u64) -> PeerExport {
        let split = Split::of_training(dataset.len(), options.held_out_fraction, seed);
        let pairs = order_pairs(split.held_out.len(), ORDER_PAIRS, seed)
            .into_iter()
            .filter_map(|[a, b]| Some([*split.held_out.get(a)?, *split.held_out.get(b)?]))
            .collect();
        let signature = dataset.signature();
        PeerExport {
            format_version: PEER_EXPORT_VERSION,
            options: *options,
            seed,
            output_floor: OutputFloor::default(),
            leaky_relu_slope: crate::architecture::LEAKY_RELU_SLOPE,
            node_width: signature.node_width(),
            edge_width: signature.edge_width(),
            graphs: dataset.graphs().iter().map(exported).collect(),
            split,
            pairs,
        }
    }

    /// Writes the export to `path` as JSON, whole: under a temporary name, then renamed.
    pub fn write(&self, path: &std::path::Path) -> Result<(), crate::EstimatorError> {
        let io = |source| crate::EstimatorError::Io { action: "write", path: path.to_path_buf(), source };
        let text = serde_json::to_string(self).map_err(|error| io(std::io::Error::other(error)))?;
        let temporary = path.with_extension("partial");
        std::fs::write(&temporary, text).and_then(|_| std::fs::rename(&temporary, path)).map_err(io)
    }
}

fn exported(graph: &Graph) -> ExportedGraph {
    let rows = |values: &[f32], width: usize| values.chunks(width.max(1)).map(<[f32]>::to_vec).collect();
    ExportedGraph {
        nodes: rows(graph.nodes(), graph.node_width()),
        edge_index: [graph.sources().to_vec(), graph.targets().to_vec()],
        edge_features: match graph.edge_width() {
            0 => vec![Vec::new(); graph.n_edges()],
            width => rows(graph.edge_features(), width),
        },
        label: graph.label(),
    }
}
