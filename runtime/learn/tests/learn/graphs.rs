//! Graphs from tensors, and graphs without edges in libtorch's batches. (The checks of graphs
//! built from rows are atamp-estimator's tests.)

use atamp_learn::tch::Tensor;
use atamp_learn::{Estimator, Graph, GraphFromTensors, ModelConfig};

use crate::support::{signature, TestResult};

#[test]
fn graphs_from_tensors_are_graphs_from_rows() -> TestResult {
    let nodes = Tensor::f_from_slice(&[1.0_f32, 2.0, 3.0, 4.0, 5.0, 6.0])?.f_view([2, 3])?;
    let edge_index = Tensor::f_from_slice(&[0_i64, 1, 1, 0])?.f_view([2, 2])?;
    let edges = Tensor::f_from_slice(&[0.5_f32, 0.25])?.f_view([2, 1])?;
    let graph = Graph::from_tensors(&nodes, &edge_index, &edges, 2.0)?;
    let expected =
        Graph::new(3, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 1, [vec![0, 1], vec![1, 0]], vec![0.5, 0.25], 2.0)?;
    assert_eq!(graph, expected);
    Ok(())
}

#[test]
fn graphs_without_edges_are_predicted() -> TestResult {
    let estimator = Estimator::new(ModelConfig::default(), signature(), 1)?;
    let lone = Graph::new(3, vec![0.5, 0.1, 0.2], 1, [vec![], vec![]], vec![], 0.5)?;
    let pair = Graph::new(3, vec![0.5, 0.1, 0.2, 0.3, 0.4, 0.5], 1, [vec![], vec![]], vec![], 0.8)?;
    let linked = Graph::new(3, vec![0.5, 0.1, 0.2, 0.3, 0.4, 0.5], 1, [vec![0], vec![1]], vec![0.3], 0.8)?;
    let alone = estimator.predict_batch(&[lone.clone(), pair.clone()])?;
    assert!(alone.iter().all(|value| value.is_finite()));
    // A graph without edges in a batch with edges predicts as it does on its own (up to the
    // rounding of matrix products of other sizes).
    let mixed = estimator.predict_batch(&[lone, linked, pair])?;
    assert!((alone[0] - mixed[0]).abs() < 1e-6 && (alone[1] - mixed[2]).abs() < 1e-6);
    Ok(())
}
