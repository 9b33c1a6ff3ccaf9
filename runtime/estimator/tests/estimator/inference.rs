//! The plain-Rust forward pass: loaded from a file as built from its parts, one graph or many,
//! and graphs of the wrong widths refused by position. (That it computes what libtorch computes
//! is `atamp-learn`'s test: only it has libtorch.)

use atamp_estimator::{CompiledEstimator, ConvConfig, EstimatorError, ModelConfig, ModelFormatProblem};

use crate::support::{committed_model, graph, header, model_file, parameters, signature, TestResult};

#[test]
fn a_loaded_file_predicts_as_its_parts() -> TestResult {
    let mut header = header();
    header.labels.offset = 3.0;
    header.labels.scale = 2.0;
    let parameters = parameters(&header.model, &header.signature);
    let path = model_file("compiled.safetensors", &header, &parameters)?;
    let loaded = CompiledEstimator::load(&path, &signature())?;
    let built = CompiledEstimator::from_parameters(header.clone(), &parameters)?;
    assert_eq!(loaded.header(), &header);
    assert_eq!(
        (loaded.signature(), loaded.label_scale(), loaded.origin()),
        (&signature(), header.labels, &header.origin)
    );
    let graphs = [graph(2, 0.0)?, graph(5, 1.0)?, graph(1, 2.0)?, graph(9, 3.0)?];
    let one_by_one = graphs.iter().map(|g| loaded.predict(g)).collect::<Result<Vec<f64>, _>>()?;
    assert!(one_by_one.iter().all(|value| value.is_finite()));
    assert_eq!(loaded.predict_batch(&graphs)?, one_by_one);
    assert_eq!(built.predict_batch(&graphs)?, one_by_one);
    // Different graphs, different estimates: the parameters reach the output.
    assert!(one_by_one.windows(2).all(|pair| pair[0] != pair[1]), "{one_by_one:?}");
    Ok(())
}

#[test]
fn every_layer_option_compiles() -> TestResult {
    for (concat, beta, root_weight) in
        [(true, false, true), (false, false, true), (true, true, true), (false, true, false)]
    {
        let config = ModelConfig {
            layers: 2,
            conv: ConvConfig { out_channels: 5, heads: 3, concat, beta, root_weight },
        };
        let header = atamp_estimator::ModelHeader { model: config, ..header() };
        let compiled = CompiledEstimator::from_parameters(header, &parameters(&config, &signature()))?;
        assert!(compiled.predict(&graph(4, 0.5)?)?.is_finite(), "{config:?}");
    }
    Ok(())
}

#[test]
fn graphs_of_other_widths_are_refused_by_position() -> TestResult {
    let header = header();
    let compiled =
        CompiledEstimator::from_parameters(header.clone(), &parameters(&header.model, &header.signature))?;
    let wide = atamp_estimator::Graph::new(4, vec![0.0; 8], 1, [vec![0], vec![1]], vec![1.0], 0.0)?;
    let error = compiled.predict_batch(&[graph(3, 0.0)?, wide]).err().ok_or("predicted a wider graph")?;
    assert!(matches!(
        error,
        EstimatorError::GraphWidth { graph: 1, node_width: 4, expected_node_width: 3, .. }
    ));
    Ok(())
}

#[test]
fn parameters_that_do_not_fit_are_refused() -> TestResult {
    let header = header();
    let mut parameters = parameters(&header.model, &header.signature);
    parameters.pop();
    let error = CompiledEstimator::from_parameters(header, &parameters).err().ok_or("compiled too few")?;
    assert!(matches!(error, EstimatorError::Parameters(ModelFormatProblem::MissingParameter { .. })));
    Ok(())
}

/// The NAMO model loads without libtorch for the signature it records, and estimates.
#[test]
fn the_committed_model_estimates() -> TestResult {
    let committed = committed_model();
    let recorded = atamp_estimator::read_header(&committed)?.signature;
    let compiled = CompiledEstimator::load(&committed, &recorded)?;
    assert_eq!(compiled.origin().domain.as_deref(), Some("namo"));
    let (node_width, edge_width) = (recorded.node_width(), recorded.edge_width());
    let nodes = (0..3 * node_width).map(|i| (i as f32 * 0.3).cos()).collect();
    let edges = vec![0.25; 2 * edge_width];
    let graph =
        atamp_estimator::Graph::new(node_width, nodes, edge_width, [vec![0, 1], vec![1, 2]], edges, 0.0)?;
    assert!(compiled.predict(&graph)?.is_finite());
    Ok(())
}
