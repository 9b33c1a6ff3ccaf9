//! `atamp check FILE…`: parse every file, link problems to their domains, report everything.

use std::path::PathBuf;

use atamp_compiler::FileId;
use atamp_lang::report::SourceFile;

use super::exit;
use super::inputs;
use super::output::{Format, Reporter};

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
}

/// What `--emit` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Emit {
    /// The typed IR, as RON (see the book's IR reference).
    Ir,
}

/// Runs `atamp check`, returning the exit code.
pub fn run(arguments: &CheckArguments) -> i32 {
    let files = inputs::expand(&arguments.paths);
    let mut reporter = Reporter::new(arguments.format);
    let mut sources = Vec::new();
    for path in &files {
        let name = path.display().to_string();
        match std::fs::read(path) {
            Ok(bytes) => {
                let parsed = atamp_lang::parse_bytes(&bytes);
                sources.push((name, bytes, parsed));
            }
            Err(error) => reporter.unreadable(&name, &error),
        }
    }
    let parsed: Vec<_> = sources.iter().enumerate().map(|(i, (_, _, p))| (FileId(i), &p.file)).collect();
    // Definitions that did not parse are missing from the trees, and checking the rest would
    // report them as unknown names: type checking runs once every file parses.
    let any_parse_error = sources.iter().any(|(_, _, p)| p.has_errors());
    let checked = (!any_parse_error).then(|| atamp_compiler::check_files(&parsed));
    let compile_errors = checked.as_ref().map(|c| c.errors.as_slice()).unwrap_or_default();
    for (index, (name, bytes, parsed)) in sources.iter().enumerate() {
        let file = SourceFile::new(name, bytes);
        for error in &parsed.errors {
            reporter.report(error, &file);
        }
        for error in compile_errors.iter().filter(|e| e.file == FileId(index)) {
            reporter.report(error, &file);
        }
    }
    if reporter.errors == 0 {
        if let (Some(Emit::Ir), Some(checked)) = (arguments.emit, &checked) {
            let config = ron::ser::PrettyConfig::new().struct_names(true);
            match ron::ser::to_string_pretty(&checked.program, config) {
                Ok(text) => println!("{text}"),
                Err(error) => {
                    eprintln!("error[atamp::io::emit]: cannot write the IR: {error}");
                    return exit::INTERNAL;
                }
            }
        }
    }
    if reporter.errors == 0 && arguments.stats {
        if let Some(checked) = &checked {
            print_stats(&checked.program);
        }
    }
    reporter.finish(files.len());
    if reporter.errors > 0 {
        exit::BAD_INPUT
    } else {
        exit::SUCCESS
    }
}

/// Grounds every problem and prints one line of figures for each.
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
    }
}
