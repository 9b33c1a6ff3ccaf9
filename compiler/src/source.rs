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
    /// The path of a file that isn't source (a robot's URDF) named by `path` in file `from`,
    /// relative to `from`'s folder, as the runtime will open it; an error says why it cannot be
    /// found. The file is not read here.
    fn locate(&self, from: FileId, path: &str) -> Result<String, String>;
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
        let wanted = self.beside(from, path);
        self.files
            .iter()
            .position(|(p, _)| *p == wanted)
            .map(FileId)
            .ok_or_else(|| format!("no file `{wanted}`"))
    }

    /// Memory holds source only: the path is located, and whether the file exists is for the
    /// runtime, which reads it, to say.
    fn locate(&self, from: FileId, path: &str) -> Result<String, String> {
        Ok(self.beside(from, path))
    }
}

impl MemorySources {
    /// `path` from the folder of file `from`, normalised.
    fn beside(&self, from: FileId, path: &str) -> String {
        if path.starts_with('/') {
            return normalise(path);
        }
        let folder = self.path(from).rsplit_once('/').map_or("", |(folder, _)| folder);
        normalise(&if folder.is_empty() { path.to_string() } else { format!("{folder}/{path}") })
    }
}

/// A path with `.` and `..` segments resolved; an absolute path stays absolute.
fn normalise(path: &str) -> String {
    let root = if path.starts_with('/') { "/" } else { "" };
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
    format!("{root}{}", parts.join("/"))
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

    #[test]
    fn other_files_are_located_beside_the_naming_file() {
        let mut sources = MemorySources::new();
        let domain = sources.add("lab/domains/cabinet/d.atamp", "");
        assert_eq!(sources.locate(domain, "../fetch/fetch.urdf"), Ok("lab/domains/fetch/fetch.urdf".into()));
        let absolute = sources.add("/srv/lab/d.atamp", "");
        assert_eq!(sources.locate(absolute, "r.urdf"), Ok("/srv/lab/r.urdf".into()));
        assert_eq!(sources.locate(absolute, "/opt/r.urdf"), Ok("/opt/r.urdf".into()));
    }
}
