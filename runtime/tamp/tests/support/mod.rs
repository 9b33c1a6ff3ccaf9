//! What the refinement tests share: the shipped NAMO domain and its fixed scenes, compiled.

#![allow(dead_code)]

use atamp_tamp::load::compile_text;
use atamp_tamp::{ContinuousState, Model, Options, Situation};

/// A test's result.
pub type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

/// The NAMO domain.
pub const NAMO: &str = include_str!("../../../../domains/namo/namo.atamp");
/// NAMO's fixed open scene.
pub const OPEN_SCENE: &str = include_str!("../../../../domains/namo/open.atamp");
/// NAMO's fixed walled scene.
pub const WALL_SCENE: &str = include_str!("../../../../domains/namo/wall.atamp");
/// Scene indices in the compiled program: the domain's generator, then `open.atamp`'s and
/// `wall.atamp`'s.
pub const RANDOM: usize = 0;
/// `namo-open`.
pub const OPEN: usize = 1;
/// `namo-wall`.
pub const WALL: usize = 2;

/// `domain` (NAMO's text, or an edit of it) with the fixed scenes, read for scene `scene`.
pub fn model(domain: &str, scene: usize) -> Result<Model> {
    let program =
        compile_text(&[("namo.atamp", domain), ("open.atamp", OPEN_SCENE), ("wall.atamp", WALL_SCENE)])?;
    Ok(Model::new(&program, scene)?)
}

/// A fixed scene's situation: its explicit values.
pub fn fixed_start(model: &Model) -> Result<Situation> {
    let state = ContinuousState::from_scene(&model.scene, &model.domain);
    Ok(Situation::new(model, state, &Options::default().settings)?)
}
