//! The exact anticipatory cost on NAMO: the label is the probability-weighted sum of the task
//! costs it records (a task without a plan at the penalty), an open scene's is far below a
//! walled one's, and a state's label depends on its seeds only, so parts computed by any planner
//! in any order agree.

mod support;

use support::{fixed_start, model, Result, NAMO, OPEN, RANDOM, WALL};

use atamp_tamp::anticipate::{exact_vap, label_part, label_state, state_seeds, DatasetSpec, Label};
use atamp_tamp::dataset::{read_dataset, DatasetPart, Manifest, DATASET_VERSION};
use atamp_tamp::{Model, Options, Planner};

fn label(model: &Model, candidates: usize, seed: u64, penalty: f64) -> Result<Label> {
    let start = fixed_start(model)?;
    let mut planner = Planner::new(model, Options::default())?;
    Ok(exact_vap(&mut planner, &start, candidates, seed, penalty)?)
}

/// The label's own definition, recomputed from what it records.
fn weighted_sum(label: &Label, penalty: f64) -> f64 {
    label.tasks.iter().map(|t| t.probability * t.cost.unwrap_or(penalty)).sum()
}

#[test]
fn the_label_is_the_weighted_sum_of_its_task_costs_and_a_wall_costs_far_more() -> Result {
    let open = label(&model(NAMO, OPEN)?, 2, 7, 1000.0)?;
    let wall = label(&model(NAMO, WALL)?, 2, 7, 1000.0)?;
    for label in [&open, &wall] {
        // NAMO's distribution is uniform over its ten blocks.
        assert_eq!(label.tasks.len(), 10);
        assert!(label.tasks.iter().all(|t| (t.probability - 0.1).abs() < 1e-12 && t.cost.is_some()));
        assert!((label.v_ap - weighted_sum(label, 1000.0)).abs() < 1e-9, "{label:?}");
    }
    assert_eq!(open.tasks[9].task, "(reach b10)");
    // Behind the wall, b10 costs two blocks moved at 200 each and more; in the open nothing moves.
    let b10 = wall.tasks[9].cost.ok_or("no plan for b10")?;
    assert!(b10 > 400.0, "{b10}");
    assert!(wall.v_ap > open.v_ap + 30.0, "open {} wall {}", open.v_ap, wall.v_ap);
    assert!(wall.v_ap > 3.0 * open.v_ap, "open {} wall {}", open.v_ap, wall.v_ap);
    Ok(())
}

#[test]
fn a_task_without_a_plan_is_recorded_as_none_and_counts_at_the_penalty() -> Result {
    // The floor, where moved blocks go, under the wall itself: b10 cannot be reached.
    let cramped =
        NAMO.replace("(:region floor (rect 0.4 0.4 4.6 4.6))", "(:region floor (rect 2.45 0.5 2.55 4.5))");
    assert_ne!(cramped, NAMO);
    let model = model(&cramped, WALL)?;
    let low = label(&model, 1, 3, 1000.0)?;
    let high = label(&model, 1, 3, 5000.0)?;
    let b10 = &low.tasks[9];
    assert_eq!((b10.task.as_str(), b10.cost), ("(reach b10)", None));
    assert!((low.v_ap - weighted_sum(&low, 1000.0)).abs() < 1e-9);
    assert!((high.v_ap - weighted_sum(&high, 5000.0)).abs() < 1e-9);
    // Only the penalty changed: the unsolved tasks' share of it is the whole difference.
    let unsolved: f64 = low.tasks.iter().filter(|t| t.cost.is_none()).map(|t| t.probability).sum();
    assert!(unsolved >= 0.1 - 1e-12);
    assert!((high.v_ap - low.v_ap - unsolved * 4000.0).abs() < 1e-6, "{} {}", low.v_ap, high.v_ap);
    Ok(())
}

#[test]
fn more_candidates_never_raise_a_task_cost() -> Result {
    // Candidate k's seed does not depend on how many candidates there are: the best of three
    // includes the best of one.
    let model = model(NAMO, WALL)?;
    let one = label(&model, 1, 11, 1000.0)?;
    let three = label(&model, 3, 11, 1000.0)?;
    for (a, b) in one.tasks.iter().zip(&three.tasks) {
        let (Some(a), Some(b)) = (a.cost, b.cost) else { return Err("a task without a plan".into()) };
        assert!(b <= a + 1e-12, "{a} {b}");
    }
    Ok(())
}

#[test]
fn a_state_label_depends_on_its_seeds_only() -> Result {
    let model = model(NAMO, RANDOM)?;
    let spec = DatasetSpec { states: 5, part_size: 2, seed: 42, candidates: 1, penalty: 1000.0 };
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
    let model = model(NAMO, RANDOM)?;
    let dir = std::env::temp_dir().join(format!("atamp-anticipate-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    let spec = DatasetSpec { states: 3, part_size: 2, seed: 1, candidates: 1, penalty: 1000.0 };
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
