//! The training set a dataset makes: each record's situation rebuilt from its values, featurised
//! with the domain's `(define (features …))` and labelled with its anticipatory cost, as graphs
//! the estimator reads, with the featurisation's signature and the names it was trained for.

use std::path::Path;

use atamp_compiler::ir::{self, Program};
use atamp_estimator::{Dataset, Origin};
use atamp_tamp::featurise::{self, Signature};
use atamp_tamp::{ContinuousState, Model, Options, Situation};

use crate::dataset::{part_path, read_dataset, DatasetPart};
use crate::error::ExperimentError;
use crate::estimator::{learn_graph, learn_signature};

/// A featurised dataset: the graphs to train on and the names the model file records.
pub struct TrainingSet {
    /// The graphs, labelled, with their signature.
    pub dataset: Dataset,
    /// The domain and featurisation the graphs are of.
    pub origin: Origin,
}

/// The dataset's parts, in index order; an unreadable or empty folder is an error.
pub fn read_parts(folder: &Path) -> Result<Vec<DatasetPart>, ExperimentError> {
    if !folder.is_dir() {
        return Err(ExperimentError::bad_input(
            "atamp::train::dataset",
            format!("no dataset folder `{}`", folder.display()),
            "give the folder `atamp datagen --out` wrote, holding `part-00000.ron` …",
        ));
    }
    let parts = read_dataset(folder).map_err(|error| {
        ExperimentError::bad_input(
            "atamp::train::dataset",
            format!("cannot read the dataset: {error}"),
            "regenerate the part with `atamp datagen`",
        )
    })?;
    if parts.iter().all(|p| p.records.is_empty()) {
        return Err(ExperimentError::bad_input(
            "atamp::train::dataset",
            format!("dataset `{}` holds no records", folder.display()),
            format!(
                "give the folder `atamp datagen --out` wrote: it should hold `{}` …",
                file_name(folder, 0)
            ),
        ));
    }
    Ok(parts)
}

fn file_name(folder: &Path, index: u64) -> String {
    part_path(folder, index).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

/// Every record of `parts` (read from `folder`) featurised with the featurisation `features`
/// (by default the domain's first), calling `on_record` after each one.
pub fn training_set(
    program: &Program,
    folder: &Path,
    parts: &[DatasetPart],
    features: Option<&str>,
    on_record: &mut dyn FnMut(),
) -> Result<TrainingSet, ExperimentError> {
    let settings = Options::default().settings;
    // One model per scene the parts name, built once.
    let mut models: Vec<(String, Model)> = Vec::new();
    let mut featurisation: Option<&ir::Featurisation> = None;
    let mut graphs = Vec::new();
    for part in parts {
        let file = file_name(folder, part.index);
        let model_at = match models.iter().position(|(name, _)| *name == part.scene) {
            Some(at) => at,
            None => {
                models.push((part.scene.clone(), scene_model(program, part, &file)?));
                models.len() - 1
            }
        };
        let model = &models[model_at].1;
        let chosen = match featurisation {
            Some(chosen) => chosen,
            None => *featurisation.insert(choose_featurisation(program, model, features)?),
        };
        for record in &part.records {
            let graph = ContinuousState::from_named(model, &record.values)
                .and_then(|state| Situation::new(model, state, &settings))
                .and_then(|situation| featurise::featurise(model, chosen, &situation))
                .map_err(|error| {
                    ExperimentError::bad_input(
                        "atamp::train::record",
                        format!("{file}: state {}: {error}", record.state),
                        error.help().unwrap_or("regenerate the dataset with `atamp datagen`"),
                    )
                })?;
            graphs.push(learn_graph(graph, record.v_ap).map_err(|error| {
                ExperimentError::bad_input(
                    "atamp::train::record",
                    format!("{file}: state {}: {error}", record.state),
                    "regenerate the dataset",
                )
            })?);
            on_record();
        }
    }
    let (signature, origin) = match (featurisation, models.first()) {
        (Some(chosen), Some((_, model))) => (
            featurise::signature(&model.domain, chosen),
            Origin { domain: Some(model.domain.name.clone()), featurisation: Some(chosen.name.clone()) },
        ),
        _ => (Signature::default(), Origin::default()),
    };
    let dataset = Dataset::new(learn_signature(&signature), graphs).map_err(|error| {
        ExperimentError::bad_input(
            "atamp::train::dataset",
            error,
            "regenerate the dataset with `atamp datagen`",
        )
    })?;
    Ok(TrainingSet { dataset, origin })
}

fn choose_featurisation<'p>(
    program: &'p Program,
    model: &Model,
    features: Option<&str>,
) -> Result<&'p ir::Featurisation, ExperimentError> {
    let domain = program.domains.iter().position(|d| d.name == model.domain.name).unwrap_or(0) as u32;
    featurise::find(program, domain, features).map_err(|error| {
        ExperimentError::bad_input(
            "atamp::train::features",
            &error,
            error.help().unwrap_or("define one with `(define (features …))`"),
        )
    })
}

/// The model of the scene a part was generated from, checked against the part's domain.
fn scene_model(program: &Program, part: &DatasetPart, file: &str) -> Result<Model, ExperimentError> {
    let Some(scene) = program.scenes.iter().position(|s| s.name == part.scene) else {
        let names: Vec<String> = program.scenes.iter().map(|s| format!("`{}`", s.name)).collect();
        return Err(ExperimentError::bad_input(
            "atamp::train::scene",
            format!(
                "{file} was generated from scene `{}`, which the domain's files do not define",
                part.scene
            ),
            match names.is_empty() {
                true => "give the domain the dataset was generated on".to_string(),
                false => {
                    format!(
                        "give the domain the dataset was generated on; these files define {}",
                        names.join(", ")
                    )
                }
            },
        ));
    };
    let model = Model::new(program, scene).map_err(|error| {
        ExperimentError::bad_input(
            "atamp::train::model",
            &error,
            error.help().unwrap_or("check the domain with `atamp check`"),
        )
    })?;
    if model.domain.name != part.domain {
        return Err(ExperimentError::bad_input(
            "atamp::train::scene",
            format!(
                "{file} is a dataset of domain `{}`, but scene `{}` is of `{}`",
                part.domain, part.scene, model.domain.name
            ),
            "give the domain the dataset was generated on",
        ));
    }
    Ok(model)
}
