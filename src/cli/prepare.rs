//! `atamp prepare DOMAIN --model M`: the paper's Algorithm 2. Anneals the domain's scene (random
//! from `--scene-seed`, or a `--scene` file) towards a state of low estimated anticipatory cost,
//! then writes it as a scene file that `atamp run --scene` starts from, and draws it.

use std::path::PathBuf;

use atamp_tamp::generate::start;
use atamp_tamp::prepare::{prepare, scene_text, AnnealOptions};
use atamp_tamp::render::render_states;
use atamp_tamp::{Model, Options, Situation, TampError};

use atamp_experiment::estimator::Anticipation;

use super::error::{fail, CommandError};
use super::exit;
use super::read::{check_input, InputArguments};
use super::scene::{SceneArguments, SceneCodes};
use super::values;

/// Arguments of `atamp prepare`.
#[derive(clap::Args)]
pub struct PrepareArguments {
    /// The domain: a folder holding `FOLDER-NAME.atamp`, or an `.atamp` file.
    pub domain: PathBuf,
    /// The model file (`atamp train`) whose estimate is minimised.
    #[arg(long)]
    pub model: PathBuf,
    /// Annealing iterations.
    #[arg(long, default_value_t = AnnealOptions::default().iterations)]
    pub iterations: usize,
    /// Which scene to prepare.
    #[command(flatten)]
    pub scene: SceneArguments,
    /// Seed of the annealing.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The first iteration's temperature.
    #[arg(long, default_value_t = AnnealOptions::default().initial_temperature)]
    pub temperature: f64,
    /// The temperature's factor per iteration.
    #[arg(long, default_value_t = AnnealOptions::default().cooling)]
    pub cooling: f64,
    /// The largest move of a body per proposal, along each axis (m).
    #[arg(long, default_value_t = AnnealOptions::default().step)]
    pub step: f64,
    /// Write the prepared state here, as a scene file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw the scene before and after as SVG here (a path ending in `.svg`).
    #[arg(long, value_name = "FILE.svg", value_parser = values::svg_path)]
    pub render: Option<PathBuf>,
    /// The featurisation the model was trained with, when the domain has several.
    #[arg(long)]
    pub features: Option<String>,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

fn model_error(error: TampError) -> CommandError {
    fail(
        "atamp::prepare::model",
        &error,
        error.help().unwrap_or("check the domain and scene with `atamp check`"),
    )
}

/// Runs `atamp prepare`, returning the exit code.
pub fn run(arguments: &PrepareArguments) -> Result<i32, CommandError> {
    let numbers_ok = arguments.temperature.is_finite()
        && arguments.temperature >= 0.0
        && arguments.cooling > 0.0
        && arguments.cooling <= 1.0
        && arguments.step > 0.0
        && arguments.step.is_finite();
    if !numbers_ok {
        return Err(fail(
            "atamp::prepare::options",
            "`--temperature` must be ≥ 0, `--cooling` in (0, 1] and `--step` > 0",
            "the defaults are --temperature 1000 --cooling 0.95 --step 0.5",
        ));
    }
    let codes =
        SceneCodes { no_scene: "atamp::prepare::no_scene", unknown_scene: "atamp::prepare::unknown_scene" };
    // The estimator reads the model file itself: refuse a device or a pipe before it does.
    check_input(&arguments.model, arguments.input.limit())
        .map_err(|error| error.command_error(&arguments.model))?;
    let (program, scene) = arguments.scene.compile(&arguments.domain, codes, arguments.input.limit())?;
    let model = Model::new(&program, scene).map_err(model_error)?;
    let settings = Options::default().settings;
    let generated = !model.scene.placements.is_empty();
    let start = start(&model, arguments.scene.scene_seed, &settings).map_err(model_error)?;
    let anticipation = Anticipation::load(&program, &model, &arguments.model, arguments.features.as_deref())
        .map_err(|error| {
            fail(
                "atamp::prepare::model_file",
                &error,
                error.help().unwrap_or("give a model file `atamp train` wrote"),
            )
        })?;
    let options = AnnealOptions {
        iterations: arguments.iterations,
        initial_temperature: arguments.temperature,
        cooling: arguments.cooling,
        step: arguments.step,
        ..AnnealOptions::default()
    };
    let mut estimate =
        |situation: &Situation| -> Result<f64, TampError> { anticipation.estimate_one(&model, situation) };
    let prepared = prepare(&model, &start, &options, arguments.seed, &mut estimate).map_err(model_error)?;
    println!(
        "prepared scene `{}`: estimated V_AP {:.2} → {:.2} in {} iterations ({} moves accepted)",
        model.scene.name, prepared.start_value, prepared.value, options.iterations, prepared.accepted
    );
    let origin =
        if generated { format!(" (scene seed {})", arguments.scene.scene_seed) } else { String::new() };
    let comment = vec![
        format!(
            "Prepared by atamp prepare from scene `{}`{origin}, seed {}, {} iterations:",
            model.scene.name, arguments.seed, options.iterations
        ),
        format!("estimated V_AP {:.2} -> {:.2}.", prepared.start_value, prepared.value),
    ];
    if let Some(path) = &arguments.out {
        let text = scene_text(&model, &prepared.state, &format!("{}-prepared", model.scene.name), &comment);
        let text = atamp_lang::fmt::format(&text).unwrap_or(text);
        write(path, &text)?;
    }
    if let Some(path) = &arguments.render {
        let caption =
            format!("prepared: estimated V_AP {:.2} -> {:.2}", prepared.start_value, prepared.value);
        let svg = render_states(&model, &start.state, &prepared.state, &[], &caption);
        write(path, &svg)?;
    }
    Ok(exit::SUCCESS)
}

/// Writes an output whole (to a temporary name, then renamed): a prepare killed at any point
/// leaves the file as it was or complete, never half written.
fn write(path: &std::path::Path, text: &str) -> Result<(), CommandError> {
    atamp_experiment::store::write_atomically(path, text)
        .map_err(|message| fail("atamp::prepare::write", message, "check the folder exists and is writable"))
}
