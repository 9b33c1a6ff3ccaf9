//! What `atamp eval` writes from its trials: the table it prints, `results.ron` (the summary),
//! `results.csv` (every trial's average cost per planner), the plot, and the Markdown report
//! whose first table is one row per planner: name, atamp's average cost per task, the paper's.
//! Everything here is a function of the trials, the stage times and the experiment file, so the
//! committed report can be regenerated and compared (`atamp eval --report-only`).

use std::fmt::Write;
use std::path::Path;

use crate::evaluate::{is_prepared, TrialRecord};
use crate::summary::{solved_average, PlannerSummary, Summary};
use serde::Serialize;

use crate::label_check::LabelCheck;
use crate::schema::{Blocking, Experiment, Moves, Paths, Pipeline};
use crate::store::StageTimes;

mod budget;
mod checks;
mod paper;

/// `results.ron`: the summary and what it was computed from.
#[derive(Serialize)]
pub struct Results<'a> {
    /// The experiment's title.
    pub title: &'a str,
    /// The pipeline's settings.
    pub pipeline: &'a Pipeline,
    /// Each planner over the trials.
    pub summary: &'a Summary,
    /// The wall time of each stage.
    pub stages: &'a StageTimes,
}

/// The table printed at the end of a run.
pub fn table(summary: &Summary, experiment: &Experiment) -> String {
    let mut text = format!(
        "{:<14} {:>9}  {:>17}  {:>9}  {:>8}  {:>6}\n",
        "planner", "cost/task", "95% interval", "vs Myopic", "no move", "paper"
    );
    for planner in &summary.planners {
        let reduction = summary
            .reduction(&planner.planner, "Myopic")
            .filter(|_| planner.planner != "Myopic")
            .map_or("-".to_string(), |r| format!("{:+.1}%", -100.0 * r));
        let _ = writeln!(
            text,
            "{:<14} {:>9.2}  {:>17}  {:>9}  {:>7.1}%  {:>6}",
            planner.planner,
            planner.cost.mean,
            format!("[{:.2}, {:.2}]", planner.cost.low, planner.cost.high),
            reduction,
            100.0 * planner.no_move_fraction,
            paper_value(experiment, &planner.planner)
        );
    }
    text
}

fn paper_value(experiment: &Experiment, planner: &str) -> String {
    experiment.paper.iter().find(|(name, _)| name == planner).map_or("-".to_string(), |(_, v)| format!("{v}"))
}

/// `results.csv`: one row per trial and planner.
pub fn csv(trials: &[&TrialRecord]) -> String {
    let mut text = String::from("trial,scene_seed,planner,average_cost,solved,tasks,moved_none\n");
    for trial in trials {
        for run in &trial.planners {
            let solved = run.costs.iter().flatten().count();
            let average = solved_average(run);
            let none_moved =
                run.costs.iter().zip(&run.moved).filter(|(c, m)| c.is_some() && **m == 0).count();
            let _ = writeln!(
                text,
                "{},{},{},{:.4},{},{},{}",
                trial.trial,
                trial.scene_seed,
                run.planner,
                average,
                solved,
                run.costs.len(),
                none_moved
            );
        }
    }
    text
}

/// What the Markdown report is written from.
pub struct Sources<'a> {
    /// The experiment file's contents.
    pub experiment: &'a Experiment,
    /// The experiment file, as given.
    pub file: &'a Path,
    /// Whether the quick pipeline ran.
    pub quick: bool,
    /// Where the domain, outputs and report are.
    pub paths: &'a Paths,
    /// The finished trials the summary is of.
    pub trials: &'a [&'a TrialRecord],
    /// Their summary.
    pub summary: &'a Summary,
    /// The stages' wall times.
    pub stages: &'a StageTimes,
    /// The plot, linked relative to the report.
    pub plot: &'a str,
    /// Trial 0's strip of states, linked relative to the report, where the experiment draws one.
    pub strip: Option<&'a str>,
    /// The label check's finding, if it ran.
    pub label_check: Option<&'a LabelCheck>,
    /// `validation.md` of the output folder, if there is one: what the domain's settings were
    /// chosen by (`make namo-validation` writes NAMO's).
    pub validation: Option<&'a str>,
    /// The estimator's table ([`crate::estimator_report::estimator_table`]).
    pub estimator: &'a str,
}

