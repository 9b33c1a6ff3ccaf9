//! The one rule for which scene a command starts from, shared by `run`, `prepare`, `datagen` and
//! `eval`: a `--scene FILE` names that file's one scene of the domain; without one, the domain's
//! generated scene (the first with `(:place …)`), else its only fixed scene. A `--scene-name`
//! picks one of the file's (or the domain's) scenes by name instead. Anything else is an error
//! that says what there is, never a silent fallback.

use atamp_compiler::ir::Program;
use atamp_lang::ast::{Definition, SceneSection};

use crate::error::TampError;

/// A `--scene` file: its name as the user gave it and its text.
#[derive(Clone, Copy, Debug)]
pub struct SceneFile<'a> {
    /// The path, as shown in messages.
    pub name: &'a str,
    /// The file's text, compiled into the program after the domain's files.
    pub text: &'a str,
}

/// Why no scene was chosen.
#[derive(Debug, thiserror::Error)]
pub enum SceneChoiceError {
    /// There is no one scene: none of the domain, or several and nothing to choose among them.
    #[error("{message}")]
    NoScene {
        /// What there is.
        message: String,
        /// How to fix it.
        help: String,
    },
    /// The scene name asked for is not among the scenes there.
    #[error("{message}")]
    UnknownName {
        /// The name and the scenes there are.
        message: String,
        /// The nearest name, or how to give one.
        help: String,
    },
}

impl SceneChoiceError {
    /// The help line.
    pub fn help(&self) -> &str {
        match self {
            SceneChoiceError::NoScene { help, .. } | SceneChoiceError::UnknownName { help, .. } => help,
        }
    }

    fn no_scene(message: impl Into<String>, help: impl Into<String>) -> SceneChoiceError {
        SceneChoiceError::NoScene { message: message.into(), help: help.into() }
    }
}

impl From<SceneChoiceError> for TampError {
    fn from(error: SceneChoiceError) -> TampError {
        let help = error.help().to_string();
        TampError::model(error.to_string(), help)
    }
}

/// The index in `program.scenes` of the scene to start from, for the program's domain (its first:
/// the domain's entry file is compiled first): `name`, when given, among the scenes of `file` or,
/// without a file, of the domain.
pub fn choose_scene(
    program: &Program,
    file: Option<SceneFile<'_>>,
    name: Option<&str>,
) -> Result<usize, SceneChoiceError> {
    let Some(domain) = program.domains.first().map(|d| d.name.as_str()) else {
        return Err(SceneChoiceError::no_scene(
            "the files define no domain",
            "give the domain's folder or `.atamp` file",
        ));
    };
    let (scenes, place) = match file {
        Some(file) => (scenes_of_file(program, domain, file)?, file.name.to_string()),
        None => (scenes_of_domain(program, domain), format!("domain `{domain}`")),
    };
    match (name, file) {
        (Some(name), _) => scene_named(program, &scenes, name, &place, domain),
        (None, Some(file)) => one_of_file(program, &scenes, domain, file),
        (None, None) => one_of_domain(program, &scenes, domain),
    }
}

/// The indices of the scenes of `domain` that `file` defines. The file is compiled after the
/// domain's files, so its scenes are the last of `program.scenes`, in the order written: a scene
/// of the file is never mistaken for one of the domain's of the same name.
fn scenes_of_file(
    program: &Program,
    domain: &str,
    file: SceneFile<'_>,
) -> Result<Vec<usize>, SceneChoiceError> {
    let parsed = atamp_lang::parse(file.text);
    // A scene whose domain none of the files defines is reported by the compiler and left out.
    let compiled: Vec<&str> = parsed
        .file
        .definitions
        .iter()
        .filter_map(|definition| match definition {
            Definition::Scene(scene) => {
                let domain = scene.sections.iter().find_map(|section| match section {
                    SceneSection::Domain(name, _) => Some(name.key()),
                    _ => None,
                })?;
                program.domains.iter().any(|d| d.name == domain).then(|| scene.name.key())
            }
            _ => None,
        })
        .collect();
    let first = program.scenes.len().checked_sub(compiled.len());
    let lined_up = first.is_some_and(|first| {
        compiled.iter().enumerate().all(|(offset, name)| program.scenes[first + offset].name == *name)
    });
    let (Some(first), true) = (first, lined_up) else {
        return Err(SceneChoiceError::no_scene(
            format!("cannot tell which scenes {} defines among those compiled", file.name),
            "give the scene file after the domain, and check both with `atamp check`",
        ));
    };
    let scenes: Vec<usize> =
        (first..program.scenes.len()).filter(|&i| scene_domain(program, i) == Some(domain)).collect();
    if scenes.is_empty() {
        return Err(SceneChoiceError::no_scene(
            format!(
                "{} holds no scene of domain `{domain}`: {}",
                file.name,
                holdings(&parsed.file.definitions)
            ),
            format!("give a file holding one `(define (scene NAME) (:domain {domain}) …)`"),
        ));
    }
    Ok(scenes)
}

