//! How the compiler reads files it was not handed: a source provider, which the CLI implements
//! over the file system and tests implement in memory. The compiler itself does no IO.

use crate::diagnostic::FileId;

/// Gives the compiler the bytes of files and finds the files imports name.
pub trait SourceProvider {
    /// The bytes of a file the provider knows (one handed to the compiler, or one `import`
    /// returned).
    fn bytes(&self, file: FileId) -> &[u8];
    /// Finds the file that `path`, written in an `(:import "path")` of file `from`, names,
    /// relative to `from`'s folder, and reads it; the same file always gets the same id.
    fn import(&mut self, from: FileId, path: &str) -> Result<FileId, String>;
}

/// Sources held in memory, by `/`-separated path: for tests, and for tools that have no files.
#[derive(Clone, Debug, Default)]
pub struct MemorySources {
    files: Vec<(String, Vec<u8>)>,
}

impl MemorySources {
    /// No files yet.
    pub fn new() -> MemorySources {
        MemorySources::default()
    }

    /// Adds a file at `path`, returning its id.
    pub fn add(&mut self, path: &str, text: &str) -> FileId {
        self.files.push((normalise(path), text.as_bytes().to_vec()));
        FileId(self.files.len() - 1)
    }

    /// The path of a file.
    pub fn path(&self, file: FileId) -> &str {
        self.files.get(file.0).map_or("", |(p, _)| p.as_str())
    }
}

impl SourceProvider for MemorySources {
    fn bytes(&self, file: FileId) -> &[u8] {
        self.files.get(file.0).map_or(&[], |(_, b)| b.as_slice())
    }

    fn import(&mut self, from: FileId, path: &str) -> Result<FileId, String> {
        let base = self.path(from);
        let folder = base.rsplit_once('/').map_or("", |(folder, _)| folder);
        let wanted =
            normalise(&if folder.is_empty() { path.to_string() } else { format!("{folder}/{path}") });
        self.files
            .iter()
            .position(|(p, _)| *p == wanted)
            .map(FileId)
            .ok_or_else(|| format!("no file `{wanted}`"))
    }
}

/// A path with `.` and `..` segments resolved.
fn normalise(path: &str) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop();
            }
            other => parts.push(other),
        }
    }
    parts.join("/")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn imports_resolve_relative_to_the_importing_file() {
        let mut sources = MemorySources::new();
        let domain = sources.add("lab/domains/d.atamp", "");
        let module = sources.add("lab/modules/m.atamp", "");
        assert_eq!(sources.import(domain, "../modules/m.atamp"), Ok(module));
        assert_eq!(sources.import(domain, "./../modules/./m.atamp"), Ok(module));
        assert!(sources.import(domain, "m.atamp").is_err());
    }
}
