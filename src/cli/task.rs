//! Loading a domain and a problem for the planning commands: compile both, report diagnostics,
//! ground the one problem.

use std::path::Path;

use atamp_compiler::ground::GroundTask;

use super::error::CommandError;
use super::exit;
use super::output::{Format, Reporter};
use super::read::InputLimit;
use super::sources::FileSources;

/// A grounded problem, with the lifted domain and problem it came from.
pub struct LoadedTask {
    /// The ground task.
    pub task: GroundTask,
    /// The domain.
    pub domain: atamp_compiler::ir::Domain,
    /// The problem.
    pub problem: atamp_compiler::ir::Problem,
}

/// Compiles `domain` and `problem` (each read within `limit`) and grounds the problem; bad
/// input is an error (the files' diagnostics already shown).
pub fn load_task(domain: &Path, problem: &Path, limit: InputLimit) -> Result<LoadedTask, CommandError> {
    let mut reporter = Reporter::new(Format::Human);
    let mut sources = FileSources::new(limit);
    let paths = [domain.to_path_buf(), problem.to_path_buf()];
    let (read, compiled) = sources.compile_unit(&paths, &mut reporter);
    if read < 2 || reporter.errors > 0 {
        return Err(CommandError::already_shown(exit::BAD_INPUT));
    }
    let program = &compiled.program;
    let (Some(problem), true) = (program.problems.first(), program.problems.len() == 1) else {
        return Err(CommandError::bad_input(
            "atamp::plan::no_problem",
            format!("expected one problem in the two files, found {}", program.problems.len()),
            "give the domain file, then one problem file of that domain",
        ));
    };
    let domain = &program.domains[problem.domain as usize];
    let task = atamp_compiler::ground::ground(domain, problem);
    Ok(LoadedTask { task, domain: domain.clone(), problem: problem.clone() })
}