/// The Markdown report: the headline table, the intervals, the plot, the comparison with the
/// paper, the estimator's table, the checks of labels and estimates, the wall time and the
/// commands.
pub fn markdown(sources: &Sources<'_>) -> String {
    let Sources { experiment, file, quick, paths, summary, stages, plot, .. } = *sources;
    let pipeline = experiment.pipeline(quick);
    let mut text = format!("# {}\n\n", experiment.title);
    text.push_str("<!-- Written by `atamp eval`; regenerate with `atamp eval … --report-only`. -->\n\n");
    headline(&mut text, experiment, summary);
    intervals(&mut text, pipeline, summary, &experiment.moves);
    if let Some(blocking) = &experiment.blocking {
        blocking_table(&mut text, summary, blocking);
    }
    let _ = writeln!(text, "\n![Average cost of each task of the sequence, with 95% intervals]({plot})\n");
    if let Some(strip) = sources.strip {
        let _ = writeln!(
            text,
            "Trial 0, after each task ({}, one row each; items a task moved outlined in orange):\n\n![Trial 0's states after each task]({strip})\n",
            experiment.strip.join(" above ")
        );
    }
    paper::against_paper(&mut text, experiment, summary, sources.trials);
    let _ = writeln!(text, "## Estimator\n\n{}", sources.estimator);
    checks::exact_labels(&mut text, sources.trials);
    if let Some(check) = sources.label_check {
        checks::label_check(&mut text, check);
    }
    if !experiment.deviations.is_empty() {
        text.push_str("## Deviations from the paper's recipe\n\n");
        for deviation in &experiment.deviations {
            let _ = writeln!(text, "- {deviation}");
        }
        text.push('\n');
    }
    if let Some(validation) = sources.validation {
        let _ = write!(text, "## Choices made on validation scenes\n\n{}\n", validation.trim_end());
    }
    wall_time(&mut text, stages);
    budget::time_per_unit(&mut text, pipeline, stages);
    commands(&mut text, file, quick, paths, pipeline);
    text
}

/// `| planner | atamp | paper |`: each planner's average beside the paper's.
fn headline(text: &mut String, experiment: &Experiment, summary: &Summary) {
    text.push_str("| planner | atamp | paper |\n|---|---|---|\n");
    for planner in &summary.planners {
        let _ = writeln!(
            text,
            "| {} | {:.2} | {} |",
            planner.planner,
            planner.cost.mean,
            paper_value(experiment, &planner.planner)
        );
    }
}

/// What the averages are over, each planner's interval, reduction, moves (and the share of tasks
/// geometry alone demanded a move for) and failures, and the share of prepared states' tasks
/// that moved nothing.
fn intervals(text: &mut String, pipeline: &Pipeline, summary: &Summary, moves: &Moves) {
    let _ = write!(
        text,
        "\nAverage cost per task over {} trials of {} tasks, each task the choice among {} candidate plans; \
         Prep planners start from a state prepared by {} iterations of annealing, one per trial and shared by both.\n\n",
        summary.trials, pipeline.eval.tasks, pipeline.eval.candidates, pipeline.eval.iterations
    );
    // Where goals name the bodies plans move (loading items), the columns count the bodies
    // moved out of the way instead: a load moves its own items whatever it plans.
    let aside = summary.planners.iter().all(|p| p.no_aside_fraction.is_some());
    let way = if aside { " out of the way" } else { "" };
    let none_moved = |p: &PlannerSummary| match aside {
        true => p.no_aside_fraction.unwrap_or(p.no_move_fraction),
        false => p.no_move_fraction,
    };
    let _ = writeln!(
        text,
        "| planner | average cost per task | 95% interval | below Myopic (paired 95% interval) | tasks with no {} moved{way} | tasks whose plan moves {}{way} | tasks that need one (geometry) | tasks without a plan |\n|---|---|---|---|---|---|---|---|",
        moves.noun,
        moves.one()
    );
    for planner in &summary.planners {
        let reduction = planner.gain.map_or("—".to_string(), |gain| {
            format!("{:.1}% ({:.1} – {:.1}%)", 100.0 * gain.mean, 100.0 * gain.low, 100.0 * gain.high)
        });
        let needs = planner.needs_move_fraction.map_or("—".to_string(), |f| format!("{:.1}%", 100.0 * f));
        let none_moved = none_moved(planner);
        let _ = writeln!(
            text,
            "| {} | {:.2} | {:.2} – {:.2} | {} | {:.1}% | {:.1}% | {} | {} of {} |",
            planner.planner,
            planner.cost.mean,
            planner.cost.low,
            planner.cost.high,
            reduction,
            100.0 * none_moved,
            100.0 * (1.0 - none_moved),
            needs,
            planner.unsolved,
            planner.tasks
        );
    }
    let prepared: Vec<_> = summary.planners.iter().filter(|p| is_prepared(&p.planner)).collect();
    let solved_prepared: f64 = prepared.iter().map(|p| (p.tasks - p.unsolved) as f64 * none_moved(p)).sum();
    let all_prepared: usize = prepared.iter().map(|p| p.tasks - p.unsolved).sum();
    if all_prepared > 0 {
        let _ = writeln!(
            text,
            "\nFrom prepared states, {:.1}% of tasks were solved without moving {}{way} (both Prep planners' tasks).",
            100.0 * solved_prepared / all_prepared as f64,
            moves.one()
        );
    }
}

