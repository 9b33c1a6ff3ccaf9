//! `atamp train` end to end: a small NAMO dataset labelled by the planner, per-epoch errors, a
//! model file whose signature is the featurisation's and whose bytes the seed decides, and the
//! exit codes of a dataset that is missing or corrupt. It runs `atamp train`, which runs the
//! `atamp-train` executable the workspace builds beside `atamp` (`trainer/`); it reads model files
//! with `atamp-estimator` and links no libtorch itself.

mod support;

use std::path::{Path, PathBuf};
use std::process::Output;

use std::sync::OnceLock;
use support::cli::{atamp, namo, text};

use atamp_experiment::dataset::{DatasetPart, Record, DATASET_VERSION};
use atamp_tamp::anticipate::TaskCost;
use atamp_tamp::decide::best_of;
use atamp_tamp::featurise;
use atamp_tamp::generate::generate;
use atamp_tamp::load::compile_text;
use atamp_tamp::task::parse;
use atamp_tamp::{Model, Options, Planner};

const NAMO: &str = include_str!("../domains/namo/namo.atamp");
/// Records in the dataset, in parts of this many.
const RECORDS: u64 = 24;
const PART_SIZE: u64 = 8;
/// The label of a state where `(reach b1)` found no plan.
const PENALTY: f64 = 1000.0;

fn scratch(test: &str) -> PathBuf {
    support::cli::scratch("train", test)
}

/// Random NAMO scenes (scene seeds 0…23), each labelled with the cost of `(reach b1)` from one
/// candidate: a real, cheap quantity of the planner's. Written once per test process.
fn dataset() -> &'static Path {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| {
        let folder = scratch("dataset");
        let program = compile_text(&[("namo.atamp", NAMO)]).unwrap();
        let model = Model::new(&program, 0).unwrap();
        let options = Options::default();
        let settings = options.settings.clone();
        let mut planner = Planner::new(&model, options).unwrap();
        let task = parse(&model, "(reach b1)").unwrap();
        let mut records = Vec::new();
        for state in 0..RECORDS {
            let start = generate(&model, state, &settings).unwrap();
            let decision = best_of(&mut planner, &start, &task, state, 1).unwrap();
            let cost = decision.best.map(|plan| plan.cost);
            records.push(Record {
                state,
                scene_seed: state,
                values: start.state.named(&model),
                v_ap: cost.unwrap_or(PENALTY),
                tasks: vec![TaskCost { task: "(reach b1)".into(), probability: 1.0, cost }],
            });
        }
        for (index, chunk) in records.chunks(PART_SIZE as usize).enumerate() {
            let part = DatasetPart {
                version: DATASET_VERSION,
                domain: "namo".into(),
                scene: "namo-random".into(),
                index: index as u64,
                records: chunk.to_vec(),
            };
            part.write(&folder).unwrap();
        }
        folder
    })
}

fn train(out: &Path, seed: &str, extra: &[&str]) -> Output {
    let (data, domain) = (dataset().display().to_string(), namo());
    let mut arguments = vec![
        "train",
        &data,
        "--domain",
        &domain,
        "--out",
        out.to_str().unwrap(),
        "--epochs",
        "3",
        "--seed",
        seed,
    ];
    arguments.extend_from_slice(extra);
    atamp(&arguments)
}

