//! The `atamp` command line: parses arguments, runs one subcommand, and exits with its code,
//! rendering the subcommand's error if it failed. Everything that reads files, prints or chooses
//! an exit code lives here and in the library's `cli/`.

use std::process::ExitCode;

use atamp::cli;
use clap::{Parser, Subcommand};

/// atamp: a compiler and planner for anticipatory task and motion planning.
#[derive(Parser)]
#[command(name = "atamp", version, about, long_about = None)]
struct Arguments {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check `.atamp` and `.pddl` files (or every such file under a folder) for errors.
    ///
    /// Exits 0 when no error was found and 30 when at least one was; warnings never change
    /// the exit code.
    Check(cli::check::CheckArguments),
    /// Rewrite files in canonical layout, keeping every comment.
    ///
    /// With `--check`, only reports: exits 1 when a file would change.
    Fmt(cli::fmt::FmtArguments),
    /// Find a plan for a problem (`--search`, by default lama-first) and write it in IPC format.
    ///
    /// Exits 0 with a plan, 10 or 11 when the problem is proven unsolvable, 20 at the time
    /// limit, 21 at the memory limit, 30 on bad input. Every plan is validated before it is written.
    Plan(cli::plan::PlanArguments),
    /// Check a plan file against a domain and problem: exits 0 for a valid plan, 31 otherwise.
    Validate(cli::validate::ValidateArguments),
    /// Plan tasks with refinement TAMP on a domain's scene: one `--task`, or a `--sequence`.
    ///
    /// Exits 0 with plans (each re-validated before it is printed), 10 when the tasks' skeletons
    /// are ruled out, 12 when a step fails for a reason no test names, 20 or 22 when the time or
    /// skeleton limit runs out, 30 on bad input.
    Run(cli::run::RunArguments),
    /// Label random states of a domain's scene with their exact anticipatory cost, in parts.
    ///
    /// Resumable: parts already in `--out` are skipped. Exits 0 when every part of the shard is
    /// there, 30 on bad input or a folder holding another dataset.
    Datagen(cli::datagen::DatagenArguments),
    /// Train the cost estimator on a dataset of labelled states and write a model file.
    ///
    /// Runs the `atamp-train` executable beside `atamp` (the only one that loads libtorch) with
    /// these arguments: `atamp train DATA --domain DOMAIN --out MODEL`; `atamp train --help`
    /// lists its options. Exits 0 with the model written, 30 on bad input.
    Train(cli::train::TrainArguments),
    /// Prepare a scene before any task arrives: anneal its movable bodies towards a state of low
    /// estimated anticipatory cost (Algorithm 2), and write it as a scene file.
    ///
    /// Exits 0 with the prepared state, 30 on bad input (a model of another featurisation).
    Prepare(cli::prepare::PrepareArguments),
    /// Run an experiment file: datagen, train, then the four planners of the paper on the same
    /// random scenes and task sequences; prints the table and writes results, plot and report.
    ///
    /// Resumable: a killed run keeps its finished trials. Exits 0 with the report written, 1
    /// when `--report-only --check` finds a stale file, 30 on bad input.
    Eval(cli::eval::EvalArguments),
    /// Serve editors over the Language Server Protocol on standard input and output: the
    /// diagnostics of `atamp check` as you type, hover, go to definition, references, rename,
    /// completion, signature help, formatting, outline, semantic tokens and quick fixes.
    ///
    /// Editors start it themselves; see the book's "Editor setup" for VS Code, Neovim, Emacs and
    /// Helix. Exits 0 when the editor shuts it down.
    Lsp(cli::lsp::LspArguments),
}

fn main() -> ExitCode {
    restore_broken_pipe_default();
    let arguments = Arguments::parse();
    let outcome = match arguments.command {
        Command::Check(check) => cli::check::run(&check),
        Command::Fmt(fmt) => cli::fmt::run(&fmt),
        Command::Plan(plan) => cli::plan::run(&plan),
        Command::Validate(validate) => cli::validate::run(&validate),
        Command::Run(run) => cli::run::run(&run),
        Command::Datagen(datagen) => cli::datagen::run(&datagen),
        Command::Train(train) => cli::train::run(&train),
        Command::Prepare(prepare) => cli::prepare::run(&prepare),
        Command::Eval(eval) => cli::eval::run(&eval),
        Command::Lsp(lsp) => cli::lsp::run(&lsp),
    };
    let code = outcome.unwrap_or_else(|error| {
        eprint!("{}", error.render());
        error.exit
    });
    ExitCode::from(u8::try_from(code).unwrap_or(u8::MAX))
}

/// Lets a closed stdout (`atamp run … | head`) end the process quietly, as it does for other
/// command-line tools, instead of failing the next print. Rust ignores SIGPIPE by default.
fn restore_broken_pipe_default() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default before any thread starts has no
    // memory-safety requirements.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
