//! The one rule for which scene a command starts from, shared by `run`, `prepare`, `datagen` and
//! `eval`: a `--scene FILE` names that file's one scene of the domain; without one, the domain's
//! generated scene (the first with `(:place …)`), else its only fixed scene. Anything else is an
//! error that says what there is, never a silent fallback.

use atamp_compiler::ir::Program;
use atamp_lang::ast::Definition;

use crate::error::TampError;

/// A `--scene` file: its name as the user gave it and its text.
#[derive(Clone, Copy, Debug)]
pub struct SceneFile<'a> {
    /// The path, as shown in messages.
    pub name: &'a str,
    /// The file's text (compiled into `program` too).
    pub text: &'a str,
}

/// The index in `program.scenes` of the scene to start from, for the program's domain (its first:
/// the domain's entry file is compiled first).
pub fn choose_scene(program: &Program, file: Option<SceneFile<'_>>) -> Result<usize, TampError> {
    let Some(domain) = program.domains.first().map(|d| d.name.as_str()) else {
        return Err(TampError::model(
            "the files define no domain",
            "give the domain's folder or `.atamp` file",
        ));
    };
    match file {
        Some(file) => scene_of_file(program, domain, file),
        None => scene_of_domain(program, domain),
    }
}

fn scene_of_file(program: &Program, domain: &str, file: SceneFile<'_>) -> Result<usize, TampError> {
    let parsed = atamp_lang::parse(file.text);
    let named: Vec<String> = parsed
        .file
        .definitions
        .iter()
        .filter_map(|definition| match definition {
            Definition::Scene(scene) => Some(scene.name.key().to_string()),
            _ => None,
        })
        .collect();
    let of_domain: Vec<usize> = (0..program.scenes.len())
        .filter(|&i| named.contains(&program.scenes[i].name) && scene_domain(program, i) == Some(domain))
        .collect();
    match of_domain.as_slice() {
        [one] => Ok(*one),
        [] => Err(TampError::model(
            format!(
                "{} holds no scene of domain `{domain}`: {}",
                file.name,
                holdings(&parsed.file.definitions)
            ),
            format!("give a file holding one `(define (scene NAME) (:domain {domain}) …)`"),
        )),
        several => Err(TampError::model(
            format!(
                "{} holds {} scenes of domain `{domain}`: {}",
                file.name,
                several.len(),
                names(program, several)
            ),
            "keep one scene per file, and give the one to start from",
        )),
    }
}

fn scene_of_domain(program: &Program, domain: &str) -> Result<usize, TampError> {
    let of_domain: Vec<usize> =
        (0..program.scenes.len()).filter(|&i| scene_domain(program, i) == Some(domain)).collect();
    if let Some(&generated) = of_domain.iter().find(|&&i| !program.scenes[i].placements.is_empty()) {
        return Ok(generated);
    }
    match of_domain.as_slice() {
        [one] => Ok(*one),
        [] => Err(TampError::model(
            format!("domain `{domain}` has no scene"),
            format!("add `(define (scene NAME) (:domain {domain}) …)`, or give `--scene FILE`"),
        )),
        several => Err(TampError::model(
            format!(
                "domain `{domain}` has {} fixed scenes and no generated one: {}",
                several.len(),
                names(program, several)
            ),
            "give the one to start from with `--scene FILE`, or add a scene with `(:place …)`",
        )),
    }
}

fn scene_domain(program: &Program, scene: usize) -> Option<&str> {
    program.domains.get(program.scenes[scene].domain as usize).map(|d| d.name.as_str())
}

fn names(program: &Program, scenes: &[usize]) -> String {
    scenes.iter().map(|&i| format!("`{}`", program.scenes[i].name)).collect::<Vec<_>>().join(", ")
}

/// What a file defines, for the message about a file without the scene asked for.
fn holdings(definitions: &[Definition]) -> String {
    if definitions.is_empty() {
        return "it defines nothing".into();
    }
    let each: Vec<String> = definitions
        .iter()
        .map(|definition| format!("{} `{}`", definition.keyword(), definition.name().text))
        .collect();
    format!("it defines {}", each.join(", "))
}
