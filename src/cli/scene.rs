//! The scene arguments `run` and `prepare` share (`--scene FILE`, `--scene-name NAME`,
//! `--scene-seed N`), and the compilation of a domain with its scene file, choosing the scene by
//! the library's one rule ([`atamp_tamp::scene_choice::choose_scene`]).

use std::path::{Path, PathBuf};

use atamp_compiler::ir::Program;
use atamp_tamp::scene_choice::{choose_scene, SceneChoiceError, SceneFile};

use super::error::CommandError;
use super::inputs::compile_domain;
use super::read::{read_text, InputLimit};

/// Which scene a command starts from.
#[derive(clap::Args, Clone, Debug)]
pub struct SceneArguments {
    /// An `.atamp` file holding the scene to start from, instead of the domain's own.
    #[arg(long, conflicts_with = "scene_seed")]
    pub scene: Option<PathBuf>,
    /// Start from the scene of this name: one of the `--scene` file's, or without one, of the
    /// domain's.
    #[arg(long, value_name = "NAME")]
    pub scene_name: Option<String>,
    /// Seed of the random scene (only the scene's placements draw from it).
    #[arg(long, default_value_t = 0)]
    pub scene_seed: u64,
}

/// The codes of a command's scene errors, written out in full where the command names them.
#[derive(Clone, Copy, Debug)]
pub struct SceneCodes {
    /// No one scene to start from (`atamp::run::no_scene`).
    pub no_scene: &'static str,
    /// `--scene-name` names no scene there (`atamp::run::unknown_scene`).
    pub unknown_scene: &'static str,
}

impl SceneArguments {
    /// Compiles `domain` with the scene file, if any (each file read within `limit`), and
    /// chooses the scene; `codes` name the command's errors.
    pub fn compile(
        &self,
        domain: &Path,
        codes: SceneCodes,
        limit: InputLimit,
    ) -> Result<(Program, usize), CommandError> {
        let more: Vec<PathBuf> = self.scene.iter().cloned().collect();
        let program = compile_domain(domain, &more, limit)?;
        // The file compiled, so it reads; its text names the scenes it defines.
        let text = match &self.scene {
            Some(path) => Some(read_text(path, limit).map_err(|error| error.command_error(path))?),
            None => None,
        };
        let name = self.scene.as_ref().map(|p| p.display().to_string()).unwrap_or_default();
        let file = text.as_deref().map(|text| SceneFile { name: &name, text });
        let scene = choose_scene(&program, file, self.scene_name.as_deref()).map_err(|error| {
            let code = match error {
                SceneChoiceError::NoScene { .. } => codes.no_scene,
                SceneChoiceError::UnknownName { .. } => codes.unknown_scene,
            };
            CommandError::bad_input(code, &error, error.help())
        })?;
        Ok((program, scene))
    }
}
