//! The CLI's source provider: files on disk, with imports resolved relative to the importing
//! file's folder, each read by [`read_source`] (regular files only, within the input limit).
//! The compiler reads every file through it and does no IO itself.

use std::path::PathBuf;

use atamp_compiler::{Compiled, Diagnostic, FileId, SourceProvider};
use atamp_lang::report::SourceFile;

use super::output::Reporter;
use super::read::{read_source, InputLimit};

/// Files read from disk, by id: what `atamp check` was given, then what they import.
pub struct FileSources {
    files: Vec<(String, PathBuf, Vec<u8>)>,
    /// Each file's canonical path (once, when it is added), so an import can find a file
    /// already read without touching the disk for every known file.
    canonical: Vec<Option<PathBuf>>,
    /// The largest file read, imports included.
    limit: InputLimit,
}

/// A diagnostic shown in place of one of the compiler's: the planning commands make a problem
/// of another domain an error where `check` only warns.
pub type Replacement = Box<dyn miette::Diagnostic + Send + Sync>;

impl FileSources {
    /// No files yet; every file is read within `limit`.
    pub fn new(limit: InputLimit) -> FileSources {
        FileSources { files: Vec::new(), canonical: Vec::new(), limit }
    }

    /// Adds a file the user named, already read.
    pub fn add(&mut self, name: String, path: PathBuf, bytes: Vec<u8>) -> FileId {
        self.canonical.push(std::fs::canonicalize(&path).ok());
        self.files.push((name, path, bytes));
        FileId(self.files.len() - 1)
    }

    /// The name a file is reported under.
    pub fn name(&self, file: FileId) -> &str {
        self.files.get(file.0).map_or("", |(name, _, _)| name.as_str())
    }

    /// How many files are known.
    fn len(&self) -> usize {
        self.files.len()
    }

    /// Reads `paths` and compiles them as one unit; a file that cannot be read is reported and
    /// left out. Returns how many files were read, and what compiling them gave.
    pub fn compile_unit(&mut self, paths: &[PathBuf], reporter: &mut Reporter) -> (usize, Compiled) {
        self.compile_unit_with(paths, reporter, &|_, _| None)
    }

    /// As [`FileSources::compile_unit`], showing `replace`'s diagnostic instead of each one of
    /// the compiler's for which it gives one (it is also given what compiling gave).
    pub fn compile_unit_with(
        &mut self,
        paths: &[PathBuf],
        reporter: &mut Reporter,
        replace: &dyn Fn(&Diagnostic, &Compiled) -> Option<Replacement>,
    ) -> (usize, Compiled) {
        let mut roots = Vec::new();
        for path in paths {
            let name = path.display().to_string();
            match read_source(path, self.limit) {
                Ok(bytes) => roots.push(self.add(name, path.clone(), bytes)),
                Err(error) => reporter.unreadable(&name, &error),
            }
        }
        let first = self.len() - roots.len();
        let compiled = atamp_compiler::compile(&roots, self);
        // Diagnostics are shown file by file, in the order the files were given (imports last).
        for index in first..self.len() {
            let file = FileId(index);
            let source = SourceFile::new(self.name(file), self.bytes(file));
            for diagnostic in compiled.diagnostics.iter().filter(|d| d.file() == file) {
                match replace(diagnostic, &compiled) {
                    Some(replacement) => reporter.report(replacement.as_ref(), &source),
                    None => reporter.report(diagnostic.as_miette(), &source),
                }
            }
        }
        (roots.len(), compiled)
    }
}

impl SourceProvider for FileSources {
    fn bytes(&self, file: FileId) -> &[u8] {
        self.files.get(file.0).map_or(&[], |(_, _, bytes)| bytes.as_slice())
    }

    fn import(&mut self, from: FileId, path: &str) -> Result<FileId, String> {
        let base = self.files.get(from.0).map(|(_, p, _)| p.clone()).unwrap_or_default();
        let wanted = base.parent().map_or_else(|| PathBuf::from(path), |folder| folder.join(path));
        let canonical = std::fs::canonicalize(&wanted).map_err(|e| format!("{}: {e}", wanted.display()))?;
        let known = self.canonical.iter().position(|c| c.as_ref() == Some(&canonical));
        if let Some(index) = known {
            return Ok(FileId(index));
        }
        let bytes = read_source(&canonical, self.limit)
            .map_err(|e| format!("{}: {}", wanted.display(), e.reason()))?;
        Ok(self.add(wanted.display().to_string(), wanted, bytes))
    }

    fn locate(&self, from: FileId, path: &str) -> Result<String, String> {
        let base = self.files.get(from.0).map(|(_, p, _)| p.clone()).unwrap_or_default();
        let wanted = base.parent().map_or_else(|| PathBuf::from(path), |folder| folder.join(path));
        match std::fs::metadata(&wanted) {
            Ok(metadata) if metadata.is_file() => Ok(wanted.display().to_string()),
            Ok(_) => Err(format!("{} is not a regular file", wanted.display())),
            Err(error) => Err(format!("{}: {error}", wanted.display())),
        }
    }
}
