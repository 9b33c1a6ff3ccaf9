//! `atamp train …`: runs the `atamp-train` executable found beside `atamp`, with the same
//! arguments, so that libtorch is loaded by training alone and every other command starts
//! without it. `ATAMP_TRAIN` names another executable (for installs that keep it elsewhere).

use std::ffi::OsString;
use std::path::PathBuf;

use super::error::CommandError;
use super::exit;

/// Arguments of `atamp train`: passed to `atamp-train` as they are (`atamp train --help` shows
/// its options).
#[derive(clap::Args)]
#[command(disable_help_flag = true)]
pub struct TrainArguments {
    /// The arguments of `atamp-train`: `DATA --domain DOMAIN --out MODEL [OPTIONS]`.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    pub arguments: Vec<OsString>,
}

/// Runs `atamp train`, returning the trainer's exit code.
pub fn run(arguments: &TrainArguments) -> Result<i32, CommandError> {
    run_trainer(&arguments.arguments)
}

/// Runs `atamp-train` with `arguments`, its output going where `atamp`'s goes; its exit code.
pub fn run_trainer(arguments: &[OsString]) -> Result<i32, CommandError> {
    let trainer = trainer_path();
    let status = std::process::Command::new(&trainer).args(arguments).status().map_err(|error| {
        CommandError::new(
            "atamp::train::trainer",
            format!("cannot run the trainer {}: {error}", trainer.display()),
            "install `atamp-train` beside `atamp` (`cargo build` builds both), or set `ATAMP_TRAIN` to it",
            exit::INTERNAL,
        )
    })?;
    // A trainer killed by a signal has no code: report it as an internal failure.
    Ok(status.code().unwrap_or(exit::INTERNAL))
}

/// `ATAMP_TRAIN`, else `atamp-train` in the folder of the running `atamp`.
fn trainer_path() -> PathBuf {
    if let Some(path) = std::env::var_os("ATAMP_TRAIN") {
        return PathBuf::from(path);
    }
    let name = format!("atamp-train{}", std::env::consts::EXE_SUFFIX);
    match std::env::current_exe() {
        Ok(exe) => exe.with_file_name(name),
        Err(_) => PathBuf::from(name),
    }
}
