//! Graphs are checked when built: shapes, edge ends, widths against the signature.

use atamp_estimator::{Dataset, EstimatorError, Graph};

use crate::support::{signature, TestResult};

#[test]
fn malformed_graphs_are_rejected() {
    let error = Graph::new(3, vec![], 1, [vec![], vec![]], vec![], 0.0);
    assert!(matches!(error, Err(EstimatorError::EmptyGraph)));
    let error = Graph::new(3, vec![0.0; 5], 1, [vec![], vec![]], vec![], 0.0);
    assert!(matches!(error, Err(EstimatorError::FeatureShape { len: 5, width: 3, .. })));
    let error = Graph::new(3, vec![0.0; 6], 1, [vec![0], vec![2]], vec![1.0], 0.0);
    assert!(matches!(error, Err(EstimatorError::EdgeOutOfRange { edge: 0, node: 2, n_nodes: 2 })));
    let error = Graph::new(3, vec![0.0; 6], 1, [vec![0, 1], vec![1]], vec![1.0], 0.0);
    assert!(matches!(error, Err(EstimatorError::EdgeIndexShape { sources: 2, targets: 1 })));
    let error = Graph::new(3, vec![0.0; 6], 2, [vec![0], vec![1]], vec![1.0], 0.0);
    assert!(matches!(error, Err(EstimatorError::FeatureShape { rows: 1, width: 2, .. })));
}

#[test]
fn a_dataset_checks_widths_and_labels() -> TestResult {
    let wide = Graph::new(4, vec![0.0; 8], 1, [vec![0], vec![1]], vec![1.0], 1.0)?;
    let error = Dataset::new(signature(), vec![wide]);
    assert!(matches!(
        error,
        Err(EstimatorError::GraphWidth { graph: 0, node_width: 4, expected_node_width: 3, .. })
    ));
    let unlabelled = Graph::new(3, vec![0.0; 6], 1, [vec![0], vec![1]], vec![1.0], f64::NAN)?;
    let error = Dataset::new(signature(), vec![unlabelled]);
    assert!(matches!(error, Err(EstimatorError::NonFiniteLabel { graph: 0, .. })));
    Ok(())
}
