//! Relative imports: `(:import "file.atamp")` in a domain or module brings in the builtins of the
//! modules that file defines, read through the [`SourceProvider`]. A builtin of module
//! `lab/grippers` is called `lab/NAME`, as the stdlib's are called `std/NAME`.

use std::collections::BTreeMap;

use atamp_lang::ast::{Definition, File, ModulePath, StringLiteral};
use atamp_lang::fold;

use crate::diagnostic::{CompileError, CompileErrorKind, Diagnostic, FileId, NameKind};
use crate::source::SourceProvider;
use crate::stdlib::{signature, Signature};

/// The builtins each domain imports from files, by domain name (lower-cased), then by the name
/// they are called by.
pub type ImportedBuiltins = BTreeMap<String, BTreeMap<String, Signature>>;

/// What resolving a set of files' imports found.
pub struct Imports {
    /// The builtins each domain imports.
    pub builtins: ImportedBuiltins,
    /// Every imported file that parsed, in the order first read. The checker checks their modules
    /// beside the roots' own, so every module is checked by one path.
    pub files: Vec<(FileId, File)>,
}

/// What importing one file produced, cached so a file imported twice is read once.
#[derive(Clone)]
enum Loaded {
    /// Its builtins (and those of the modules it imports).
    Builtins(Vec<Signature>),
    /// It could not be used; the reason was reported.
    Failed,
}

struct Importer<'s> {
    sources: &'s mut dyn SourceProvider,
    cache: BTreeMap<FileId, Loaded>,
    stack: Vec<FileId>,
    files: Vec<(FileId, File)>,
}

/// Resolves every relative import of every domain in `files`.
pub fn resolve_imports(
    files: &[(FileId, &File)],
    sources: &mut dyn SourceProvider,
    diagnostics: &mut Vec<Diagnostic>,
) -> Imports {
    let mut importer = Importer { sources, cache: BTreeMap::new(), stack: Vec::new(), files: Vec::new() };
    let mut imported = ImportedBuiltins::new();
    for (file, parsed) in files {
        for definition in &parsed.definitions {
            // A module given as a root is read as an importer would read it, so that a cycle
            // through its imports is found when it is checked alone.
            if let Definition::Module(module) = definition {
                importer.stack.push(*file);
                for import in &module.imports {
                    if let ModulePath::File(path) = import {
                        importer.load(*file, path, diagnostics);
                    }
                }
                importer.stack.pop();
                continue;
            }
            let Definition::Domain(domain) = definition else { continue };
            let mut builtins = BTreeMap::new();
            for section in &domain.sections {
                let atamp_lang::ast::DomainSection::Import(paths, _) = section else { continue };
                for path in paths {
                    if let ModulePath::File(path) = path {
                        let found = importer.load(*file, path, diagnostics);
                        merge(&mut builtins, found, *file, path, diagnostics);
                    }
                }
            }
            imported.insert(domain.name.key().to_string(), builtins);
        }
    }
    Imports { builtins: imported, files: importer.files }
}

/// Adds imported builtins, reporting a name two imports both bring.
fn merge(
    builtins: &mut BTreeMap<String, Signature>,
    found: Vec<Signature>,
    from: FileId,
    path: &StringLiteral,
    diagnostics: &mut Vec<Diagnostic>,
) {
    for signature in found {
        let prefix = fold(signature.module.split('/').next().unwrap_or_default());
        let called = format!("{prefix}/{}", signature.name);
        if builtins.get(&called).is_some_and(|existing: &Signature| existing.module != signature.module) {
            diagnostics.push(Diagnostic::Compile(CompileError::new(
                CompileErrorKind::Duplicate { kind: NameKind::Builtin, name: called },
                from,
                path.span,
            )));
            continue;
        }
        builtins.insert(called, signature);
    }
}

impl Importer<'_> {
    /// Reads and parses the file `path` of `from` names, and the files it imports, and collects
    /// the builtins their modules declare.
    fn load(
        &mut self,
        from: FileId,
        path: &StringLiteral,
        diagnostics: &mut Vec<Diagnostic>,
    ) -> Vec<Signature> {
        let error = |kind| Diagnostic::Compile(CompileError::new(kind, from, path.span));
        let file = match self.sources.import(from, &path.value) {
            Ok(file) => file,
            Err(reason) => {
                diagnostics
                    .push(error(CompileErrorKind::UnresolvedImport { path: path.value.clone(), reason }));
                return Vec::new();
            }
        };
        if self.stack.contains(&file) || file == from {
            diagnostics.push(error(CompileErrorKind::ImportCycle { path: path.value.clone() }));
            return Vec::new();
        }
        if let Some(loaded) = self.cache.get(&file) {
            return match loaded {
                Loaded::Builtins(builtins) => builtins.clone(),
                Loaded::Failed => Vec::new(),
            };
        }
        let parsed = atamp_lang::parse_syntax_bytes(self.sources.bytes(file));
        let failed = parsed.has_errors();
        diagnostics.extend(parsed.errors.into_iter().map(|e| Diagnostic::Parse(file, e)));
        if failed {
            self.cache.insert(file, Loaded::Failed);
            return Vec::new();
        }
        self.stack.push(file);
        let mut builtins = Vec::new();
        let mut only_modules = true;
        for definition in &parsed.file.definitions {
            let Definition::Module(module) = definition else {
                only_modules = false;
                continue;
            };
            let mut inner = BTreeMap::new();
            for import in &module.imports {
                if let ModulePath::File(inner_path) = import {
                    let found = self.load(file, inner_path, diagnostics);
                    merge(&mut inner, found, file, inner_path, diagnostics);
                }
            }
            builtins.extend(inner.into_values());
            builtins.extend(module.builtins.iter().filter_map(|b| signature(&module.name.text, b)));
        }
        self.stack.pop();
        if !only_modules {
            diagnostics.push(error(CompileErrorKind::ImportNotAModule { path: path.value.clone() }));
        }
        self.cache.insert(file, Loaded::Builtins(builtins.clone()));
        self.files.push((file, parsed.file));
        builtins
    }
}
