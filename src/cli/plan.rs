//! `atamp plan DOMAIN PROBLEM`: compile, ground, search (the `--search` string, `lama-first` by
//! default), validate the plan with the independent validator, and write it in IPC format;
//! statistics go to stderr, or as one JSON document to stdout with `--format json`.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use atamp_search::{Exceeded, Limits, Outcome, Plan, SearchSpec, Statistics};

use super::error::{fail, CommandError, Snippet};
use super::exit;
use super::read::InputArguments;
use super::task::{load_task, LoadedTask};
use super::values::{self, TimeLimit};

/// The search when `--search` is not given.
pub const DEFAULT_SEARCH: &str = "lama-first";

/// How `atamp plan` reports.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum PlanFormat {
    /// The plan on stdout (or in `--plan-file`), statistics on stderr.
    #[default]
    Human,
    /// One JSON document on stdout: status, plan, cost and statistics.
    Json,
}

/// Arguments of `atamp plan`.
#[derive(clap::Args)]
pub struct PlanArguments {
    /// The domain file (or one file holding the domain and one problem of it).
    #[arg(required_unless_present = "help_search")]
    pub domain: Option<PathBuf>,
    /// The problem file; left out when the domain file holds the problem too.
    pub problem: Option<PathBuf>,
    /// The search: a component expression such as `astar(lmcut())` or an alias.
    #[arg(long, default_value = DEFAULT_SEARCH)]
    pub search: String,
    /// List every search engine, heuristic and alias with its options, and exit.
    #[arg(long)]
    pub help_search: bool,
    /// Write the plan here instead of to stdout.
    #[arg(long)]
    pub plan_file: Option<PathBuf>,
    /// Give up after this many seconds (grounding included): a positive number, or `inf` (as any
    /// limit above 1e9 s) for none.
    #[arg(
        long,
        value_name = "SECONDS",
        default_value = "1800",
        value_parser = values::time_limit,
        allow_negative_numbers = true
    )]
    pub time_limit: TimeLimit,
    /// Give up when the process's resident memory passes this many megabytes.
    #[arg(long)]
    pub memory_limit: Option<u64>,
    /// How to report: `human`, or `json` for tools.
    #[arg(long, value_enum, default_value_t)]
    pub format: PlanFormat,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

/// What one run measured, for the report.
struct Report<'a> {
    status: &'static str,
    code: i32,
    spec: &'a SearchSpec,
    facts: usize,
    operators: usize,
    grounding: Duration,
    search: Duration,
    statistics: &'a Statistics,
    plan: Option<(&'a Plan, Vec<String>)>,
}

