//! The documents the editor has open and the analyses of their compilation units.
//!
//! A unit is what `atamp check FOLDER` checks together: every `.atamp` and `.pddl` file of one
//! folder, so that a problem or scene file links to the domain beside it. Open documents stand
//! in for their files on disk; imported files are read through the same overlay, and the
//! embedded stdlib modules are indexed beside the unit so that their builtins have hovers and
//! definitions. A unit is analysed afresh after every change that concerns it: parsing and
//! checking a 2,000-line domain takes a few milliseconds, less than tracking what an edit
//! invalidates would save.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use atamp_compiler::{Diagnostic, FileId, SourceProvider};
use atamp_lang::Parsed;

use crate::encoding::{Encoding, LineMap};
use crate::index::Index;

/// An open document.
#[derive(Clone, Debug)]
pub struct Document {
    /// Its text, as the editor has it now.
    pub text: String,
    /// The version the editor gave with the last change.
    pub version: i32,
}

/// One file of an analysis.
#[derive(Debug)]
pub struct SourceFile {
    /// Where it is (for an untitled document, its URI as a path).
    pub path: PathBuf,
    /// Its text (invalid UTF-8 replaced, for positions only).
    pub text: String,
    /// Its syntax tree, lossless tree and parse diagnostics.
    pub parsed: Parsed,
    /// Its line starts, for positions.
    pub lines: LineMap,
    /// Whether it is one of the embedded stdlib modules rather than a file of the user's.
    pub embedded: bool,
}

/// What analysing one unit gave.
#[derive(Debug)]
pub struct Analysis {
    /// The unit's files, then the files they import, then the stdlib modules.
    pub files: Vec<SourceFile>,
    /// How many of `files` are the unit's own (the rest are imports and the stdlib).
    pub roots: usize,
    /// Every diagnostic `atamp check` reports for the unit, each with its file.
    pub diagnostics: Vec<Diagnostic>,
    /// Every name of every file.
    pub index: Index,
}

impl Analysis {
    /// The position of `path` among the analysis's files.
    pub fn file(&self, path: &Path) -> Option<usize> {
        self.files.iter().position(|f| f.path == path)
    }
}

/// The open documents and the analyses made of them.
#[derive(Debug)]
pub struct Workspace {
    /// How positions count characters.
    pub encoding: Encoding,
    /// The open documents, by path.
    pub documents: BTreeMap<PathBuf, Document>,
    /// Analyses by unit folder.
    analyses: BTreeMap<PathBuf, Analysis>,
}

impl Workspace {
    /// No documents yet.
    pub fn new(encoding: Encoding) -> Workspace {
        Workspace { encoding, documents: BTreeMap::new(), analyses: BTreeMap::new() }
    }

    /// The folder whose unit `path` belongs to.
    pub fn unit_of(path: &Path) -> PathBuf {
        path.parent().map(Path::to_path_buf).unwrap_or_default()
    }

    /// The analysis of the unit `path` belongs to, made now if there is none.
    pub fn analysis(&mut self, path: &Path) -> &Analysis {
        let folder = Workspace::unit_of(path);
        if !self.analyses.contains_key(&folder) {
            let analysis = analyse(&folder, path, &self.documents, self.encoding);
            self.analyses.insert(folder.clone(), analysis);
        }
        &self.analyses[&folder]
    }

    /// Forgets every analysis `path` took part in (as a file of the unit or an import), and
    /// returns the files of the units that hold an open document, for re-analysis.
    pub fn invalidate(&mut self, path: &Path) -> Vec<PathBuf> {
        let unit = Workspace::unit_of(path);
        let stale: Vec<PathBuf> = self
            .analyses
            .iter()
            .filter(|(folder, analysis)| **folder == unit || analysis.file(path).is_some())
            .map(|(folder, _)| folder.clone())
            .collect();
        for folder in &stale {
            self.analyses.remove(folder);
        }
        let mut open: Vec<PathBuf> = Vec::new();
        for folder in stale.iter().chain(std::iter::once(&unit)) {
            if let Some(document) = self.documents.keys().find(|d| Workspace::unit_of(d) == *folder) {
                if !open.contains(document) {
                    open.push(document.clone());
                }
            }
        }
        open
    }
}

/// The source files of `folder` as `atamp check FOLDER` takes them (sorted, directly in it),
/// with `open` and every open document of the folder added.
fn unit_paths(folder: &Path, open: &Path, documents: &BTreeMap<PathBuf, Document>) -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(folder)
        .map(|entries| {
            entries
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "atamp" || e == "pddl"))
                .collect()
        })
        .unwrap_or_default();
    paths.extend(documents.keys().filter(|d| Workspace::unit_of(d) == folder).cloned());
    paths.push(open.to_path_buf());
    paths.sort();
    paths.dedup();
    paths
}

