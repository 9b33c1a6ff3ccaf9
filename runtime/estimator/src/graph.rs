//! Graphs and datasets: flat feature rows, an edge index and a label, checked once when built.

use crate::error::EstimatorError;
use crate::signature::FeatureSignature;

/// One labelled graph: `n × node_width` node features, an edge index and `e × edge_width` edge
/// features, all row-major.
///
/// The edge index follows PyTorch Geometric's layout: `sources[k] → targets[k]` is edge `k`, a
/// message from its source to its target. A graph always has at least one node and every edge
/// names nodes it has; [`Graph::new`] checks both.
#[derive(Clone, Debug, PartialEq)]
pub struct Graph {
    n_nodes: usize,
    node_width: usize,
    nodes: Vec<f32>,
    edge_width: usize,
    sources: Vec<i64>,
    targets: Vec<i64>,
    edge_features: Vec<f32>,
    label: f64,
}

impl Graph {
    /// A graph from row-major node features, the two rows of the edge index (sources, then
    /// targets), row-major edge features and a label (any value for graphs only predicted on).
    pub fn new(
        node_width: usize,
        nodes: Vec<f32>,
        edge_width: usize,
        edge_index: [Vec<i64>; 2],
        edge_features: Vec<f32>,
        label: f64,
    ) -> Result<Graph, EstimatorError> {
        let n_nodes = rows_of("node features", nodes.len(), node_width, None)?;
        if n_nodes == 0 {
            return Err(EstimatorError::EmptyGraph);
        }
        let [sources, targets] = edge_index;
        if sources.len() != targets.len() {
            return Err(EstimatorError::EdgeIndexShape { sources: sources.len(), targets: targets.len() });
        }
        rows_of("edge features", edge_features.len(), edge_width, Some(sources.len()))?;
        for (edge, &node) in sources.iter().chain(&targets).enumerate() {
            if node < 0 || node as u64 >= n_nodes as u64 {
                return Err(EstimatorError::EdgeOutOfRange { edge: edge % sources.len(), node, n_nodes });
            }
        }
        Ok(Graph { n_nodes, node_width, nodes, edge_width, sources, targets, edge_features, label })
    }

    /// The number of nodes (at least one).
    pub fn n_nodes(&self) -> usize {
        self.n_nodes
    }

    /// The number of edges.
    pub fn n_edges(&self) -> usize {
        self.sources.len()
    }

    /// The width of a node row.
    pub fn node_width(&self) -> usize {
        self.node_width
    }

    /// The width of an edge row.
    pub fn edge_width(&self) -> usize {
        self.edge_width
    }

    /// The node features, row-major.
    pub fn nodes(&self) -> &[f32] {
        &self.nodes
    }

    /// The edges' sources (row 0 of the edge index).
    pub fn sources(&self) -> &[i64] {
        &self.sources
    }

    /// The edges' targets (row 1 of the edge index).
    pub fn targets(&self) -> &[i64] {
        &self.targets
    }

    /// The edge features, row-major.
    pub fn edge_features(&self) -> &[f32] {
        &self.edge_features
    }

    /// The label the estimator learns to predict.
    pub fn label(&self) -> f64 {
        self.label
    }

    /// Checks that the graph's widths are the signature's; `position` names it in the error
    /// (its place in a dataset or batch).
    pub fn check_widths(&self, position: usize, signature: &FeatureSignature) -> Result<(), EstimatorError> {
        if self.node_width != signature.node_width() || self.edge_width != signature.edge_width() {
            return Err(EstimatorError::GraphWidth {
                graph: position,
                node_width: self.node_width,
                edge_width: self.edge_width,
                expected_node_width: signature.node_width(),
                expected_edge_width: signature.edge_width(),
            });
        }
        Ok(())
    }
}

/// Labelled graphs that all follow one featurisation signature.
#[derive(Clone, Debug, PartialEq)]
pub struct Dataset {
    signature: FeatureSignature,
    graphs: Vec<Graph>,
}

impl Dataset {
    /// A dataset, checking that every graph has the signature's widths and a finite label.
    pub fn new(signature: FeatureSignature, graphs: Vec<Graph>) -> Result<Dataset, EstimatorError> {
        for (position, graph) in graphs.iter().enumerate() {
            graph.check_widths(position, &signature)?;
            if !graph.label.is_finite() {
                return Err(EstimatorError::NonFiniteLabel { graph: position, label: graph.label });
            }
        }
        Ok(Dataset { signature, graphs })
    }

    /// The signature every graph follows.
    pub fn signature(&self) -> &FeatureSignature {
        &self.signature
    }

    /// The graphs, in the order given.
    pub fn graphs(&self) -> &[Graph] {
        &self.graphs
    }

    /// The number of graphs.
    pub fn len(&self) -> usize {
        self.graphs.len()
    }

    /// Whether there are no graphs.
    pub fn is_empty(&self) -> bool {
        self.graphs.is_empty()
    }
}

/// The number of rows of a flat buffer of `len` values and the given width; `rows` is the count
/// required, where it is known (edges), and a zero width holds any number of empty rows.
fn rows_of(
    what: &'static str,
    len: usize,
    width: usize,
    rows: Option<usize>,
) -> Result<usize, EstimatorError> {
    let error = |rows| EstimatorError::FeatureShape { what, len, rows, width };
    match (width, rows) {
        (0, Some(rows)) if len == 0 => Ok(rows),
        (0, _) => Err(error(rows.unwrap_or(0))),
        (_, Some(rows)) if len != rows * width => Err(error(rows)),
        (_, _) if len % width != 0 => Err(error(len / width)),
        (_, _) => Ok(len / width),
    }
}