#[test]
fn training_prints_every_epoch_and_writes_the_featurisations_signature() {
    let dir = scratch("signature");
    let model = dir.join("namo.safetensors");
    let output = train(&model, "1", &[]);
    let stdout = text(&output.stdout);
    assert_eq!(output.status.code(), Some(0), "{}\n{stdout}", text(&output.stderr));
    assert!(
        stdout.starts_with("24 graphs of 11 nodes, 110 edges; node width 10, edge width 2\n"),
        "{stdout}"
    );
    for epoch in 0..=3 {
        let line = format!("epoch {epoch:>3}: train MAE ");
        assert!(stdout.contains(&line), "no `{line}` in\n{stdout}");
    }
    assert!(stdout.contains(", held-out MAE "), "{stdout}");
    assert!(stdout.contains("22 graphs trained on, 2 held out, 3 epochs"), "{stdout}");

    let header = atamp_estimator::read_header(&model).unwrap();
    let program = compile_text(&[("namo.atamp", NAMO)]).unwrap();
    let expected = featurise::signature(&program.domains[0], &program.featurisations[0]);
    let names = |features: &[atamp_estimator::Feature]| -> Vec<(String, usize)> {
        features.iter().map(|f| (f.name.clone(), f.width)).collect()
    };
    let columns = |columns: &[featurise::Column]| -> Vec<(String, usize)> {
        columns.iter().map(|c| (c.name.clone(), c.width)).collect()
    };
    assert_eq!(names(&header.signature.node_features), columns(&expected.node_features));
    assert_eq!(names(&header.signature.edge_features), columns(&expected.edge_features));
    assert_eq!(header.signature.node_features[3].name, "(std/distance ?x robot)");
    let training = header.training.unwrap();
    assert_eq!((training.report.seed, training.report.epochs.len()), (1, 4));
    assert_eq!(training.options.epochs, 3);
    // The file names what it was trained for, and the scale of the labels it learned.
    assert_eq!(header.origin.domain.as_deref(), Some("namo"));
    assert_eq!(header.origin.featurisation.as_deref(), Some("namo-graph"));
    assert!(training.options.normalise_labels && header.labels.scale > 1.0, "{:?}", header.labels);
}

#[test]
fn the_same_seed_writes_the_same_bytes() {
    let dir = scratch("same_bytes");
    let run = |name: &str, seed: &str| {
        let model = dir.join(name);
        let output = train(&model, seed, &["--batch-size", "4"]);
        assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
        (text(&output.stdout), std::fs::read(model).unwrap())
    };
    let (first_out, first) = run("a.safetensors", "5");
    let (again_out, again) = run("b.safetensors", "5");
    let (_, other) = run("c.safetensors", "6");
    assert_eq!(first, again);
    assert_ne!(first, other);
    let epochs =
        |out: &str| out.lines().filter(|l| l.starts_with("epoch")).map(String::from).collect::<Vec<_>>();
    assert_eq!(epochs(&first_out), epochs(&again_out));
}

#[test]
fn a_missing_or_corrupt_dataset_exits_30_with_a_help_line() {
    let dir = scratch("bad_data");
    let model = dir.join("model.safetensors");
    let check = |data: &Path, needle: &str| {
        let output =
            atamp(&["train", data.to_str().unwrap(), "--domain", &namo(), "--out", model.to_str().unwrap()]);
        let stderr = text(&output.stderr);
        assert_eq!(output.status.code(), Some(30), "{stderr}");
        assert!(stderr.starts_with("error[atamp::train::dataset]: "), "{stderr}");
        assert!(stderr.contains(needle), "no `{needle}` in {stderr}");
        assert!(stderr.contains("\n  help: "), "{stderr}");
        assert!(!model.exists());
    };
    check(&dir.join("nowhere"), "no dataset folder");
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    check(&empty, "holds no records");
    let corrupt = dir.join("corrupt");
    std::fs::create_dir_all(&corrupt).unwrap();
    std::fs::write(corrupt.join("part-00000.ron"), "(version: 1, domain: \"namo\", scene: ").unwrap();
    check(&corrupt, "part-00000.ron");
}

#[test]
fn a_featurisation_the_domain_lacks_exits_30() {
    let dir = scratch("features");
    let output = train(&dir.join("model.safetensors"), "0", &["--features", "namo-mesh"]);
    let stderr = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{stderr}");
    assert!(
        stderr.starts_with("error[atamp::train::features]: domain `namo` has no featurisation `namo-mesh`"),
        "{stderr}"
    );
    assert!(stderr.contains("  help: its featurisations are `namo-graph`"), "{stderr}");
    let output = train(&dir.join("model.safetensors"), "0", &["--held-out", "1.5"]);
    let stderr = text(&output.stderr);
    assert_eq!(output.status.code(), Some(30), "{stderr}");
    assert!(stderr.starts_with("error[atamp::train::options]: "), "{stderr}");
}

