//! `atamp validate DOMAIN PROBLEM PLAN`: replay an IPC plan file on the ground task and on the
//! lifted domain; the two replays must agree. `atamp validate DOMAIN PLAN.ron`: a plan file of
//! `atamp run`, re-checked symbolically and geometrically (`validate_plans.rs`).

use std::path::PathBuf;

use super::error::CommandError;
use super::exit;
use super::read::{read_text, InputArguments};
use super::task::{load_task, LoadedTask};

/// Arguments of `atamp validate`.
#[derive(clap::Args)]
pub struct ValidateArguments {
    /// `DOMAIN PROBLEM PLAN` for a classical plan in IPC format, or `DOMAIN PLAN.ron` for a plan
    /// file of `atamp run --plan-file` (the domain a file or a folder, as for `run`).
    #[arg(num_args = 2..=3, required = true, value_name = "FILES")]
    pub files: Vec<PathBuf>,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

/// Runs `atamp validate`, returning the exit code.
pub fn run(arguments: &ValidateArguments) -> Result<i32, CommandError> {
    match arguments.files.as_slice() {
        [domain, problem, plan] => validate_ipc(domain, problem, plan, arguments.input),
        [domain, plan] if plan.extension().is_some_and(|e| e == "ron") => {
            super::validate_plans::run(domain, plan, arguments.input.limit())
        }
        _ => Err(CommandError::new(
            "atamp::validate::arguments",
            "`atamp validate` takes DOMAIN PROBLEM PLAN, or DOMAIN PLAN.ron",
            "give a classical plan with its domain and problem, or a `.ron` plan file of `atamp run` with its domain",
            exit::USAGE,
        )),
    }
}

/// Replays an IPC plan on the ground task and the lifted domain.
fn validate_ipc(
    domain: &std::path::Path,
    problem: &std::path::Path,
    plan: &std::path::Path,
    input: InputArguments,
) -> Result<i32, CommandError> {
    let LoadedTask { task, domain, problem } = load_task(domain, Some(problem), input.limit())?;
    let name = plan.display().to_string();
    let text = match read_text(plan, input.limit()) {
        Ok(text) => text,
        Err(error) => {
            eprintln!("{name}:1:1: error[{}]: {}", error.code(), error.message(&name));
            eprintln!("  help: {}", error.help());
            return Ok(exit::BAD_INPUT);
        }
    };
    let steps = match atamp_validate::parse_plan(&text) {
        Ok(steps) => steps,
        Err(error) => {
            eprintln!(
                "{name}:{}:1: error[atamp::plan::syntax]: expected `(ACTION ARG…)`, found `{}`",
                error.line, error.text
            );
            eprintln!("  help: a plan file has one `(action arg …)` a line, and `;` comments");
            return Ok(exit::INVALID_PLAN);
        }
    };
    let ground = atamp_validate::validate(&task, &steps);
    let lifted = atamp_validate::validate_lifted(&domain, &problem, &steps);
    let agree = match (&ground, &lifted) {
        (Ok(a), Ok(b)) => atamp_validate::costs_agree(b.cost, a.cost),
        (Err(_), Err(_)) => true,
        _ => false,
    };
    if !agree {
        return Err(CommandError::new(
            "atamp::plan::disagree",
            format!("internal: the ground replay says {ground:?}, the lifted one {lifted:?}"),
            "this is a bug in the grounder or a validator; please report it with the files",
            exit::INTERNAL,
        ));
    }
    Ok(match ground {
        Ok(valid) => {
            let plural = if valid.steps == 1 { "" } else { "s" };
            println!("plan valid: {} step{plural}, cost {}", valid.steps, valid.cost);
            exit::SUCCESS
        }
        Err(invalid) => {
            let (line, message) = match &invalid {
                atamp_validate::Invalid::UnknownStep { step } => (
                    step.line,
                    format!(
                        "`({})` is not an action of the problem (or its arguments are wrong)",
                        step.operator_name()
                    ),
                ),
                atamp_validate::Invalid::PreconditionFails { step, index, unmet } => (
                    step.line,
                    format!(
                        "step {index}, `({})`, is not applicable: {}",
                        step.operator_name(),
                        unmet_words(unmet, &task, &domain, &problem)
                    ),
                ),
                atamp_validate::Invalid::Continuous { step } => (
                    step.line,
                    format!(
                        "`({})` needs continuous values: validate it with refinement",
                        step.operator_name()
                    ),
                ),
                atamp_validate::Invalid::GoalNotReached => (
                    steps.last().map_or(1, |s| s.line),
                    "the goal does not hold after the last step".to_string(),
                ),
            };
            eprintln!("{name}:{line}:1: error[atamp::plan::invalid]: {message}");
            exit::INVALID_PLAN
        }
    })
}

/// The failing literals of a precondition, in words: "`(road a c)` does not hold".
fn unmet_words(
    unmet: &[(atamp_compiler::ground::FactId, bool)],
    task: &atamp_compiler::ground::GroundTask,
    domain: &atamp_compiler::ir::Domain,
    problem: &atamp_compiler::ir::Problem,
) -> String {
    let fact = |id: atamp_compiler::ground::FactId| {
        let Some(fact) = task.facts.get(id.0 as usize) else { return "?".to_string() };
        let mut text =
            domain.predicates.get(fact.predicate.0 as usize).map_or("?".into(), |p| p.name.clone());
        for argument in &fact.arguments {
            text.push(' ');
            text.push_str(problem.objects.get(argument.0 as usize).map_or("?", |o| o.name.as_str()));
        }
        format!("`({text})`")
    };
    let parts: Vec<String> =
        unmet
            .iter()
            .map(|(id, wanted)| {
                if *wanted {
                    format!("{} does not hold", fact(*id))
                } else {
                    format!("{} holds", fact(*id))
                }
            })
            .collect();
    if parts.is_empty() {
        "its precondition fails".to_string()
    } else {
        format!("its precondition fails: {}", parts.join(", "))
    }
}
