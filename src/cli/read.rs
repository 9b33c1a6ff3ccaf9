//! The one way the CLI reads an input file: only a regular file, and at most `--max-input-size`
//! bytes of it. A device (`/dev/zero`), a pipe or a folder would otherwise be read without end or
//! block forever; a file larger than the limit is refused before it is read.

use std::io::Read;
use std::path::Path;

use super::error::CommandError;

/// The default of `--max-input-size`, in MiB.
pub const DEFAULT_MAX_INPUT_MIB: u64 = 256;

/// The largest input file a command reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InputLimit {
    /// The limit in MiB, as given.
    pub mib: u64,
}

impl InputLimit {
    /// The limit in bytes.
    pub fn bytes(self) -> u64 {
        self.mib.saturating_mul(1 << 20)
    }
}

impl Default for InputLimit {
    fn default() -> InputLimit {
        InputLimit { mib: DEFAULT_MAX_INPUT_MIB }
    }
}

/// `--max-input-size MIB`, flattened into every command that reads source files.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct InputArguments {
    /// Refuse to read an input file larger than this many MiB.
    #[arg(
        long,
        value_name = "MIB",
        default_value_t = DEFAULT_MAX_INPUT_MIB,
        value_parser = clap::value_parser!(u64).range(1..)
    )]
    pub max_input_size: u64,
}

impl InputArguments {
    /// The limit the arguments give.
    pub fn limit(self) -> InputLimit {
        InputLimit { mib: self.max_input_size }
    }
}

/// Why an input file was not read.
#[derive(Debug)]
pub enum ReadError {
    /// It is not a regular file: a folder, a device, a pipe or a socket.
    NotAFile {
        /// What it is instead, in words (`a folder`).
        what: &'static str,
    },
    /// It holds more bytes than the limit.
    TooLarge {
        /// The limit it passed.
        limit: InputLimit,
    },
    /// The system could not open or read it.
    Io(std::io::Error),
}

impl ReadError {
    /// The stable code.
    pub fn code(&self) -> &'static str {
        match self {
            ReadError::NotAFile { .. } => "atamp::io::not_a_file",
            ReadError::TooLarge { .. } => "atamp::io::too_large",
            ReadError::Io(_) => "atamp::io::unreadable",
        }
    }

    /// What went wrong with the file `name`.
    pub fn message(&self, name: &str) -> String {
        match self {
            ReadError::NotAFile { what } => format!("`{name}` is not a regular file but {what}"),
            ReadError::TooLarge { limit } => {
                format!("`{name}` is larger than the input limit of {} MiB", limit.mib)
            }
            ReadError::Io(error) => format!("cannot read `{name}`: {error}"),
        }
    }

    /// How to fix it.
    pub fn help(&self) -> String {
        match self {
            ReadError::NotAFile { .. } => {
                "give the file itself: atamp reads only regular files, no devices, pipes or sockets, \
                 and only `check` and `fmt` take folders"
                    .to_string()
            }
            ReadError::TooLarge { limit } => format!(
                "if the file is meant to be this large, raise the limit: `--max-input-size {}`",
                limit.mib.saturating_mul(4)
            ),
            ReadError::Io(_) => "check the path and its permissions".to_string(),
        }
    }

    /// The error as a command's error about `path` (exit 30).
    pub fn command_error(&self, path: &Path) -> CommandError {
        CommandError::bad_input(self.code(), self.message(&path.display().to_string()), self.help())
    }

    /// The error in one line, for a reason inside another message (an import's).
    pub fn reason(&self) -> String {
        match self {
            ReadError::NotAFile { what } => format!("not a regular file but {what}"),
            ReadError::TooLarge { limit } => format!(
                "larger than the input limit of {} MiB (raise it with `--max-input-size MIB`)",
                limit.mib
            ),
            ReadError::Io(error) => error.to_string(),
        }
    }
}

impl From<std::io::Error> for ReadError {
    fn from(error: std::io::Error) -> ReadError {
        ReadError::Io(error)
    }
}

/// The bytes of the regular file at `path`, refused when it holds more than `limit`.
pub fn read_source(path: &Path, limit: InputLimit) -> Result<Vec<u8>, ReadError> {
    let (file, length) = open_checked(path, limit)?;
    // The file may grow while it is read: read one byte past the limit to notice.
    let mut bytes = Vec::with_capacity(usize::try_from(length).unwrap_or(0));
    file.take(limit.bytes().saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit.bytes() {
        return Err(ReadError::TooLarge { limit });
    }
    Ok(bytes)
}

/// Whether `path` is a regular file within `limit`, for a file another crate reads itself (a
/// model file): what it then reads is at least not a device or a pipe.
pub fn check_input(path: &Path, limit: InputLimit) -> Result<(), ReadError> {
    open_checked(path, limit).map(|_| ())
}

/// The regular file at `path`, open, and its length, which is within `limit`.
fn open_checked(path: &Path, limit: InputLimit) -> Result<(std::fs::File, u64), ReadError> {
    let file = open(path)?;
    // The kind is asked of the open file, not the path, so that what is read is what was asked.
    let metadata = file.metadata()?;
    if !metadata.is_file() {
        return Err(ReadError::NotAFile { what: kind_of(&metadata.file_type()) });
    }
    if metadata.len() > limit.bytes() {
        return Err(ReadError::TooLarge { limit });
    }
    Ok((file, metadata.len()))
}

/// The bytes of `path` as UTF-8 text, for inputs that are not sources (plan files, experiment
/// files, scene files read again); bytes that are not UTF-8 are an I/O error of kind `InvalidData`.
pub fn read_text(path: &Path, limit: InputLimit) -> Result<String, ReadError> {
    let bytes = read_source(path, limit)?;
    String::from_utf8(bytes).map_err(|error| {
        ReadError::Io(std::io::Error::new(std::io::ErrorKind::InvalidData, error.utf8_error()))
    })
}

/// Opens `path` for reading without waiting: opening a FIFO for reading would otherwise block
/// until something writes to it, before its kind could be asked.
fn open(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// A file type in words, for the message about a file that is not regular.
fn kind_of(file_type: &std::fs::FileType) -> &'static str {
    if file_type.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if file_type.is_char_device() || file_type.is_block_device() {
            return "a device";
        }
        if file_type.is_fifo() {
            return "a pipe";
        }
        if file_type.is_socket() {
            return "a socket";
        }
    }
    "a special file"
}
