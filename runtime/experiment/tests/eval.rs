//! The evaluation pipeline as a library: with a model file in place it skips datagen and
//! training, runs the trials, gathers them, and writes results, plot and report; a second run
//! with another thread count gives the same bytes, and `check` finds a hand-edited report stale.

use std::path::{Path, PathBuf};

use atamp_experiment::eval::{Evaluation, Event, TrainRequest};
use atamp_experiment::schema::Experiment;
use atamp_experiment::{ErrorKind, ExperimentError};
use atamp_tamp::load::compile_text;

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

const NAMO: &str = include_str!("../../../domains/namo/namo.atamp");

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch(name: &str) -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("atamp-experiment-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// The NAMO experiment with a tiny quick pipeline writing into `out`, and the committed model
/// (trained with the quick pipeline's epochs and seed as far as `check_training` can tell: the
/// full pipeline's, which the tiny one copies).
fn tiny_experiment(out: &Path) -> Result<Experiment> {
    let file = root().join("domains/namo/experiment.ron");
    let mut experiment = Experiment::read(&file)?;
    let mut quick = experiment.full.clone();
    quick.out = out.display().to_string();
    quick.report = out.join("RESULTS.md").display().to_string();
    quick.eval.trials = 2;
    quick.eval.tasks = 2;
    quick.eval.candidates = 2;
    quick.eval.iterations = 30;
    quick.eval.exact_labels = 1;
    // The label check labels the dataset again, and these tests have no dataset: its own test
    // below makes one.
    quick.datagen.check = None;
    experiment.quick = quick;
    std::fs::copy(root().join("domains/namo/results/model.safetensors"), out.join("model.safetensors"))?;
    Ok(experiment)
}

fn no_trainer(_: &TrainRequest<'_>) -> std::result::Result<(), ExperimentError> {
    Err(ExperimentError::internal("atamp::eval::train", "the model file is there: nothing to train", "-"))
}

fn run(experiment: &Experiment, threads: usize) -> Result<String> {
    let file = root().join("domains/namo/experiment.ron");
    let paths = experiment.paths(&file, &experiment.quick, None);
    let evaluation = Evaluation { experiment, experiment_file: &file, quick: true, paths: &paths };
    let program = compile_text(&[("namo.atamp", NAMO)])?;
    let events = |_: Event| {};
    evaluation.run_stages(&program, threads, &no_trainer, &events)?;
    let outputs = evaluation.outputs(false)?;
    assert!(outputs.stale.is_empty());
    for planner in ["Myopic", "AntTAMP", "Prep+Myopic", "Prep+AntTAMP"] {
        assert!(outputs.table.contains(planner), "{}", outputs.table);
    }
    Ok(std::fs::read_to_string(paths.out.join("trials.ron"))?)
}

#[test]
fn trials_are_the_same_for_any_thread_count_and_the_report_is_checked() -> Result {
    let one = scratch("one")?;
    let two = scratch("two")?;
    let trials_one = run(&tiny_experiment(&one)?, 1)?;
    let trials_two = run(&tiny_experiment(&two)?, 2)?;
    assert_eq!(trials_one, trials_two);
    assert!(trials_one.contains("Prep+AntTAMP"), "{trials_one}");
    // Each task records whether geometry demanded a move: NAMO's targets are all planar.
    assert!(trials_one.contains("needs_move: [Some("), "{trials_one}");
    for file in ["results.ron", "results.csv", "cost-per-task.svg", "RESULTS.md"] {
        assert!(one.join(file).exists(), "{file}");
    }
    // Trial 0 labelled its start states exactly, and the report sets them beside the estimates.
    let report = std::fs::read_to_string(one.join("RESULTS.md"))?;
    assert!(report.contains("## Estimates and exact values\n\nIn 1 trials"), "{report}");
    assert!(trials_one.contains("exact: Some(("), "{trials_one}");
    // Each gain beside the paper's, said missed, inside or beaten, and the bounds the trials
    // measure: what prepared tasks cost moving nothing, how often Myopic moves first and last.
    assert!(report.contains("## Against the paper\n\n| planner | below Myopic"), "{report}");
    assert!(report.contains("| AntTAMP | ") && report.contains("interval"), "{report}");
    assert!(report.contains("Prepared tasks that move no block cost "), "{report}");
    assert!(report.contains("Myopic moves a block in "), "{report}");
    // A report edited by hand is stale; the trials rewrite it.
    let experiment = tiny_experiment(&one)?;
    let file = root().join("domains/namo/experiment.ron");
    let paths = experiment.paths(&file, &experiment.quick, None);
    std::fs::write(&paths.report, "edited by hand\n")?;
    let evaluation =
        Evaluation { experiment: &experiment, experiment_file: &file, quick: true, paths: &paths };
    assert_eq!(evaluation.outputs(true)?.stale, [paths.report.display().to_string()]);
    assert!(evaluation.outputs(false)?.stale.is_empty());
    assert!(evaluation.outputs(true)?.stale.is_empty());
    std::fs::remove_dir_all(&one)?;
    std::fs::remove_dir_all(&two)?;
    Ok(())
}

#[test]
fn a_results_folder_of_other_settings_is_refused_with_a_code() -> Result {
    let out = scratch("refused")?;
    let mut experiment = tiny_experiment(&out)?;
    experiment.quick.eval.trials = 1;
    run(&experiment, 1)?;
    experiment.quick.eval.seed = 9;
    let error = match run(&experiment, 1) {
        Err(error) => error,
        Ok(_) => return Err("other settings were accepted".into()),
    };
    let error = error.downcast::<ExperimentError>().map_err(|e| format!("{e}"))?;
    assert_eq!((error.code.as_str(), error.kind), ("atamp::eval::results", ErrorKind::BadInput));
    assert!(error.message.contains("seed: 0 ≠ 9") || error.message.contains("seed"), "{}", error.message);
    std::fs::remove_dir_all(&out)?;
    Ok(())
}

/// The label check labels the dataset's first states again with more candidates, from the same
/// seeds, and the report states the gap; a second run finds it done.
#[test]
fn the_label_check_compares_the_dataset_with_labels_made_as_decisions() -> Result {
    let out = scratch("label-check")?;
    let mut experiment = tiny_experiment(&out)?;
    experiment.quick.eval.trials = 1;
    experiment.quick.datagen.states = 4;
    experiment.quick.datagen.candidates = 1;
    experiment.quick.datagen.check =
        Some(atamp_experiment::schema::LabelCheckStage { states: 2, candidates: 3 });
    let program = compile_text(&[("namo.atamp", NAMO)])?;
    let model = atamp_experiment::datagen::generated_model(&program, "no_scene", "model")?;
    let spec = atamp_experiment::label::DatasetSpec {
        states: 4,
        part_size: 100,
        seed: experiment.quick.datagen.seed,
        candidates: 1,
        retries: 0,
        penalty: atamp_tamp::anticipate::DEFAULT_PENALTY,
    };
    atamp_experiment::datagen::generate(
        &model,
        &spec,
        atamp_experiment::datagen::Shard::ALL,
        &out.join("data"),
        1,
        &|| {},
    )?;
    run(&experiment, 1)?;
    let check = std::fs::read_to_string(out.join("label-check.ron"))?;
    assert!(check.contains("states: 2") && check.contains("check_candidates: 3"), "{check}");
    let report = std::fs::read_to_string(out.join("RESULTS.md"))?;
    assert!(
        report.contains(
            "## Labels as decisions\n\nThe dataset's first 2 states were labelled again with 3 candidates"
        ),
        "{report}"
    );
    // The first of the three candidates is the one candidate of the dataset: best of 3 is never dearer.
    let parsed: atamp_experiment::label_check::LabelCheck = ron::from_str(&check)?;
    assert!(parsed.check_mean <= parsed.dataset_mean + 1e-9, "{parsed:?}");
    run(&experiment, 1)?;
    assert_eq!(std::fs::read_to_string(out.join("label-check.ron"))?, check, "done once");
    std::fs::remove_dir_all(&out)?;
    Ok(())
}

/// Candidates that end in one state are estimated once, and get the estimate that state gets on
/// its own; a candidate ending elsewhere gets its own.
#[test]
fn candidates_ending_alike_share_one_estimate() -> Result {
    use atamp_experiment::estimator::Anticipation;
    use atamp_tamp::{Options, TampPlan};
    let program = compile_text(&[("namo.atamp", NAMO)])?;
    let model = atamp_experiment::datagen::generated_model(&program, "no_scene", "model")?;
    let path = root().join("domains/namo/results/model.safetensors");
    let anticipation = Anticipation::load(&program, &model, &path, None)?;
    let settings = Options::default().settings;
    let (here, there) = (
        atamp_tamp::generate::start(&model, 1, &settings)?,
        atamp_tamp::generate::start(&model, 2, &settings)?,
    );
    let plan = |end: &atamp_tamp::Situation| TampPlan {
        task: "(reach b1)".into(),
        steps: Vec::new(),
        cost: 0.0,
        skeletons: 1,
        route_variant: 0,
        start: here.state.clone(),
        end: end.state.clone(),
        deferred: Vec::new(),
    };
    let estimates = anticipation.estimate(&model, &[plan(&here), plan(&there), plan(&here)])?;
    assert_eq!(estimates[0], estimates[2]);
    assert_ne!(estimates[0], estimates[1]);
    assert_eq!(estimates[0], anticipation.estimate_one(&model, &here)?);
    assert_eq!(estimates[1], anticipation.estimate_one(&model, &there)?);
    Ok(())
}
