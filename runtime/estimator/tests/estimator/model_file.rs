//! Model files: written and read back as they were, checked in a fixed order (version,
//! signature, architecture, parameters), and the committed NAMO model still reads byte for byte.

use std::collections::HashMap;
use std::path::PathBuf;

use atamp_estimator::{
    read_header, read_model_file, write_model_file, CompiledEstimator, EstimatorError, Feature, FeatureSide,
    ModelFormatProblem, Origin, SignatureMismatch, HEADER_KEY, MAX_LAYERS, MAX_LAYER_WIDTH,
    MODEL_FORMAT_VERSION,
};
use safetensors::tensor::{Dtype, TensorView};

use crate::support::{committed_model, header, model_file, parameters, scratch, signature, TestResult};

/// The problem of a model file that does not read, or a description of the error that is not one.
fn format_problem(error: EstimatorError) -> Result<ModelFormatProblem, String> {
    match error {
        EstimatorError::ModelFormat { problem, .. } => Ok(problem),
        other => Err(format!("expected a model-format error, got: {other}")),
    }
}

#[test]
fn a_written_file_reads_back_as_it_was() -> TestResult {
    let mut header = header();
    header.origin = Origin { domain: Some("namo".into()), featurisation: Some("namo-graph".into()) };
    let mut parameters = parameters(&header.model, &header.signature);
    parameters.reverse();
    let path = model_file("round-trip.safetensors", &header, &parameters)?;
    let (read, read_parameters) = read_model_file(&path, &signature())?;
    assert_eq!(read, header);
    assert_eq!(read_header(&path)?, header);
    // Parameters come back sorted by name, whatever order they were written in.
    parameters.sort_by(|a, b| a.name.cmp(&b.name));
    assert_eq!(read_parameters, parameters);
    Ok(())
}

#[test]
fn another_format_version_is_reported_as_such() -> TestResult {
    let header = header();
    let parameters = parameters(&header.model, &header.signature);
    let newer = atamp_estimator::ModelHeader { format_version: MODEL_FORMAT_VERSION + 1, ..header };
    let path = model_file("newer.safetensors", &newer, &parameters)?;
    let error = read_header(&path).err().ok_or("read a newer format")?;
    assert_eq!(
        error.to_string(),
        format!(
            "`{}` is not a readable estimator model file: it has format version 3, but this build reads version 2",
            path.display()
        )
    );
    let problem = format_problem(read_model_file(&path, &signature()).err().ok_or("read a newer format")?)?;
    assert!(matches!(problem, ModelFormatProblem::Version { found: 3, expected: 2 }));
    Ok(())
}

/// A model file of format 1 (the NAMO model as committed before the output floor) predicts
/// through no floor: it is refused by its version, not read as another function.
#[test]
fn a_format_1_file_is_refused_by_its_version() -> TestResult {
    let old = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/namo-format-1.safetensors"
    ));
    let problem = format_problem(read_header(&old).err().ok_or("read a format-1 header")?)?;
    assert!(matches!(problem, ModelFormatProblem::Version { found: 1, expected: 2 }), "{problem}");
    let error =
        atamp_estimator::CompiledEstimator::load(&old, &signature()).err().ok_or("loaded format 1")?;
    assert!(matches!(format_problem(error)?, ModelFormatProblem::Version { found: 1, expected: 2 }));
    Ok(())
}

#[test]
fn a_label_map_that_cannot_floor_is_refused() -> TestResult {
    let mut header = header();
    header.labels.scale = 0.0;
    let path = model_file("zero-scale.safetensors", &header, &parameters(&header.model, &header.signature))?;
    let problem = format_problem(read_model_file(&path, &signature()).err().ok_or("read a zero scale")?)?;
    assert!(matches!(problem, ModelFormatProblem::LabelMap { .. }), "{problem}");
    Ok(())
}

#[test]
fn another_signature_is_named_by_its_feature() -> TestResult {
    let header = header();
    let path = model_file("signature.safetensors", &header, &parameters(&header.model, &header.signature))?;
    let mut renamed = signature();
    renamed.edge_features[0].name = "gap".into();
    let error = read_model_file(&path, &renamed).err().ok_or("read despite a renamed edge feature")?;
    assert!(matches!(
        &error,
        EstimatorError::SignatureMismatch(SignatureMismatch::Differs {
            side: FeatureSide::Edge,
            index: 0,
            ..
        })
    ));
    assert_eq!(
        error.to_string(),
        "the model's edge feature 0 is `distance` of width 1, but `gap` of width 1 is expected"
    );
    let mut extended = signature();
    extended.node_features.push(Feature::new("colour", 4));
    let error = read_model_file(&path, &extended).err().ok_or("read despite an extra node feature")?;
    assert_eq!(error.to_string(), "the model has no node feature `colour` (of width 4) at position 2");
    Ok(())
}

