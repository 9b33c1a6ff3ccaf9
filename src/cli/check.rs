//! `atamp check FILE…`: parse every file, link problems to their domains, report everything.

use std::path::PathBuf;

use super::error::CommandError;
use super::exit;
use super::inputs;
use super::output::{Format, Reporter};
use super::read::InputArguments;
use super::sources::FileSources;

/// Arguments of `atamp check`.
#[derive(clap::Args)]
pub struct CheckArguments {
    /// Files or folders to check; a domain and its problems may be given together.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// How to show diagnostics.
    #[arg(long, value_enum, default_value_t = Format::Human)]
    pub format: Format,
    /// Print an intermediate form on stdout when the files check cleanly: `ir`, the typed IR as RON.
    #[arg(long, value_enum)]
    pub emit: Option<Emit>,
    /// Ground every problem and print its ground facts, operators, axioms and grounding time.
    #[arg(long)]
    pub stats: bool,
    /// The largest file read.
    #[command(flatten)]
    pub input: InputArguments,
}

/// What `--emit` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Emit {
    /// The typed IR, as RON (see the book's IR reference).
    Ir,
}

/// Runs `atamp check`, returning the exit code.
pub fn run(arguments: &CheckArguments) -> Result<i32, CommandError> {
    let mut reporter = Reporter::new(arguments.format);
    let mut sources = FileSources::new(arguments.input.limit());
    let mut files = 0usize;
    let mut programs = Vec::new();
    for unit in inputs::units(&arguments.paths) {
        files += unit.len();
        let (_, compiled) = sources.compile_unit(&unit, &mut reporter);
        programs.push(compiled.program);
    }
    if reporter.errors == 0 {
        for program in &programs {
            if arguments.emit == Some(Emit::Ir) {
                let config = ron::ser::PrettyConfig::new().struct_names(true);
                match ron::ser::to_string_pretty(program, config) {
                    Ok(text) => println!("{text}"),
                    Err(error) => {
                        let message = format!("cannot write the IR: {error}");
                        return Err(CommandError::internal("atamp::io::emit", message, exit::INTERNAL));
                    }
                }
            }
            if arguments.stats {
                print_stats(program);
            }
        }
    }
    reporter.finish(files);
    Ok(if reporter.errors > 0 { exit::BAD_INPUT } else { exit::SUCCESS })
}

/// Grounds every problem and prints one line of figures for each, then its finite-domain
/// variables ([`atamp_compiler::fdr`]) with their sizes, and the landmarks the `lama-first`
/// search would use.
fn print_stats(program: &atamp_compiler::ir::Program) {
    for problem in &program.problems {
        let domain = &program.domains[problem.domain as usize];
        let start = std::time::Instant::now();
        let task = atamp_compiler::ground::ground(domain, problem);
        let elapsed = start.elapsed();
        println!(
            "{}/{}: {} facts, {} operators, {} axioms, grounded in {:.2} ms{}",
            domain.name,
            problem.name,
            task.facts.len(),
            task.operators.len(),
            task.axioms.len(),
            elapsed.as_secs_f64() * 1e3,
            if task.goal_relaxed_reachable { "" } else { " (goal unreachable: unsolvable)" }
        );
        let fdr = &task.finite_domain;
        let sizes: Vec<usize> = fdr.variables.iter().map(|v| v.size()).collect();
        println!(
            "  {} ({} the goal depends on) from {} of {}; sizes {}",
            counted(fdr.variables.len(), "variable"),
            fdr.relevant_count(),
            counted(fdr.groups.len(), "mutex group"),
            counted(fdr.invariants, "invariant"),
            run_lengths(&sizes)
        );
        let landmarks = atamp_search::heuristic::landmarks::LandmarkGraph::generate(&task, &task.initial);
        let orderings = landmarks.ordering_counts();
        println!(
            "  {} (lama-first's generator) and {}: {} greedy-necessary, {} natural, {} reasonable{}",
            counted(landmarks.landmarks.len(), "landmark"),
            counted(orderings.total(), "ordering"),
            orderings.greedy_necessary,
            orderings.natural,
            orderings.reasonable,
            if landmarks.truncated { ", stopped at its work limit" } else { "" }
        );
    }
}

/// `1 invariant`, `3 invariants`.
fn counted(count: usize, noun: &str) -> String {
    match count {
        1 => format!("1 {noun}"),
        _ => format!("{count} {noun}s"),
    }
}

/// Sizes as runs: `5 3×4 2×2` for 5 3 3 3 3 2 2.
fn run_lengths(sizes: &[usize]) -> String {
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for size in sizes {
        match runs.last_mut() {
            Some((last, count)) if last == size => *count += 1,
            _ => runs.push((*size, 1)),
        }
    }
    let words: Vec<String> = runs
        .iter()
        .map(|(size, count)| match count {
            1 => size.to_string(),
            _ => format!("{size}×{count}"),
        })
        .collect();
    match words.is_empty() {
        true => "(none)".to_string(),
        false => words.join(" "),
    }
}
