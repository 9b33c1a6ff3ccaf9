//! Graphs from tch tensors: the one conversion that needs libtorch, kept out of
//! `atamp-estimator`'s `Graph`.

use atamp_estimator::Graph;
use tch::{Kind, Tensor};

use crate::error::LearnError;

/// Builds a [`Graph`] from tensors; `use atamp_learn::GraphFromTensors` to call
/// `Graph::from_tensors`.
pub trait GraphFromTensors: Sized {
    /// A graph from tensors: nodes `[n, node_width]` (float), edge index `[2, e]` (integer) and
    /// edge features `[e, edge_width]` (float), copied out of libtorch.
    fn from_tensors(
        nodes: &Tensor,
        edge_index: &Tensor,
        edge_features: &Tensor,
        label: f64,
    ) -> Result<Self, LearnError>;
}

impl GraphFromTensors for Graph {
    fn from_tensors(
        nodes: &Tensor,
        edge_index: &Tensor,
        edge_features: &Tensor,
        label: f64,
    ) -> Result<Graph, LearnError> {
        let node_width = width_of("node features", nodes)?;
        let edge_width = width_of("edge features", edge_features)?;
        let index_shape = edge_index.size();
        if index_shape.len() != 2 || index_shape[0] != 2 || edge_index.is_floating_point() {
            return Err(tensor_shape_error("the edge index", "[2, e] integer", edge_index));
        }
        let index = edge_index.f_to_kind(Kind::Int64)?;
        let sources = Vec::<i64>::try_from(&index.f_get(0)?)?;
        let targets = Vec::<i64>::try_from(&index.f_get(1)?)?;
        let nodes = Vec::<f32>::try_from(&nodes.f_to_kind(Kind::Float)?.f_flatten(0, -1)?)?;
        let edge_features = Vec::<f32>::try_from(&edge_features.f_to_kind(Kind::Float)?.f_flatten(0, -1)?)?;
        Ok(Graph::new(node_width, nodes, edge_width, [sources, targets], edge_features, label)?)
    }
}

fn width_of(what: &'static str, tensor: &Tensor) -> Result<usize, LearnError> {
    match tensor.size().as_slice() {
        [_, width] if tensor.is_floating_point() => Ok(*width as usize),
        _ => Err(tensor_shape_error(what, "[rows, width] float", tensor)),
    }
}

fn tensor_shape_error(what: &'static str, expected: &'static str, tensor: &Tensor) -> LearnError {
    LearnError::TensorShape { what, expected, kind: format!("{:?}", tensor.kind()), shape: tensor.size() }
}