/// Runs `atamp plan`, returning the exit code.
pub fn run(arguments: &PlanArguments) -> Result<i32, CommandError> {
    if arguments.help_search {
        print!("{}", atamp_search::describe_components());
        return Ok(exit::SUCCESS);
    }
    let Some(domain) = &arguments.domain else {
        return Ok(exit::BAD_INPUT);
    };
    let problem = arguments.problem.as_deref();
    let spec =
        atamp_search::parse_search(&arguments.search).map_err(|e| search_error(&arguments.search, &e))?;
    let start = Instant::now();
    let LoadedTask { task, domain: lifted_domain, problem: lifted_problem } =
        load_task(domain, problem, arguments.input.limit())?;
    check_costs(&task)?;
    let grounded = start.elapsed();
    let mut report = Report {
        status: "unsolvable",
        code: exit::UNSOLVABLE,
        spec: &spec,
        facts: task.facts.len(),
        operators: task.operators.len(),
        grounding: grounded,
        search: Duration::ZERO,
        statistics: &Statistics::default(),
        plan: None,
    };
    if !task.goal_relaxed_reachable {
        return Ok(finish(
            arguments,
            &report,
            "unsolvable: the goal cannot be reached even ignoring deletes",
        ));
    }
    // The limit covers the whole run: grounding has already used part of it.
    let time = arguments.time_limit.duration().saturating_sub(start.elapsed());
    let limits = Limits {
        deadline: Instant::now() + time,
        memory_bytes: arguments.memory_limit.map(|mb| mb.saturating_mul(1 << 20)),
    };
    let (outcome, statistics) = atamp_search::run(&task, &spec, &limits);
    report.search = start.elapsed() - grounded;
    report.statistics = &statistics;
    let plan = match outcome {
        Outcome::Solved(plan) => plan,
        Outcome::Unsolvable => {
            report.code = exit::SEARCH_EXHAUSTED;
            return Ok(finish(arguments, &report, "unsolvable: every reachable state was expanded"));
        }
        Outcome::Limit(Exceeded::Time) => {
            (report.status, report.code) = ("time-limit", exit::TIME_LIMIT);
            let message = format!("time limit of {} s reached", arguments.time_limit);
            return Ok(finish(arguments, &report, &message));
        }
        Outcome::Limit(Exceeded::Memory) => {
            (report.status, report.code) = ("memory-limit", exit::MEMORY_LIMIT);
            let message = format!("memory limit of {} MB reached", arguments.memory_limit.unwrap_or(0));
            return Ok(finish(arguments, &report, &message));
        }
    };
    let text = plan.ipc_text(&task);
    // Every plan is validated, by code independent of the search, before it is printed.
    if let Err(problem) =
        atamp_validate::validate_found(&task, (&lifted_domain, &lifted_problem), &text, plan.cost)
    {
        return Err(CommandError::internal(
            "atamp::plan::invalid",
            format!("internal: the plan found does not validate: {problem}"),
            exit::INTERNAL_INVALID_PLAN,
        ));
    }
    if let Some(path) = &arguments.plan_file {
        if let Err(error) = std::fs::write(path, &text) {
            let message = format!("cannot write {}: {error}", path.display());
            return Err(CommandError::internal("atamp::io::unwritable", message, exit::INTERNAL));
        }
    } else if arguments.format == PlanFormat::Human {
        print!("{text}");
    }
    let names = plan.operators.iter().map(|o| task.operators[*o as usize].name.clone()).collect();
    (report.status, report.code, report.plan) = ("solved", exit::SUCCESS, Some((&plan, names)));
    let steps = plan.operators.len();
    let message = format!("solved: {steps} step{}, cost {}", if steps == 1 { "" } else { "s" }, plan.cost);
    Ok(finish(arguments, &report, &message))
}

/// A bad `--search` string, shown with the offending span underlined.
/// Refuses a task with an operator whose cost is negative or not a finite number: search would
/// return plans of cost −3, `NaN` or `inf` (a cost a user's function values or `(/ 1 0)` give).
fn check_costs(task: &atamp_compiler::ground::GroundTask) -> Result<(), CommandError> {
    let Some(operator) = task.operators.iter().find(|o| !o.cost.is_finite() || o.cost < 0.0) else {
        return Ok(());
    };
    Err(fail(
        "atamp::plan::bad_cost",
        format!("`{}` costs {}: a cost must be a finite number, zero or more", operator.name, operator.cost),
        "check the action's cost expression and the initial values of the functions it reads",
    ))
}

pub fn search_error(text: &str, error: &atamp_search::SpecError) -> CommandError {
    CommandError::bad_input(error.code, &error.message, &error.help).about(Snippet {
        origin: "--search".into(),
        text: text.to_owned(),
        span: error.span.clone(),
    })
}

/// Writes the statistics and the outcome, and returns the exit code.
fn finish(arguments: &PlanArguments, report: &Report<'_>, message: &str) -> i32 {
    let statistics = report.statistics;
    match arguments.format {
        PlanFormat::Human => {
            eprintln!(
                "facts {}, operators {}, grounding {:.3} s; expanded {}, generated {}, evaluated {}, \
                 search {:.3} s",
                report.facts,
                report.operators,
                report.grounding.as_secs_f64(),
                statistics.expanded,
                statistics.generated,
                statistics.evaluated,
                report.search.as_secs_f64()
            );
            eprintln!("{message}");
        }
        PlanFormat::Json => {
            let document = serde_json::json!({
                "status": report.status,
                "exit_code": report.code,
                "search": report.spec.text,
                "cost": report.plan.as_ref().map(|(plan, _)| plan.cost),
                "plan": report.plan.as_ref().map(|(_, names)| names),
                "statistics": {
                    "facts": report.facts,
                    "operators": report.operators,
                    "expanded": statistics.expanded,
                    "generated": statistics.generated,
                    "evaluated": statistics.evaluated,
                    "dead_ends": statistics.dead_ends,
                    "reopened": statistics.reopened,
                    "grounding_seconds": report.grounding.as_secs_f64(),
                    "search_seconds": report.search.as_secs_f64(),
                    "peak_resident_bytes": atamp_search::limits::resident_bytes(),
                },
            });
            println!("{document:#}");
        }
    }
    report.code
}
