//! Model files: a round trip keeps every prediction, libtorch's and the plain-Rust pass's, and
//! loading checks the signature.

use atamp_learn::{
    read_header, train, CompiledEstimator, ConvConfig, Estimator, EstimatorError, Feature, FeatureSide,
    FeatureSignature, LabelScale, LearnError, ModelConfig, ModelFormatProblem, Origin, OutputFloor,
    SignatureMismatch, TrainOptions, MODEL_FORMAT_VERSION,
};

use crate::support::{signature, total_mass_dataset, TestResult};

fn trained_model_file(name: &str) -> Result<(Estimator, std::path::PathBuf), Box<dyn std::error::Error>> {
    let options = TrainOptions { epochs: 1, ..TrainOptions::default() };
    let (estimator, _) = train(&total_mass_dataset(30, 5)?, &options, 11, |_| {})?;
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    estimator.save(&path)?;
    Ok((estimator, path))
}

#[test]
fn a_saved_model_predicts_the_same_after_loading() -> TestResult {
    let (estimator, path) = trained_model_file("round-trip.safetensors")?;
    let loaded = Estimator::load(&path, &signature())?;
    let graphs = total_mass_dataset(20, 6)?;
    let bits = |values: Vec<f64>| values.into_iter().map(f64::to_bits).collect::<Vec<u64>>();
    assert_eq!(bits(estimator.predict_batch(graphs.graphs())?), bits(loaded.predict_batch(graphs.graphs())?));
    assert_eq!(loaded.config(), estimator.config());
    assert_eq!(loaded.training(), estimator.training());

    let header = read_header(&path)?;
    assert_eq!(header.format_version, MODEL_FORMAT_VERSION);
    assert_eq!(header.signature, signature());
    assert_eq!(header.model, *estimator.config());
    assert_eq!(header.training.map(|training| training.options.epochs), Some(1));
    // Training standardised the labels; the scale and the names travel with the file.
    assert!(header.labels.scale > 0.0 && header.labels != LabelScale::default(), "{:?}", header.labels);
    assert_eq!(loaded.label_scale(), estimator.label_scale());
    assert_eq!(
        (header.output_floor, loaded.output_floor()),
        (OutputFloor::default(), estimator.output_floor())
    );
    let mut named = loaded;
    let origin = Origin { domain: Some("namo".into()), featurisation: Some("namo-graph".into()) };
    named.set_origin(origin.clone());
    let renamed = path.with_file_name("named.safetensors");
    named.save(&renamed)?;
    assert_eq!(read_header(&renamed)?.origin, origin);
    assert_eq!(Estimator::load(&renamed, &signature())?.origin(), &origin);
    Ok(())
}

#[test]
fn loading_names_the_feature_that_differs() -> TestResult {
    let (_, path) = trained_model_file("signature.safetensors")?;

    let mut renamed = signature();
    renamed.edge_features[0].name = "gap".into();
    let error = Estimator::load(&path, &renamed).err().ok_or("loaded despite a renamed edge feature")?;
    assert!(matches!(
        &error,
        LearnError::Estimator(EstimatorError::SignatureMismatch(SignatureMismatch::Differs {
            side: FeatureSide::Edge,
            index: 0,
            ..
        }))
    ));
    assert_eq!(
        error.to_string(),
        "the model's edge feature 0 is `distance` of width 1, but `gap` of width 1 is expected"
    );

    let mut widened = signature();
    widened.node_features[1].width = 3;
    let error = Estimator::load(&path, &widened).err().ok_or("loaded despite a wider node feature")?;
    assert_eq!(
        error.to_string(),
        "the model's node feature 1 is `position` of width 2, but `position` of width 3 is expected"
    );

    let mut extended = signature();
    extended.node_features.push(Feature::new("colour", 4));
    let error = Estimator::load(&path, &extended).err().ok_or("loaded despite an extra node feature")?;
    assert_eq!(error.to_string(), "the model has no node feature `colour` (of width 4) at position 2");

    let shortened = FeatureSignature::new(signature().node_features, Vec::new());
    let error = Estimator::load(&path, &shortened).err().ok_or("loaded despite a missing edge feature")?;
    assert_eq!(
        error.to_string(),
        "the model has the extra edge feature `distance` (of width 1) at position 0"
    );
    Ok(())
}

#[test]
fn a_file_that_is_no_model_is_reported() -> TestResult {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("not-a-model.safetensors");
    std::fs::write(&path, b"plain text, not a model")?;
    let error = Estimator::load(&path, &signature()).err().ok_or("loaded a text file")?;
    assert!(matches!(
        error,
        LearnError::Estimator(EstimatorError::ModelFormat { problem: ModelFormatProblem::Container(_), .. })
    ));

    let missing = path.with_file_name("no-such-model.safetensors");
    let error = Estimator::load(&missing, &signature()).err().ok_or("loaded a missing file")?;
    assert!(matches!(error, LearnError::Estimator(EstimatorError::Io { action: "read", .. })));
    Ok(())
}

