//! `atamp validate DOMAIN PLAN.ron`: a plan file of `atamp run`, re-checked from nothing but the
//! domain and the file. The scene it records (its file, name and seed) is built again, the first
//! task must start where that scene starts and each later one where the one before ended, and
//! every task's plan is replayed symbolically and geometrically by the validator `run` itself
//! uses before printing a plan: every motion at a fine resolution, every sample re-certified,
//! every cost recomputed.

use std::path::{Path, PathBuf};

use atamp_tamp::generate::start;
use atamp_tamp::plan_file::PlanFile;
use atamp_tamp::state::NamedValue;
use atamp_tamp::validate::validate_solved;
use atamp_tamp::{Model, Options, Planner};

use super::error::{fail, CommandError};
use super::exit;
use super::read::{read_text, InputLimit};
use super::scene::{SceneArguments, SceneCodes};

/// How far a recorded coordinate may be from the one rebuilt: the file holds shortest round-trip
/// decimals, so only rounding of the last bit is allowed for.
const TOLERANCE: f64 = 1e-9;

/// Validates the plan file `plan` against `domain`, returning the exit code.
pub fn run(domain: &Path, plan: &Path, limit: InputLimit) -> Result<i32, CommandError> {
    let name = plan.display().to_string();
    let text = read_text(plan, limit).map_err(|error| error.command_error(plan))?;
    let file = PlanFile::from_ron(&text).map_err(|error| {
        fail(
            "atamp::validate::plan_file",
            format!("{name} is not a plan file this atamp reads: {error}"),
            "give a `.ron` file that `atamp run --plan-file` wrote",
        )
    })?;
    let scene = SceneArguments {
        scene: file.scene_file.as_deref().map(|recorded| scene_path(recorded, plan)),
        scene_name: Some(file.scene.clone()),
        scene_seed: file.scene_seed.unwrap_or(0),
    };
    let codes =
        SceneCodes { no_scene: "atamp::validate::no_scene", unknown_scene: "atamp::validate::no_scene" };
    let (program, scene_index) = scene.compile(domain, codes, limit)?;
    let model = Model::new(&program, scene_index)
        .map_err(|error| fail("atamp::run::model", &error, "check the domain with `atamp check`"))?;
    if model.domain.name != file.domain {
        return Err(fail(
            "atamp::validate::other_domain",
            format!("{name} holds plans of domain `{}`, not of `{}`", file.domain, model.domain.name),
            "give the domain the plans were made in",
        ));
    }
    let options = Options::default();
    let settings = options.settings.clone();
    let mut situation = start(&model, scene.scene_seed, &settings)
        .map_err(|error| fail("atamp::run::model", &error, "check the domain with `atamp check`"))?;
    let mut planner = Planner::new(&model, options)
        .map_err(|error| fail("atamp::run::model", &error, "check the domain"))?;
    let mut total = 0.0;
    for (index, task) in file.tasks.iter().enumerate() {
        let invalid = |problem: String| {
            eprintln!("{name}: error[atamp::plan::invalid]: task {} `{}`: {problem}", index + 1, task.task);
            Ok(exit::INVALID_PLAN)
        };
        let here = situation.state.named(&model);
        if let Some(difference) = first_difference(&here, &task.start) {
            let from = if index == 0 { "the scene starts" } else { "the task before ended" };
            return invalid(format!("it does not start where {from}: {difference}"));
        }
        let tamp_plan = match task.plan(&model) {
            Ok(plan) => plan,
            Err(error) => return invalid(format!("its states do not fit the domain: {error}")),
        };
        if let Err(problem) = validate_solved(&mut planner, &tamp_plan) {
            return invalid(problem);
        }
        total += task.cost;
        situation = atamp_tamp::Situation::new(&model, tamp_plan.end.clone(), &settings)
            .map_err(|error| fail("atamp::run::model", &error, "check the domain with `atamp check`"))?;
    }
    let count = file.tasks.len();
    println!(
        "plan file valid: {count} task{}, cost {total:.2} in all, scene `{}`",
        if count == 1 { "" } else { "s" },
        file.scene
    );
    Ok(exit::SUCCESS)
}

/// Where the recorded scene file is: as recorded (relative to the folder `validate` runs in, as
/// it was to the one `run` ran in), else beside the plan file.
fn scene_path(recorded: &str, plan: &Path) -> PathBuf {
    let as_recorded = PathBuf::from(recorded);
    if as_recorded.exists() {
        return as_recorded;
    }
    let beside = plan.parent().map(|folder| folder.join(as_recorded.file_name().unwrap_or_default()));
    beside.filter(|p| p.exists()).unwrap_or(as_recorded)
}

/// The first value that differs between two named states, in words.
fn first_difference(here: &[NamedValue], recorded: &[NamedValue]) -> Option<String> {
    let key = |v: &NamedValue| format!("({} {})", v.function, v.arguments.join(" "));
    for value in here {
        let Some(other) =
            recorded.iter().find(|r| r.function == value.function && r.arguments == value.arguments)
        else {
            return Some(format!("the file has no value of `{}`", key(value)));
        };
        let same = value.value.len() == other.value.len()
            && value
                .value
                .iter()
                .zip(&other.value)
                .all(|(a, b)| (a - b).abs() <= TOLERANCE * a.abs().max(1.0));
        if !same {
            return Some(format!(
                "`{}` is {:?} there, {:?} in the file",
                key(value),
                value.value,
                other.value
            ));
        }
    }
    (recorded.len() != here.len())
        .then(|| "the file holds values of bodies the scene does not have".to_string())
}