fn scenes_of_domain(program: &Program, domain: &str) -> Vec<usize> {
    (0..program.scenes.len()).filter(|&i| scene_domain(program, i) == Some(domain)).collect()
}

/// The scene called `name` (compared as PDDL compares names) among `scenes`, those of `place`.
fn scene_named(
    program: &Program,
    scenes: &[usize],
    name: &str,
    place: &str,
    domain: &str,
) -> Result<usize, SceneChoiceError> {
    let key = atamp_lang::fold(name);
    if let Some(&found) = scenes.iter().find(|&&i| program.scenes[i].name == *key) {
        return Ok(found);
    }
    if scenes.is_empty() {
        return Err(SceneChoiceError::no_scene(
            format!("domain `{domain}` has no scene, so none is called `{name}`"),
            format!("add `(define (scene {name}) (:domain {domain}) …)`, or give `--scene FILE`"),
        ));
    }
    let names: Vec<&str> = scenes.iter().map(|&i| program.scenes[i].name.as_str()).collect();
    let help = match atamp_lang::suggest::closest(name, &names) {
        Some(nearest) => format!("did you mean `{nearest}`?"),
        None => format!("give one of them: `--scene-name {}`", names[0]),
    };
    Err(SceneChoiceError::UnknownName {
        message: format!(
            "{place} has no scene `{name}`; its scenes of domain `{domain}` are {}",
            listed(&names)
        ),
        help,
    })
}

fn one_of_file(
    program: &Program,
    scenes: &[usize],
    domain: &str,
    file: SceneFile<'_>,
) -> Result<usize, SceneChoiceError> {
    match scenes {
        [one] => Ok(*one),
        several => Err(SceneChoiceError::no_scene(
            format!(
                "{} holds {} scenes of domain `{domain}`: {}",
                file.name,
                several.len(),
                names(program, several)
            ),
            format!(
                "choose one with `--scene-name {}`, or keep one scene per file",
                several.first().map_or("NAME", |&i| program.scenes[i].name.as_str())
            ),
        )),
    }
}

fn one_of_domain(program: &Program, scenes: &[usize], domain: &str) -> Result<usize, SceneChoiceError> {
    if let Some(&generated) = scenes.iter().find(|&&i| !program.scenes[i].placements.is_empty()) {
        return Ok(generated);
    }
    match scenes {
        [one] => Ok(*one),
        [] => Err(SceneChoiceError::no_scene(
            format!("domain `{domain}` has no scene"),
            format!("add `(define (scene NAME) (:domain {domain}) …)`, or give `--scene FILE`"),
        )),
        several => Err(SceneChoiceError::no_scene(
            format!(
                "domain `{domain}` has {} fixed scenes and no generated one: {}",
                several.len(),
                names(program, several)
            ),
            format!(
                "choose one with `--scene-name {}`, give `--scene FILE`, or add a scene with `(:place …)`",
                program.scenes[several[0]].name
            ),
        )),
    }
}

fn scene_domain(program: &Program, scene: usize) -> Option<&str> {
    program.domains.get(program.scenes[scene].domain as usize).map(|d| d.name.as_str())
}

fn names(program: &Program, scenes: &[usize]) -> String {
    let names: Vec<&str> = scenes.iter().map(|&i| program.scenes[i].name.as_str()).collect();
    listed(&names)
}

fn listed(names: &[&str]) -> String {
    names.iter().map(|name| format!("`{name}`")).collect::<Vec<_>>().join(", ")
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
