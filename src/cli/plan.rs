//! `atamp plan DOMAIN PROBLEM`: compile, ground, search (GBFS with h_FF), validate the plan with
//! the independent validator, and write it in IPC format.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use atamp_search::Outcome;

use super::exit;
use super::task::{load_task, LoadedTask};

/// Arguments of `atamp plan`.
#[derive(clap::Args)]
pub struct PlanArguments {
    /// The domain file.
    pub domain: PathBuf,
    /// The problem file.
    pub problem: PathBuf,
    /// Write the plan here instead of to stdout.
    #[arg(long)]
    pub plan_file: Option<PathBuf>,
    /// Give up after this many seconds (grounding included).
    #[arg(long, default_value_t = 1800.0)]
    pub time_limit: f64,
}

/// Runs `atamp plan`, returning the exit code.
pub fn run(arguments: &PlanArguments) -> i32 {
    let start = Instant::now();
    let LoadedTask { task, .. } = match load_task(&arguments.domain, &arguments.problem) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let grounded = start.elapsed();
    if !task.goal_relaxed_reachable {
        eprintln!("unsolvable: the goal cannot be reached even ignoring deletes");
        return exit::UNSOLVABLE;
    }
    // The limit covers the whole run: grounding has already used part of it.
    let limit = Duration::from_secs_f64(arguments.time_limit.max(0.0)).saturating_sub(start.elapsed());
    let (outcome, statistics) = atamp_search::greedy_best_first(&task, limit);
    eprintln!(
        "facts {}, operators {}, grounding {:.3} s; expanded {}, generated {}, evaluated {}, search {:.3} s",
        task.facts.len(),
        task.operators.len(),
        grounded.as_secs_f64(),
        statistics.expanded,
        statistics.generated,
        statistics.evaluated,
        (start.elapsed() - grounded).as_secs_f64()
    );
    let plan = match outcome {
        Outcome::Solved(plan) => plan,
        Outcome::Unsolvable => {
            eprintln!("unsolvable: every reachable state was expanded");
            return exit::SEARCH_EXHAUSTED;
        }
        Outcome::TimeLimit => {
            eprintln!("time limit of {} s reached", arguments.time_limit);
            return exit::TIME_LIMIT;
        }
    };
    let text = plan.ipc_text(&task);
    // Every plan is validated, by code independent of the search, before it is printed.
    let steps = match atamp_validate::parse_plan(&text) {
        Ok(steps) => steps,
        Err(error) => {
            eprintln!(
                "error[atamp::plan::invalid]: internal: the plan does not read back at line {}",
                error.line
            );
            return exit::INTERNAL_INVALID_PLAN;
        }
    };
    match atamp_validate::validate(&task, &steps) {
        Ok(valid) if valid.cost == plan.cost => {}
        other => {
            eprintln!("error[atamp::plan::invalid]: internal: the plan found does not validate: {other:?}");
            return exit::INTERNAL_INVALID_PLAN;
        }
    }
    eprintln!("solved: {} steps, cost {}", plan.operators.len(), plan.cost);
    match &arguments.plan_file {
        Some(path) => {
            if let Err(error) = std::fs::write(path, &text) {
                eprintln!("error[atamp::io::unwritable]: cannot write {}: {error}", path.display());
                return exit::INTERNAL;
            }
        }
        None => print!("{text}"),
    }
    exit::SUCCESS
}
