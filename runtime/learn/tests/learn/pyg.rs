//! Our TransformerConv and estimator against PyTorch Geometric's, on the committed fixture that
//! `fixtures/make_transformer_conv_fixture.py` writes: same parameters, same inputs, same outputs.

use std::collections::BTreeMap;

use atamp_learn::tch::{self, nn, Device, Tensor};
use atamp_learn::{
    ConvConfig, Estimator, Feature, FeatureSignature, Graph, ModelConfig, NamedParameter, TransformerConv,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::Value;

use crate::support::TestResult;

/// The largest difference allowed, relative to the size of the expected value (at least 1).
const TOLERANCE: f64 = 1e-5;

fn fixture() -> Result<Value, Box<dyn std::error::Error>> {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/transformer_conv.json"))?;
    Ok(serde_json::from_str(&text)?)
}

fn floats(value: &Value) -> Result<Vec<f32>, String> {
    let values = value.as_array().ok_or("expected an array")?;
    values
        .iter()
        .map(|value| value.as_f64().map(|value| value as f32).ok_or_else(|| "expected a number".into()))
        .collect()
}

fn integers(value: &Value) -> Result<Vec<i64>, String> {
    let values = value.as_array().ok_or("expected an array")?;
    values.iter().map(|value| value.as_i64().ok_or_else(|| "expected an integer".into())).collect()
}

/// A fixture tensor: `{"shape": [...], "values": [...]}`.
fn shaped(value: &Value) -> Result<(Vec<i64>, Vec<f32>), String> {
    Ok((integers(&value["shape"])?, floats(&value["values"])?))
}

fn tensor(value: &Value) -> Result<Tensor, Box<dyn std::error::Error>> {
    let (shape, values) = shaped(value)?;
    Ok(Tensor::f_from_slice(&values)?.f_view(shape.as_slice())?)
}

fn parameters(value: &Value) -> Result<Vec<NamedParameter>, String> {
    let map = value.as_object().ok_or("expected an object of parameters")?;
    map.iter()
        .map(|(name, value)| {
            let (shape, values) = shaped(value)?;
            Ok(NamedParameter { name: name.clone(), shape, values })
        })
        .collect()
}

fn conv_config(value: &Value) -> Result<ConvConfig, Box<dyn std::error::Error>> {
    Ok(serde_json::from_value(value.clone())?)
}

/// The largest difference between `found` and `expected`, relative to `max(1, |expected|)`.
fn max_error(found: &[f32], expected: &[f32]) -> f64 {
    assert_eq!(found.len(), expected.len());
    found
        .iter()
        .zip(expected)
        .map(|(&found, &expected)| {
            (f64::from(found) - f64::from(expected)).abs() / f64::from(expected).abs().max(1.0)
        })
        .fold(0.0, f64::max)
}

#[test]
fn transformer_conv_matches_pyg() -> TestResult {
    let fixture = fixture()?;
    let cases = fixture["layers"].as_array().ok_or("no layer cases")?;
    assert_eq!(cases.len(), 4);
    for case in cases {
        let name = case["name"].as_str().ok_or("a case without a name")?;
        let var_store = nn::VarStore::new(Device::Cpu);
        let in_width = case["in_channels"].as_u64().ok_or("no in_channels")? as usize;
        let edge_width = case["edge_dim"].as_u64().ok_or("no edge_dim")? as usize;
        let layer = TransformerConv::new(
            &var_store.root(),
            in_width,
            edge_width,
            conv_config(&case["config"])?,
            &mut ChaCha8Rng::seed_from_u64(0),
        )?;

        // Every parameter PyTorch Geometric has, we have, by the same name and shape.
        let expected = parameters(&case["parameters"])?;
        let mut variables: BTreeMap<String, Tensor> = var_store.variables().into_iter().collect();
        let names: Vec<&String> = variables.keys().collect();
        let expected_names: Vec<&String> = expected.iter().map(|parameter| &parameter.name).collect();
        assert_eq!(names, expected_names, "case {name}");
        for parameter in &expected {
            let variable = variables.get_mut(&parameter.name).ok_or("a missing variable")?;
            assert_eq!(variable.size(), parameter.shape, "case {name}, {}", parameter.name);
            let values = Tensor::f_from_slice(&parameter.values)?.f_view(parameter.shape.as_slice())?;
            tch::no_grad(|| variable.f_copy_(&values))?;
        }

        let edge_index = Tensor::f_from_slice(&integers(&case["edge_index"])?)?.f_view([2, -1])?;
        let (x, edge_attr) = (tensor(&case["x"])?, tensor(&case["edge_attr"])?);
        let out = tch::no_grad(|| layer.forward(&x, &edge_index, &edge_attr))?;
        let (shape, expected_out) = shaped(&case["out"])?;
        assert_eq!(out.size(), shape, "case {name}");
        let error = max_error(&Vec::<f32>::try_from(&out.f_flatten(0, -1)?)?, &expected_out);
        println!("TransformerConv case {name}: max relative error {error:e}");
        assert!(error < TOLERANCE, "case {name}: error {error}");
    }
    Ok(())
}

#[test]
fn estimator_matches_pyg() -> TestResult {
    let fixture = fixture()?;
    let case = &fixture["model"];
    let config = ModelConfig {
        layers: case["layers"].as_u64().ok_or("no layers")? as usize,
        conv: conv_config(&case["config"])?,
    };
    let signature = FeatureSignature::new(vec![Feature::new("x", 7)], vec![Feature::new("e", 2)]);
    let mut estimator = Estimator::new(config, signature, 0)?;
    estimator.set_parameters(&parameters(&case["parameters"])?)?;

    let graphs = case["graphs"]
        .as_array()
        .ok_or("no graphs")?
        .iter()
        .map(|graph| {
            let (x_shape, x) = shaped(&graph["x"])?;
            let (_, edge_attr) = shaped(&graph["edge_attr"])?;
            let edge_index = integers(&graph["edge_index"])?;
            let (sources, targets) = edge_index.split_at(edge_index.len() / 2);
            Ok(Graph::new(x_shape[1] as usize, x, 2, [sources.to_vec(), targets.to_vec()], edge_attr, 0.0)?)
        })
        .collect::<Result<Vec<Graph>, Box<dyn std::error::Error>>>()?;

    let to_f32 = |values: Vec<f64>| values.into_iter().map(|value| value as f32).collect::<Vec<f32>>();
    let batched = to_f32(estimator.predict_batch(&graphs)?);
    let single =
        to_f32(graphs.iter().map(|graph| estimator.predict(graph)).collect::<Result<Vec<f64>, _>>()?);
    let compiled = estimator.compile()?;
    let plain = to_f32(graphs.iter().map(|graph| compiled.predict(graph)).collect::<Result<Vec<f64>, _>>()?);
    // The fixture holds the network's linear output `z`; both passes floor it in double
    // precision, under the identity label scale of an untrained estimator.
    let floored = |values: Vec<f32>| -> Vec<f32> {
        let (floor, labels) = (estimator.output_floor(), estimator.label_scale());
        values.into_iter().map(|z| floor.label(labels, f64::from(z)) as f32).collect()
    };
    let batched_error = max_error(&batched, &floored(floats(&case["batched"])?));
    let single_error = max_error(&single, &floored(floats(&case["single"])?));
    let plain_error = max_error(&plain, &floored(floats(&case["single"])?));
    println!(
        "estimator: max relative error {batched_error:e} batched, {single_error:e} one by one, {plain_error:e} in plain Rust"
    );
    assert!(batched_error < TOLERANCE && single_error < TOLERANCE && plain_error < TOLERANCE);
    Ok(())
}

/// The plain-Rust forward pass computes what libtorch's does, for every option of the layers.
#[test]
fn compiled_estimators_predict_as_libtorch() -> TestResult {
    let dataset = crate::support::total_mass_dataset(24, 5)?;
    for (concat, beta, root_weight) in
        [(true, false, true), (false, false, true), (true, true, true), (true, false, false)]
    {
        let config = ModelConfig {
            layers: 2,
            conv: ConvConfig { out_channels: 5, heads: 3, concat, beta, root_weight },
        };
        let estimator = Estimator::new(config, dataset.signature().clone(), 11)?;
        let compiled = estimator.compile()?;
        let expected = estimator.predict_batch(dataset.graphs())?;
        for (graph, expected) in dataset.graphs().iter().zip(expected) {
            let found = compiled.predict(graph)?;
            let error = (found - expected).abs() / expected.abs().max(1.0);
            assert!(error < 1e-5, "{config:?}: {found} ≠ {expected}");
        }
    }
    Ok(())
}