#[test]
fn anticipatory_run_chooses_by_cost_plus_the_models_estimate() {
    let dir = scratch("anticipatory");
    let model = dir.join("namo.safetensors");
    let output = train(&model, "2", &[]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let run = atamp(&[
        "run",
        &namo(),
        "--task",
        "(reach b10)",
        "--scene",
        &support::cli::namo_wall(),
        "--candidates",
        "4",
        "--seed",
        "3",
        "--anticipatory",
        model.to_str().unwrap(),
    ]);
    let stdout = text(&run.stdout);
    assert_eq!(run.status.code(), Some(0), "{}\n{stdout}", text(&run.stderr));
    assert!(
        stdout.contains("estimated future cost ") && stdout.contains("chosen for cost + estimate "),
        "{stdout}"
    );
    // A sequence decides every task the same way.
    let sequence = atamp(&[
        "run",
        &namo(),
        "--sequence",
        "3",
        "--candidates",
        "3",
        "--anticipatory",
        model.to_str().unwrap(),
    ]);
    assert_eq!(sequence.status.code(), Some(0), "{}", text(&sequence.stderr));
    assert!(text(&sequence.stdout).contains("average cost per task: "));
}

#[test]
fn a_model_of_another_featurisation_is_refused_with_the_feature_named() {
    let dir = scratch("mismatch");
    // The domain with one node feature fewer, trained on the same records.
    let edited = NAMO.replace("\n    (std/crossings ?x robot))", ")");
    assert_ne!(edited, NAMO);
    std::fs::create_dir_all(dir.join("namo")).unwrap();
    std::fs::write(dir.join("namo/namo.atamp"), &edited).unwrap();
    let model = dir.join("narrow.safetensors");
    let data = dataset().display().to_string();
    let output = atamp(&[
        "train",
        &data,
        "--domain",
        dir.join("namo").to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
        "--epochs",
        "1",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    let run = atamp(&["run", &namo(), "--task", "(reach b1)", "--anticipatory", model.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(30));
    let err = text(&run.stderr);
    assert!(err.contains("error[atamp::run::model_file]") && err.contains("help: "), "{err}");
    assert!(err.contains("crossings"), "the differing feature is named: {err}");
}

/// A model file of format 1 (before the output floor) is refused with a code and both versions,
/// by `run --anticipatory` and by `prepare`, rather than estimating through no floor.
#[test]
fn a_model_file_of_format_1_is_refused_with_a_code() {
    let old =
        concat!(env!("CARGO_MANIFEST_DIR"), "/runtime/estimator/tests/fixtures/namo-format-1.safetensors");
    let run = atamp(&["run", &namo(), "--task", "(reach b1)", "--anticipatory", old]);
    assert_eq!(run.status.code(), Some(30));
    let err = text(&run.stderr);
    assert!(err.contains("error[atamp::run::model_file]"), "{err}");
    assert!(err.contains("it has format version 1, but this build reads version 2"), "{err}");
    let dir = scratch("format_1");
    let prepared = prepare(Path::new(old), &dir.join("prepared.atamp"), &[]);
    assert_eq!(prepared.status.code(), Some(30), "{}", text(&prepared.stderr));
    assert!(text(&prepared.stderr).contains("format version 1"), "{}", text(&prepared.stderr));
}

/// `atamp prepare` of NAMO's random scene 4, 200 iterations, written to `out`.
fn prepare(model: &Path, out: &Path, extra: &[&str]) -> Output {
    let (domain, model, out) = (namo(), model.to_str().unwrap(), out.to_str().unwrap());
    let mut arguments =
        vec!["prepare", &domain, "--model", model, "--iterations", "200", "--scene-seed", "4", "--out", out];
    arguments.extend_from_slice(extra);
    atamp(&arguments)
}

#[test]
fn prepare_writes_a_scene_that_run_starts_from() {
    let dir = scratch("prepare");
    let model = dir.join("namo.safetensors");
    assert_eq!(train(&model, "3", &[]).status.code(), Some(0));
    let (scene, svg) = (dir.join("prepared.atamp"), dir.join("prepared.svg"));
    let output = prepare(&model, &scene, &["--render", svg.to_str().unwrap()]);
    let stdout = text(&output.stdout);
    assert_eq!(output.status.code(), Some(0), "{}\n{stdout}", text(&output.stderr));
    assert!(stdout.starts_with("prepared scene `namo-random`: estimated V_AP "), "{stdout}");
    let written = std::fs::read_to_string(&scene).unwrap();
    assert!(written.contains("(define (scene namo-random-prepared)"), "{written}");
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    // The file is formatted, checks, and is a start for `atamp run`.
    assert_eq!(atamp(&["fmt", "--check", scene.to_str().unwrap()]).status.code(), Some(0));
    let run = atamp(&["run", &namo(), "--scene", scene.to_str().unwrap(), "--task", "(reach b1)"]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    // Same seeds, same file.
    let again = dir.join("again.atamp");
    let output = prepare(&model, &again, &[]);
    assert_eq!(output.status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(&again).unwrap(), written);
    let bad = atamp(&["prepare", &namo(), "--model", model.to_str().unwrap(), "--cooling", "2"]);
    assert_eq!(bad.status.code(), Some(30));
    assert!(text(&bad.stderr).contains("error[atamp::prepare::options]"));
}

/// `--export-graphs` trains nothing and writes, for the PyTorch Geometric peer, every graph, the
/// split that training with the same seed holds out and the order pairs among its held-out
/// graphs: the model trained with that seed has, on the exported held-out graphs, the held-out
/// error its record says.
#[test]
fn the_export_holds_the_split_that_training_draws() {
    let dir = scratch("export");
    let (json, model) = (dir.join("graphs.json"), dir.join("namo.safetensors"));
    let (data, domain) = (dataset().display().to_string(), namo());
    let output = atamp(&[
        "train",
        &data,
        "--domain",
        &domain,
        "--epochs",
        "3",
        "--seed",
        "1",
        "--export-graphs",
        json.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", text(&output.stderr));
    assert!(text(&output.stdout).contains("24 graphs, 22 trained on, 2 held out, 10000 order pairs"));
    let export: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let indices = |key: &str| -> Vec<usize> {
        export["split"][key].as_array().unwrap().iter().map(|i| i.as_u64().unwrap() as usize).collect()
    };
    let (train_indices, held_out) = (indices("train"), indices("held_out"));
    assert_eq!(
        atamp_estimator::Split::of_training(24, 0.1, 1),
        atamp_estimator::Split { train: train_indices, held_out: held_out.clone() }
    );
    let pairs = export["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 10_000);
    assert!(pairs.iter().all(|pair| pair
        .as_array()
        .unwrap()
        .iter()
        .all(|i| held_out.contains(&(i.as_u64().unwrap() as usize)))));

    assert_eq!(train(&model, "1", &[]).status.code(), Some(0));
    let estimator = atamp_estimator::CompiledEstimator::load(
        &model,
        &atamp_estimator::read_header(&model).unwrap().signature,
    )
    .unwrap();
    let graph = |index: usize| {
        let g = &export["graphs"][index];
        let floats = |rows: &serde_json::Value| -> Vec<f32> {
            rows.as_array()
                .unwrap()
                .iter()
                .flat_map(|row| row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap() as f32))
                .collect()
        };
        let edge_row =
            |k: usize| g["edge_index"][k].as_array().unwrap().iter().map(|v| v.as_i64().unwrap()).collect();
        let label = g["label"].as_f64().unwrap();
        (
            atamp_estimator::Graph::new(
                10,
                floats(&g["nodes"]),
                2,
                [edge_row(0), edge_row(1)],
                floats(&g["edge_features"]),
                label,
            )
            .unwrap(),
            label,
        )
    };
    let mae = held_out
        .iter()
        .map(|&i| {
            let (g, label) = graph(i);
            (estimator.predict(&g).unwrap() - label).abs()
        })
        .sum::<f64>()
        / held_out.len() as f64;
    let recorded = estimator.training().unwrap().report.held_out.unwrap().mae;
    assert!((mae - recorded).abs() <= 1e-4 * recorded.max(1.0), "{mae} ≠ {recorded}");
}
