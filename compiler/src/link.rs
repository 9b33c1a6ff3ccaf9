//! Linking definitions across files: which domain each problem, task distribution,
//! featurisation and scene refers to.

use atamp_lang::ast::{Definition, File, Name, SceneSection};

use crate::diagnostic::{CompileError, CompileErrorKind, FileId};

/// The `(:domain …)` a definition names, with the word for its kind.
fn domain_reference(definition: &Definition) -> Option<(&Name, &'static str)> {
    match definition {
        Definition::Domain(_) => None,
        Definition::Problem(p) => p.domain().map(|d| (d, "problem")),
        Definition::Tasks(t) => t.domain.as_ref().map(|d| (d, "task distribution")),
        Definition::Features(f) => f.domain.as_ref().map(|d| (d, "featurisation")),
        Definition::Scene(s) => s.sections.iter().find_map(|section| match section {
            SceneSection::Domain(name, _) => Some((name, "scene")),
            _ => None,
        }),
    }
}

/// Warns about every definition whose domain none of `files` defines.
pub fn link_domains(files: &[(FileId, &File)]) -> Vec<CompileError> {
    let domains: Vec<&Name> = files
        .iter()
        .flat_map(|(_, file)| file.definitions.iter())
        .filter_map(|definition| match definition {
            Definition::Domain(domain) => Some(&domain.name),
            _ => None,
        })
        .collect();
    let mut errors = Vec::new();
    for (id, file) in files {
        for definition in &file.definitions {
            let Some((domain, kind)) = domain_reference(definition) else { continue };
            if !domains.iter().any(|known| known.is(&domain.text)) {
                errors.push(CompileError {
                    kind: CompileErrorKind::MissingDomain { domain: domain.text.clone(), definition: kind },
                    file: *id,
                    span: domain.span,
                });
            }
        }
    }
    errors
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(sources: &[&str]) -> Vec<String> {
        let parsed: Vec<_> = sources.iter().map(|s| atamp_lang::parse(s)).collect();
        let files: Vec<_> = parsed.iter().enumerate().map(|(i, p)| (FileId(i), &p.file)).collect();
        link_domains(&files).iter().map(|e| e.to_string()).collect()
    }

    const DOMAIN: &str = "(define (domain d) (:predicates (p)))";
    const PROBLEM: &str = "(define (problem q) (:domain D) (:init) (:goal (p)))";

    #[test]
    fn problem_with_its_domain_links_case_insensitively() {
        assert!(check(&[DOMAIN, PROBLEM]).is_empty());
    }

    #[test]
    fn problem_alone_warns_about_its_domain() {
        let warnings = check(&[PROBLEM]);
        assert_eq!(warnings.len(), 1);
        assert!(warnings[0].contains("`D`"), "{warnings:?}");
    }
}