/// `| planner | <the measure's heading> |`: each planner's share of bodies left in another's way.
fn blocking_table(text: &mut String, summary: &Summary, blocking: &Blocking) {
    let _ = writeln!(text, "\n| planner | {} |\n|---|---|", blocking.heading);
    for planner in &summary.planners {
        let share = match planner.blocking {
            Some((_, 0)) | None => "—".to_string(),
            Some((blocked, counted)) => {
                format!("{:.1}% ({blocked} of {counted})", 100.0 * blocked as f64 / counted as f64)
            }
        };
        let _ = writeln!(text, "| {} | {share} |", planner.planner);
    }
    let _ = writeln!(
        text,
        "\nAfter every `{}` task: of the bodies for which `{}` holds, those for which `{}` holds with some `?y` of another type.",
        blocking.after, blocking.among, blocking.test
    );
}

/// Each stage's wall time, their sum, and the threads and cores they ran on.
fn wall_time(text: &mut String, stages: &StageTimes) {
    text.push_str("## Wall time\n\n| stage | seconds |\n|---|---|\n");
    let mut untimed = false;
    for (stage, seconds) in [
        ("datagen", stages.datagen_s),
        ("label check", stages.label_check_s),
        ("train", stages.train_s),
        ("eval", stages.eval_s),
    ] {
        // No time is recorded for a stage that did not run on this machine: one run in shards
        // on a cluster, or a label check the experiment does not ask for.
        match seconds > 0.0 {
            true => {
                let _ = writeln!(text, "| {stage} | {seconds:.0} |");
            }
            false => {
                untimed = true;
                let _ = writeln!(text, "| {stage} | — |");
            }
        }
    }
    let machine = match stages.cores {
        0 => String::new(),
        cores => format!(" of a {cores}-core machine"),
    };
    let _ = writeln!(
        text,
        "| all | {:.0} |\n\nOn {} worker threads{machine}.{}\n",
        stages.datagen_s + stages.label_check_s + stages.train_s + stages.eval_s,
        stages.threads,
        if untimed {
            " — marks a stage not timed here: run in shards on other machines, or not run."
        } else {
            ""
        }
    );
}

/// The command that reproduces the report, and the stage commands it amounts to.
fn commands(text: &mut String, file: &Path, quick: bool, paths: &Paths, pipeline: &Pipeline) {
    text.push_str("## Commands\n\n```sh\n");
    let _ = writeln!(text, "atamp eval {}{}", display(file), if quick { " --quick" } else { "" });
    text.push_str("```\n\nruns, resumably, the same as:\n\n```sh\n");
    let (d, t, e) = (&pipeline.datagen, &pipeline.train, &pipeline.eval);
    let domain = display(&paths.domain);
    let _ = writeln!(
        text,
        "atamp datagen {domain} --states {} --candidates {}{} --seed {} --out {}",
        d.states,
        d.candidates,
        match d.retries {
            0 => String::new(),
            retries => format!(" --retries {retries}"),
        },
        d.seed,
        display(&paths.data())
    );
    let _ = writeln!(
        text,
        "atamp train {} --domain {domain} --epochs {} --seed {} --out {}",
        display(&paths.data()),
        t.epochs,
        t.seed,
        display(&paths.model())
    );
    let _ = writeln!(
        text,
        "# then, for each trial t < {}, from the scene of seed {} + t, the four planners on one task sequence:\n\
         atamp prepare {domain} --model {} --iterations {} --scene-seed {}+t --out prepared.atamp\n\
         atamp run {domain} --sequence {} --candidates {} --scene-seed {}+t [--anticipatory {}]\n\
         atamp run {domain} --sequence {} --candidates {} --scene prepared.atamp [--anticipatory {}]",
        e.trials,
        e.scene_seed,
        display(&paths.model()),
        e.iterations,
        e.scene_seed,
        e.tasks,
        e.candidates,
        e.scene_seed,
        display(&paths.model()),
        e.tasks,
        e.candidates,
        display(&paths.model())
    );
    text.push_str("```\n\n(`atamp eval` derives each trial's sequence, decision and preparation seeds from the experiment's seed and the trial's index.)\n");
}

fn display(path: &Path) -> String {
    path.display().to_string()
}
