//! The CLI's source provider: files on disk, with imports resolved relative to the importing
//! file's folder. The compiler reads every file through it and does no IO itself.

use std::path::PathBuf;

use atamp_compiler::{FileId, SourceProvider};

/// Files read from disk, by id: what `atamp check` was given, then what they import.
#[derive(Default)]
pub struct FileSources {
    files: Vec<(String, PathBuf, Vec<u8>)>,
}

impl FileSources {
    /// Adds a file the user named, already read.
    pub fn add(&mut self, name: String, path: PathBuf, bytes: Vec<u8>) -> FileId {
        self.files.push((name, path, bytes));
        FileId(self.files.len() - 1)
    }

    /// The name a file is reported under.
    pub fn name(&self, file: FileId) -> &str {
        self.files.get(file.0).map_or("", |(name, _, _)| name.as_str())
    }

    /// How many files are known.
    pub fn len(&self) -> usize {
        self.files.len()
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
        let known =
            self.files.iter().position(|(_, p, _)| std::fs::canonicalize(p).is_ok_and(|c| c == canonical));
        if let Some(index) = known {
            return Ok(FileId(index));
        }
        let bytes = std::fs::read(&canonical).map_err(|e| format!("{}: {e}", wanted.display()))?;
        Ok(self.add(wanted.display().to_string(), wanted, bytes))
    }
}
