//! Datasets on NAMO: a state's label depends on its seeds only, so parts computed by any planner
//! in any order agree; parts and the manifest are written whole and read back.

use atamp_experiment::dataset::{read_dataset, DatasetPart, Manifest, DATASET_VERSION};
use atamp_experiment::label::{label_part, label_state, state_seeds, DatasetSpec};
use atamp_tamp::load::compile_text;
use atamp_tamp::{Model, Options, Planner};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

const NAMO: &str = include_str!("../../../domains/namo/namo.atamp");

/// NAMO's generated scene.
fn random_scene() -> Result<Model> {
    let program = compile_text(&[("namo.atamp", NAMO)])?;
    Ok(Model::new(&program, 0)?)
}

#[test]
fn a_state_label_depends_on_its_seeds_only() -> Result {
    let model = random_scene()?;
    let spec = DatasetSpec { states: 5, part_size: 2, seed: 42, candidates: 1, retries: 0, penalty: 1000.0 };
    assert_eq!(spec.parts(), 3);
    assert_eq!(spec.part_states(2), 4..5);
    // A part labelled by one planner, state after state, equals its states labelled each by a
    // fresh planner, and in the opposite order.
    let mut planner = Planner::new(&model, Options::default())?;
    let part = label_part(&mut planner, &spec, 1, || {})?;
    assert_eq!((part.version, part.index, part.domain.as_str()), (DATASET_VERSION, 1, "namo"));
    let mut alone = Vec::new();
    for state in [3, 2] {
        alone.insert(0, label_state(&mut Planner::new(&model, Options::default())?, &spec, state)?);
    }
    assert_eq!(part.records, alone);
    let record = &part.records[0];
    assert_eq!((record.state, record.scene_seed), (2, state_seeds(42, 2).scene));
    assert!(
        (record.v_ap - record.tasks.iter().map(|t| t.probability * t.cost.unwrap_or(1000.0)).sum::<f64>())
            .abs()
            < 1e-9
    );
    // Different states are different scenes.
    assert_ne!(part.records[0].values, part.records[1].values);
    let seeds: Vec<_> = (0..4).flat_map(|s| [state_seeds(42, s).scene, state_seeds(42, s).planner]).collect();
    let mut distinct = seeds.clone();
    distinct.sort();
    distinct.dedup();
    assert_eq!(distinct.len(), seeds.len());
    Ok(())
}

#[test]
fn parts_and_the_manifest_are_written_whole_and_read_back() -> Result {
    let model = random_scene()?;
    let dir = std::env::temp_dir().join(format!("atamp-anticipate-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    let spec = DatasetSpec { states: 3, part_size: 2, seed: 1, candidates: 1, retries: 0, penalty: 1000.0 };
    let mut planner = Planner::new(&model, Options::default())?;
    for index in (0..spec.parts()).rev() {
        label_part(&mut planner, &spec, index, || {})?.write(&dir)?;
    }
    let manifest = Manifest {
        version: DATASET_VERSION,
        domain: "namo".into(),
        scene: model.scene.name.clone(),
        states: 3,
        part_size: 2,
        seed: 1,
        candidates: 1,
        retries: 0,
        penalty: 1000.0,
    };
    manifest.write(&dir)?;
    assert_eq!(Manifest::read(&dir)?, Some(manifest.clone()));
    assert!(manifest.differences(&manifest).is_empty());
    let other = Manifest { seed: 2, part_size: 3, ..manifest.clone() };
    assert_eq!(manifest.differences(&other), ["part size: 2 ≠ 3", "seed: 1 ≠ 2"]);
    let parts: Vec<DatasetPart> = read_dataset(&dir)?;
    let states: Vec<u64> = parts.iter().flat_map(|p| p.records.iter().map(|r| r.state)).collect();
    assert_eq!(states, [0, 1, 2]);
    // No temporary file is left behind.
    let names: Vec<String> =
        std::fs::read_dir(&dir)?.flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
    std::fs::remove_dir_all(&dir)?;
    Ok(())
}
