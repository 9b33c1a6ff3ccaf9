//! Loading a domain and a problem for the planning commands: compile both, report diagnostics,
//! ground the one problem. A problem of another domain than the one given is an error here,
//! where `check` only warns that it was checked on its own.

use std::fmt;
use std::path::Path;

use atamp_compiler::ground::GroundTask;
use atamp_compiler::{CompileErrorKind, Compiled, Diagnostic};
use atamp_lang::Span;

use super::error::CommandError;
use super::exit;
use super::output::{Format, Reporter};
use super::read::InputLimit;
use super::sources::{FileSources, Replacement};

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
/// input is an error (the files' diagnostics already shown). Without `problem`, the one file
/// must hold both the domain and one problem of it.
pub fn load_task(
    domain: &Path,
    problem: Option<&Path>,
    limit: InputLimit,
) -> Result<LoadedTask, CommandError> {
    let mut reporter = Reporter::new(Format::Human);
    let mut sources = FileSources::new(limit);
    let mut paths = vec![domain.to_path_buf()];
    paths.extend(problem.map(Path::to_path_buf));
    let (read, compiled) = sources.compile_unit_with(&paths, &mut reporter, &other_domain);
    if read < paths.len() || reporter.errors > 0 {
        return Err(CommandError::already_shown(exit::BAD_INPUT));
    }
    let program = &compiled.program;
    let (Some(problem), true) = (program.problems.first(), program.problems.len() == 1) else {
        let (files, help) = match paths.len() {
            1 => ("the file", "give a file holding a domain and one problem of it, or the domain file, then one problem file"),
            _ => ("the two files", "give the domain file, then one problem file of that domain"),
        };
        return Err(CommandError::bad_input(
            "atamp::plan::no_problem",
            format!("expected one problem in {files}, found {}", program.problems.len()),
            help,
        ));
    };
    let domain = &program.domains[problem.domain as usize];
    let task = atamp_compiler::ground::ground(domain, problem);
    Ok(LoadedTask { task, domain: domain.clone(), problem: problem.clone() })
}

/// The error shown instead of the compiler's warning about a problem whose domain is not among
/// the files: planning it on its own would plan nothing.
fn other_domain(diagnostic: &Diagnostic, compiled: &Compiled) -> Option<Replacement> {
    let Diagnostic::Compile(error) = diagnostic else { return None };
    let CompileErrorKind::MissingDomain { domain, definition: "problem" } = &error.kind else { return None };
    let defined = compiled.program.domains.iter().map(|d| d.name.clone()).collect();
    Some(Box::new(OtherDomain { named: domain.clone(), defined, span: error.span }))
}

/// A problem naming a domain the domain file does not define.
#[derive(Debug)]
struct OtherDomain {
    /// The domain the problem names, as written.
    named: String,
    /// The domains the files define.
    defined: Vec<String>,
    /// The name in the problem's `(:domain …)`.
    span: Span,
}

impl fmt::Display for OtherDomain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let defined: Vec<String> = self.defined.iter().map(|d| format!("`{d}`")).collect();
        match defined.as_slice() {
            [] => write!(f, "this problem is of domain `{}`, but the domain file defines none", self.named),
            _ => write!(
                f,
                "this problem is of domain `{}`, but the domain file defines {}",
                self.named,
                defined.join(", ")
            ),
        }
    }
}

impl std::error::Error for OtherDomain {}

impl miette::Diagnostic for OtherDomain {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new("atamp::plan::other_domain"))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(miette::Severity::Error)
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        let help = match self.defined.first() {
            Some(defined) => format!(
                "give the file that defines domain `{}`, or write `(:domain {defined})` if the problem \
                 is of `{defined}`",
                self.named
            ),
            None => format!("give the file that defines domain `{}` first", self.named),
        };
        Some(Box::new(help))
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let label = miette::LabeledSpan::new_primary_with_span(None, self.span);
        Some(Box::new(std::iter::once(label)))
    }
}