#[test]
fn parameters_that_do_not_fit_are_named() -> TestResult {
    let header = header();
    let complete = parameters(&header.model, &header.signature);

    let mut missing = complete.clone();
    let removed = missing.remove(3).name;
    let path = model_file("missing.safetensors", &header, &missing)?;
    let problem = format_problem(read_model_file(&path, &signature()).err().ok_or("read too few")?)?;
    assert_eq!(problem.to_string(), format!("it lacks the parameter `{removed}`"));

    let mut unknown = complete.clone();
    unknown[0].name = "layers.0.lin_other.weight".into();
    let path = model_file("unknown.safetensors", &header, &unknown)?;
    let problem = format_problem(read_model_file(&path, &signature()).err().ok_or("read an unknown one")?)?;
    assert_eq!(problem.to_string(), "it has the unknown parameter `layers.0.lin_other.weight`");

    let mut misshapen = complete;
    let output_bias = misshapen.iter_mut().find(|p| p.name == "output.bias").ok_or("no output bias")?;
    (output_bias.shape, output_bias.values) = (vec![2], vec![0.0, 0.0]);
    let path = model_file("misshapen.safetensors", &header, &misshapen)?;
    let problem = format_problem(read_model_file(&path, &signature()).err().ok_or("read a misshapen one")?)?;
    assert_eq!(problem.to_string(), "parameter `output.bias` has shape [2], but the architecture needs [1]");
    Ok(())
}

#[test]
fn parameters_of_another_type_are_refused() -> TestResult {
    let header_json = serde_json::to_string(&header())?;
    let data = 1.0_f64.to_le_bytes().to_vec();
    let views = vec![("output.bias", TensorView::new(Dtype::F64, vec![1], &data)?)];
    let metadata = Some(HashMap::from([(HEADER_KEY.to_owned(), header_json)]));
    let path = scratch("f64.safetensors");
    std::fs::write(&path, safetensors::serialize(views, &metadata)?)?;
    let problem = format_problem(read_model_file(&path, &signature()).err().ok_or("read F64")?)?;
    assert_eq!(problem.to_string(), "parameter `output.bias` is stored as F64, not F32");
    Ok(())
}

#[test]
fn files_that_are_no_models_are_reported() -> TestResult {
    let path = scratch("not-a-model.safetensors");
    std::fs::write(&path, b"plain text, not a model")?;
    let problem = format_problem(read_header(&path).err().ok_or("read a text file")?)?;
    assert!(matches!(problem, ModelFormatProblem::Container(_)));

    let views: Vec<(&str, TensorView)> = Vec::new();
    let path = scratch("no-header.safetensors");
    std::fs::write(&path, safetensors::serialize(views, &None)?)?;
    let problem = format_problem(read_header(&path).err().ok_or("read a file without header")?)?;
    assert_eq!(problem.to_string(), "it has no `atamp_estimator` metadata");

    let missing = scratch("no-such-model.safetensors");
    let error = read_model_file(&missing, &signature()).err().ok_or("read a missing file")?;
    assert!(matches!(error, EstimatorError::Io { action: "read", .. }));
    Ok(())
}

/// The NAMO model `atamp-learn` wrote reads without libtorch, and writing what was read gives
/// the same bytes: the format, header included, has not drifted.
#[test]
fn the_committed_model_is_written_again_byte_for_byte() -> TestResult {
    let committed = committed_model();
    let header = read_header(&committed)?;
    assert_eq!(header.written_by, "atamp-learn 0.1.0");
    assert_eq!(header.origin.domain.as_deref(), Some("namo"));
    let (header, parameters) = read_model_file(&committed, &header.signature)?;
    let path = scratch("committed-again.safetensors");
    write_model_file(&path, &header, &parameters)?;
    assert!(
        std::fs::read(&path)? == std::fs::read(&committed)?,
        "the written bytes differ from the committed file"
    );
    Ok(())
}

#[test]
fn a_damaged_file_is_described_in_words_not_by_the_library_variant() -> TestResult {
    let folder = scratch("damaged");
    std::fs::create_dir_all(&folder)?;
    for (name, bytes, meaning) in [
        ("garbage.safetensors", b"garbage\n".to_vec(), "its first bytes are not a model file's header"),
        ("huge-header.safetensors", vec![0xff; 8], "its first bytes are not a model file's header"),
    ] {
        let path = folder.join(name);
        std::fs::write(&path, bytes)?;
        let message = read_header(&path).err().ok_or("read a damaged file")?.to_string();
        assert!(message.contains(meaning), "{message}");
        assert!(!message.contains("HeaderTooLarge") && !message.contains("HeaderTooSmall"), "{message}");
        // The path is named once.
        assert_eq!(message.matches(name).count(), 1, "{message}");
    }
    Ok(())
}

/// Two inputs of `fuzz/fuzz_targets/model_file.rs`, byte for byte: the one-layer NAMO model's
/// header claiming 10^11 layers (reading it allocated until out of memory) and 2^62 heads (its
/// widths overflowed). Both are refused by the architecture's bounds, before any shape is computed.
#[test]
fn fuzzed_headers_claiming_huge_architectures_are_refused() -> TestResult {
    let fixtures = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures"));
    for (name, option, value, requirement) in [
        ("fuzz-too-many-layers.safetensors", "layers", "100000000000", "it must be at most 1024"),
        (
            "fuzz-too-many-heads.safetensors",
            "heads",
            "4611686018427387904",
            "heads × out_channels must be at most 65536",
        ),
    ] {
        let path = fixtures.join(name);
        let header = read_header(&path)?;
        for error in [
            read_model_file(&path, &header.signature).err().ok_or("read a huge architecture")?,
            CompiledEstimator::load(&path, &header.signature).err().ok_or("loaded a huge architecture")?,
        ] {
            match error {
                EstimatorError::InvalidOption { name, value: found, requirement: why } => {
                    assert_eq!((name, found.as_str(), why), (option, value, requirement), "{name}");
                }
                other => return Err(format!("{name}: expected an invalid option, got: {other}").into()),
            }
        }
    }
    assert_eq!((MAX_LAYERS, MAX_LAYER_WIDTH), (1024, 65536), "the bounds the messages name");
    Ok(())
}
