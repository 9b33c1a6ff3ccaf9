//! Batching: many graphs as one disjoint union, the layout one forward pass reads.

use atamp_estimator::Graph;
use tch::Tensor;

use crate::error::LearnError;

/// Graphs stacked into one: node rows concatenated, edge indices shifted by each graph's first
/// node, and a batch vector saying which graph each node belongs to (PyTorch Geometric's
/// `Batch.from_data_list`).
pub(crate) struct Batch {
    /// Node features, `[total nodes, node width]`.
    pub nodes: Tensor,
    /// The edge index, `[2, total edges]`, row 0 the sources.
    pub edge_index: Tensor,
    /// Edge features, `[total edges, edge width]`.
    pub edge_features: Tensor,
    /// For each node, its graph's position in the batch, `[total nodes]`.
    pub node_graph: Tensor,
    /// The number of graphs.
    pub n_graphs: usize,
    /// The labels, `[graphs]`, as `f32`.
    pub labels: Tensor,
}

impl Batch {
    /// Stacks graphs that share one node width and one edge width (the caller checks that).
    pub fn new(graphs: &[&Graph], node_width: usize, edge_width: usize) -> Result<Batch, LearnError> {
        let n_nodes: usize = graphs.iter().map(|graph| graph.n_nodes()).sum();
        let n_edges: usize = graphs.iter().map(|graph| graph.n_edges()).sum();
        let mut nodes = Vec::with_capacity(n_nodes * node_width);
        let mut edge_features = Vec::with_capacity(n_edges * edge_width);
        let mut edge_index = vec![0_i64; 2 * n_edges];
        let mut node_graph = Vec::with_capacity(n_nodes);
        let mut labels = Vec::with_capacity(graphs.len());
        let (mut first_node, mut first_edge) = (0_i64, 0_usize);
        for (position, graph) in graphs.iter().enumerate() {
            nodes.extend_from_slice(graph.nodes());
            edge_features.extend_from_slice(graph.edge_features());
            for (edge, (&source, &target)) in graph.sources().iter().zip(graph.targets()).enumerate() {
                edge_index[first_edge + edge] = first_node + source;
                edge_index[n_edges + first_edge + edge] = first_node + target;
            }
            node_graph.extend(std::iter::repeat_n(position as i64, graph.n_nodes()));
            labels.push(graph.label() as f32);
            first_node += graph.n_nodes() as i64;
            first_edge += graph.n_edges();
        }
        Ok(Batch {
            nodes: Tensor::f_from_slice(&nodes)?.f_view([n_nodes as i64, node_width as i64])?,
            edge_index: Tensor::f_from_slice(&edge_index)?.f_view([2, n_edges as i64])?,
            edge_features: Tensor::f_from_slice(&edge_features)?
                .f_view([n_edges as i64, edge_width as i64])?,
            node_graph: Tensor::f_from_slice(&node_graph)?,
            n_graphs: graphs.len(),
            labels: Tensor::f_from_slice(&labels)?,
        })
    }
}