/// The committed NAMO model (written by an earlier build) loads, and saving it again writes the
/// same bytes: the file format, header included, has not drifted.
#[test]
fn the_committed_model_is_written_again_byte_for_byte() -> TestResult {
    let committed = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../domains/namo/results/model.safetensors"
    ));
    let header = read_header(committed)?;
    let estimator = Estimator::load(committed, &header.signature)?;
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("committed-again.safetensors");
    estimator.save(&path)?;
    assert!(
        std::fs::read(&path)? == std::fs::read(committed)?,
        "the saved bytes differ from the committed file"
    );
    Ok(())
}

/// A model file of format 1, without the output floor, is refused by its version by libtorch's
/// loader too, not loaded as a network without a floor.
#[test]
fn a_format_1_file_is_refused_by_its_version() -> TestResult {
    let old = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../estimator/tests/fixtures/namo-format-1.safetensors"
    ));
    let error = Estimator::load(old, &signature()).err().ok_or("loaded a format-1 file")?;
    assert!(
        matches!(
            error,
            LearnError::Estimator(EstimatorError::ModelFormat {
                problem: ModelFormatProblem::Version { found: 1, expected: 2 },
                ..
            })
        ),
        "{error}"
    );
    Ok(())
}

/// A file saved by libtorch's estimator, read back by `atamp-estimator` alone, predicts what
/// `Estimator::compile` does, bit for bit, and what libtorch does within 1e-5.
#[test]
fn a_saved_model_compiles_without_libtorch() -> TestResult {
    let (estimator, path) = trained_model_file("compiled.safetensors")?;
    let loaded = CompiledEstimator::load(&path, &signature())?;
    let compiled = estimator.compile()?;
    let graphs = total_mass_dataset(20, 7)?;
    let bits = |values: Vec<f64>| values.into_iter().map(f64::to_bits).collect::<Vec<u64>>();
    assert_eq!(bits(loaded.predict_batch(graphs.graphs())?), bits(compiled.predict_batch(graphs.graphs())?));
    for (found, expected) in
        loaded.predict_batch(graphs.graphs())?.into_iter().zip(estimator.predict_batch(graphs.graphs())?)
    {
        assert!((found - expected).abs() / expected.abs().max(1.0) < 1e-5, "{found} ≠ {expected}");
    }
    assert_eq!(loaded.header(), &estimator.header());
    assert_eq!(loaded.label_scale(), estimator.label_scale());
    assert_eq!(loaded.training(), estimator.training());

    // Both loaders refuse another featurisation with the same message.
    let mut renamed = signature();
    renamed.node_features[0].name = "weight".into();
    let by_libtorch = Estimator::load(&path, &renamed).err().ok_or("loaded despite a renamed feature")?;
    let plain = CompiledEstimator::load(&path, &renamed).err().ok_or("compiled despite a renamed feature")?;
    assert_eq!(by_libtorch.to_string(), plain.to_string());
    Ok(())
}

/// The parameters `atamp-estimator` expects of an architecture are the ones the libtorch layers
/// register, by name and shape, for every option of the layers, with and without edge features.
#[test]
fn the_expected_parameters_are_the_registered_ones() -> TestResult {
    for (concat, beta, root_weight) in
        [(true, false, true), (false, false, true), (true, true, true), (false, true, false)]
    {
        let config = ModelConfig {
            layers: 2,
            conv: ConvConfig { out_channels: 5, heads: 3, concat, beta, root_weight },
        };
        for signature in [signature(), FeatureSignature::new(signature().node_features, Vec::new())] {
            let estimator = Estimator::new(config, signature.clone(), 1)?;
            let registered: Vec<(String, Vec<i64>)> = estimator
                .parameters()?
                .into_iter()
                .map(|parameter| (parameter.name, parameter.shape))
                .collect();
            assert_eq!(config.parameter_shapes(&signature), registered, "{config:?}");
        }
    }
    Ok(())
}

/// A parameter the architecture lacks is refused by name, as the file reader refuses it.
#[test]
fn parameters_that_do_not_fit_are_refused() -> TestResult {
    let mut estimator = Estimator::new(ModelConfig::default(), signature(), 1)?;
    let mut parameters = estimator.parameters()?;
    parameters[0].name = "layers.0.lin_other.bias".into();
    let error = estimator.set_parameters(&parameters).err().ok_or("set an unknown parameter")?;
    assert_eq!(
        error.to_string(),
        "the parameters do not fit the architecture: it has the unknown parameter `layers.0.lin_other.bias`"
    );
    parameters.remove(0);
    let error = estimator.set_parameters(&parameters).err().ok_or("set too few parameters")?;
    assert!(matches!(
        error,
        LearnError::Estimator(EstimatorError::Parameters(ModelFormatProblem::MissingParameter { .. }))
    ));
    Ok(())
}
