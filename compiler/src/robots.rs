//! Robots' URDF files located through the source provider, after checking: the checker sees
//! syntax only, and the path a robot names is relative to the file that declares it.

use atamp_lang::ast::{Definition, DomainSection, File};

use crate::diagnostic::{CompileError, CompileErrorKind, Diagnostic, FileId};
use crate::ir::Program;
use crate::source::SourceProvider;

/// Replaces each robot's `:urdf` path as written by the path `sources` locates it at, and
/// reports each file that cannot be found at its string.
pub fn locate_urdfs(
    files: &[(FileId, &File)],
    program: &mut Program,
    sources: &dyn SourceProvider,
    diagnostics: &mut Vec<Diagnostic>,
) {
    for (file, parsed) in files {
        for definition in &parsed.definitions {
            let Definition::Domain(domain) = definition else { continue };
            let Some(ir_domain) = program.domains.iter_mut().find(|d| d.name == domain.name.key()) else {
                continue;
            };
            for section in &domain.sections {
                let DomainSection::Robot(robot) = section else { continue };
                let Some(literal) = &robot.urdf else { continue };
                let constants = &ir_domain.constants;
                let Some(def) = ir_domain
                    .robots
                    .iter_mut()
                    .find(|r| constants.get(r.object.0 as usize).is_some_and(|o| o.name == robot.name.key()))
                else {
                    continue;
                };
                match sources.locate(*file, &literal.value) {
                    Ok(path) => def.urdf = Some(path),
                    Err(reason) => diagnostics.push(Diagnostic::Compile(CompileError::new(
                        CompileErrorKind::MissingFile { path: literal.value.clone(), reason },
                        *file,
                        literal.span,
                    ))),
                }
            }
        }
    }
}
