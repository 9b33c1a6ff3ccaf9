//! Loading a domain and a problem for the planning commands: compile both, report diagnostics,
//! ground the one problem.

use std::path::Path;

use atamp_compiler::ground::GroundTask;
use atamp_compiler::SourceProvider;
use atamp_lang::report::SourceFile;

use super::exit;
use super::output::{Format, Reporter};
use super::sources::FileSources;

/// A grounded problem.
pub struct LoadedTask {
    /// The ground task.
    pub task: GroundTask,
}

/// Compiles `domain` and `problem` and grounds the problem; on bad input, reports it and returns
/// the exit code.
pub fn load_task(domain: &Path, problem: &Path) -> Result<LoadedTask, i32> {
    let mut reporter = Reporter::new(Format::Human);
    let mut sources = FileSources::default();
    let mut roots = Vec::new();
    for path in [domain, problem] {
        let name = path.display().to_string();
        match std::fs::read(path) {
            Ok(bytes) => roots.push(sources.add(name, path.to_path_buf(), bytes)),
            Err(error) => reporter.unreadable(&name, &error),
        }
    }
    if roots.len() < 2 {
        return Err(exit::BAD_INPUT);
    }
    let compiled = atamp_compiler::compile(&roots, &mut sources);
    for diagnostic in &compiled.diagnostics {
        let file = diagnostic.file();
        let source = SourceFile::new(sources.name(file), sources.bytes(file));
        reporter.report(diagnostic.as_miette(), &source);
    }
    if reporter.errors > 0 {
        return Err(exit::BAD_INPUT);
    }
    let program = &compiled.program;
    let (Some(problem), true) = (program.problems.first(), program.problems.len() == 1) else {
        eprintln!(
            "error[atamp::plan::no_problem]: expected one problem in the two files, found {}",
            program.problems.len()
        );
        eprintln!("  help: give the domain file, then one problem file of that domain");
        return Err(exit::BAD_INPUT);
    };
    let task = atamp_compiler::ground::ground(&program.domains[problem.domain as usize], problem);
    Ok(LoadedTask { task })
}