/// Parses, checks and indexes the unit of `folder`.
fn analyse(
    folder: &Path,
    open: &Path,
    documents: &BTreeMap<PathBuf, Document>,
    encoding: Encoding,
) -> Analysis {
    let mut sources = Overlay { documents, files: Vec::new() };
    let mut roots = Vec::new();
    for path in unit_paths(folder, open, documents) {
        if let Ok(bytes) = sources.read(&path) {
            sources.files.push((path, bytes));
            roots.push(FileId(sources.files.len() - 1));
        }
    }
    let compiled = atamp_compiler::compile(&roots, &mut sources);
    let root_count = roots.len();
    let mut files: Vec<SourceFile> = sources
        .files
        .into_iter()
        .map(|(path, bytes)| {
            let text = String::from_utf8_lossy(&bytes).into_owned();
            source_file(path, text, encoding, false)
        })
        .collect();
    for (name, text) in atamp_compiler::stdlib::MODULES {
        files.push(source_file(crate::stdlib::path_of(name), (*text).to_string(), encoding, true));
    }
    let trees: Vec<&atamp_lang::ast::File> = files.iter().map(|f| &f.parsed.file).collect();
    let index = Index::build(&trees);
    Analysis { files, roots: root_count, diagnostics: compiled.diagnostics, index }
}

fn source_file(path: PathBuf, text: String, encoding: Encoding, embedded: bool) -> SourceFile {
    let parsed = atamp_lang::parse(&text);
    let lines = LineMap::new(&text, encoding);
    SourceFile { path, text, parsed, lines, embedded }
}

/// The compiler's source provider over the disk, with open documents in place of their files.
struct Overlay<'d> {
    documents: &'d BTreeMap<PathBuf, Document>,
    files: Vec<(PathBuf, Vec<u8>)>,
}

/// The largest file the server reads from disk, as the CLI's default `--max-input-size`.
const MAX_FILE_BYTES: u64 = 256 << 20;

impl Overlay<'_> {
    /// The document's text, or the file's bytes: only a regular file within the size limit, so
    /// an import of `/dev/zero` or of a pipe can neither fill memory nor block the server.
    fn read(&self, path: &Path) -> Result<Vec<u8>, String> {
        if let Some(document) = self.documents.get(path) {
            return Ok(document.text.as_bytes().to_vec());
        }
        let metadata = std::fs::metadata(path).map_err(|e| e.to_string())?;
        if !metadata.is_file() {
            return Err("not a regular file".to_string());
        }
        if metadata.len() > MAX_FILE_BYTES {
            return Err(format!("larger than {} MiB", MAX_FILE_BYTES >> 20));
        }
        let mut bytes = Vec::new();
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        std::io::Read::read_to_end(&mut std::io::Read::take(file, MAX_FILE_BYTES + 1), &mut bytes)
            .map_err(|e| e.to_string())?;
        if bytes.len() as u64 > MAX_FILE_BYTES {
            return Err(format!("larger than {} MiB", MAX_FILE_BYTES >> 20));
        }
        Ok(bytes)
    }
}

impl SourceProvider for Overlay<'_> {
    fn bytes(&self, file: FileId) -> &[u8] {
        self.files.get(file.0).map_or(&[], |(_, bytes)| bytes.as_slice())
    }

    fn import(&mut self, from: FileId, path: &str) -> Result<FileId, String> {
        let base = self.files.get(from.0).map(|(p, _)| p.clone()).unwrap_or_default();
        let wanted =
            normalise(&base.parent().map_or_else(|| PathBuf::from(path), |folder| folder.join(path)));
        if let Some(known) = self.files.iter().position(|(p, _)| *p == wanted) {
            return Ok(FileId(known));
        }
        let bytes = self.read(&wanted).map_err(|reason| format!("{}: {reason}", wanted.display()))?;
        self.files.push((wanted, bytes));
        Ok(FileId(self.files.len() - 1))
    }

    fn locate(&self, from: FileId, path: &str) -> Result<String, String> {
        let base = self.files.get(from.0).map(|(p, _)| p.clone()).unwrap_or_default();
        let wanted =
            normalise(&base.parent().map_or_else(|| PathBuf::from(path), |folder| folder.join(path)));
        match std::fs::metadata(&wanted) {
            Ok(metadata) if metadata.is_file() => Ok(wanted.display().to_string()),
            Ok(_) => Err(format!("{} is not a regular file", wanted.display())),
            Err(error) => Err(format!("{}: {error}", wanted.display())),
        }
    }
}

/// `path` with `.` and `..` resolved lexically, so an import names the same file the editor's
/// URI does (symbolic links are not followed: the editor does not follow them either).
fn normalise(path: &Path) -> PathBuf {
    let mut normal = PathBuf::new();
    for component in path.components() {
        match component {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir => {
                normal.pop();
            }
            other => normal.push(other),
        }
    }
    normal
}
