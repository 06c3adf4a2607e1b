//! Files written whole or not at all: each is written to a temporary file in its own folder
//! and renamed into place, so that a reader sees the old file or the new one, never a part,
//! and a write that fails (a full disk, a drawing error) leaves neither a partial file nor a
//! temporary behind. And small input files read safely: a regular file of bounded size,
//! checked before it is read.

use std::path::{Path, PathBuf};

/// The most bytes an input file (parameters, a series) may have.
pub const INPUT_FILE_LIMIT: u64 = 1 << 20;

/// Why an input file cannot be read; `what` says what it is for ("the parameter file").
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error("cannot read {what} {}: {source}", .path.display())]
    Read {
        what: &'static str,
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{what} {} is not a regular file (a FIFO, a device or a folder)", .path.display())]
    NotAFile { what: &'static str, path: PathBuf },
    #[error("{what} {} has {bytes} bytes, more than the {limit} it may have", .path.display())]
    TooLarge {
        what: &'static str,
        path: PathBuf,
        bytes: u64,
        limit: u64,
    },
}

/// An input file's text: a regular file of at most `INPUT_FILE_LIMIT` bytes, checked before
/// reading, so that a FIFO does not block and a device does not fill the memory.
pub fn read_input(path: &Path, what: &'static str) -> Result<String, ReadError> {
    let read = |source| ReadError::Read {
        what,
        path: path.to_owned(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(read)?;
    if !meta.is_file() {
        return Err(ReadError::NotAFile {
            what,
            path: path.to_owned(),
        });
    }
    if meta.len() > INPUT_FILE_LIMIT {
        return Err(ReadError::TooLarge {
            what,
            path: path.to_owned(),
            bytes: meta.len(),
            limit: INPUT_FILE_LIMIT,
        });
    }
    let mut text = String::new();
    use std::io::Read as _;
    std::fs::File::open(path)
        .map_err(read)?
        .take(INPUT_FILE_LIMIT + 1)
        .read_to_string(&mut text)
        .map_err(read)?;
    Ok(text)
}

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError<E: std::error::Error + 'static> {
    /// The temporary file could not be made or renamed into place.
    #[error("cannot write {}: {source}", .path.display())]
    Io {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
    /// The writer itself failed.
    #[error(transparent)]
    Writer(E),
}

/// Writes `path` through `write`, which gets a temporary path in the same folder to write
/// to; on success the temporary is renamed to `path` (atomic on one file system), on failure
/// it is removed.
pub fn write_with<E: std::error::Error + 'static>(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), WriteError<E>> {
    let io = |source| WriteError::Io {
        path: path.to_owned(),
        source,
    };
    let folder = match path.parent() {
        Some(f) if !f.as_os_str().is_empty() => f,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map_or("file".into(), |n| n.to_string_lossy());
    // The temporary keeps the extension: a writer may choose its format by it (PNG).
    let extension = path
        .extension()
        .map_or(String::new(), |e| format!(".{}", e.to_string_lossy()));
    let temporary = tempfile::Builder::new()
        .prefix(&format!(".{name}.partial."))
        .suffix(&extension)
        .tempfile_in(folder)
        .map_err(io)?;
    // Dropped on any early return, which removes it.
    write(temporary.path()).map_err(WriteError::Writer)?;
    temporary.as_file().sync_all().map_err(io)?;
    // A temporary is made private (0600); the file it becomes is an ordinary one.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        std::fs::set_permissions(temporary.path(), std::fs::Permissions::from_mode(0o644))
            .map_err(io)?;
    }
    temporary.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

/// Writes `text` to `path` whole or not at all.
pub fn write_text(path: &Path, text: &str) -> Result<(), std::io::Error> {
    write_with(path, |t| std::fs::write(t, text)).map_err(|e| match e {
        WriteError::Io { source, .. } | WriteError::Writer(source) => source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_writer_that_fails_part_way_leaves_the_old_file_and_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("report.json");
        write_text(&path, "old").unwrap();
        let e = write_with(&path, |t| {
            std::fs::write(t, "half of the ne")?;
            Err(std::io::Error::other("the disk is full"))
        })
        .unwrap_err();
        assert!(e.to_string().contains("the disk is full"), "{e}");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        assert_eq!(names(dir.path()), ["report.json"]);
        write_text(&path, "new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(names(dir.path()), ["report.json"]);
    }

    #[test]
    fn a_folder_that_cannot_take_the_file_is_an_error_naming_it() {
        let e = write_text(Path::new("/no/such/folder/report.json"), "x").unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::NotFound);
    }
}
