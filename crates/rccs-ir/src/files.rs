//! Safe file access shared by every reader and writer of the workspace: size-capped reads
//! ([`read_to_string_capped`]) and atomic writes ([`write_atomic`]).
//!
//! **Reads.** Every reader that takes a path (scenario, plan, MPS, experiment, results) reads it
//! through [`read_to_string_capped`] with a cap for its kind of file ([`limits`]): the size is
//! checked from the file's metadata *before* anything is read, and the read itself stops one byte
//! past the cap (a file that grows, a pipe or a device whose metadata says nothing). A file over
//! its cap is an [`std::io::ErrorKind::FileTooLarge`] error whose message names its size and the
//! cap, never an allocation that aborts the process.
//!
//! **Writes.** [`write_atomic`] writes the bytes to a temporary file in the same folder
//! (`.NAME.tmp-PID-N`), flushes it to disk (`fsync`), renames it over `NAME` (atomic on POSIX file
//! systems) and syncs the folder. A process killed at any point leaves `NAME` either absent, or
//! complete: the previous version or the new one, never a truncated mix. A killed write may leave
//! its temporary file behind; [`remove_stale_temporaries`] clears those of given names.
//!
//! **Fault injection (tests only).** When the environment variable [`FAULT_ENV`] names a file
//! (its file name, e.g. `plan.json`, or `*` for any), [`write_atomic`] aborts the process
//! (`std::process::abort`, as a kill would) after that file's temporary copy is written and
//! before it is renamed into place. The end-to-end tests use it to check that a run killed
//! during its writes leaves no partial file; never set it otherwise.
//!
//! ```
//! use rccs_ir::files::{read_to_string_capped, write_atomic};
//! let dir = std::env::temp_dir().join(format!("rccs-files-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let path = dir.join("note.txt");
//! write_atomic(&path, b"hello")?;
//! assert_eq!(read_to_string_capped(&path, 1024)?, "hello");
//! let err = read_to_string_capped(&path, 3).unwrap_err();
//! assert_eq!(err.kind(), std::io::ErrorKind::FileTooLarge);
//! assert!(err.to_string().contains("5 bytes"), "{err}");
//! std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), std::io::Error>(())
//! ```

use std::fs::{self, File, OpenOptions};
use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The environment variable of the fault injection (see the [module docs](self)).
pub const FAULT_ENV: &str = "RCCS_FAULT_ABORT_BEFORE_RENAME";

/// The size caps of the readers, in bytes. Each is far above any real file of its kind and far
/// below what would exhaust memory.
pub mod limits {
    /// A scenario file (TOML): 16 MiB.
    pub const SCENARIO: u64 = 16 << 20;
    /// A plan (`plan.json`): 256 MiB.
    pub const PLAN: u64 = 256 << 20;
    /// An MPS model: 1 GiB (the largest MIPLIB 2017 files are a few hundred MiB).
    pub const MPS: u64 = 1 << 30;
    /// An experiment file of rccs-bench (TOML): 16 MiB.
    pub const EXPERIMENT: u64 = 16 << 20;
    /// A `results.json` of rccs-bench: 1 GiB.
    pub const RESULTS: u64 = 1 << 30;
}

/// A file over its reader's cap (the payload of the [`io::ErrorKind::FileTooLarge`] error).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the file is {} ({size} bytes), more than the {} limit of this reader; refused without reading it", human(*size), human(*limit))]
pub struct TooLarge {
    /// The file's size (at least `limit + 1` when it was found while reading).
    pub size: u64,
    /// The cap.
    pub limit: u64,
}

/// `1.5 GiB`, `16 MiB`, `512 bytes`.
fn human(bytes: u64) -> String {
    const UNITS: [(&str, u64); 4] = [
        ("TiB", 1 << 40),
        ("GiB", 1 << 30),
        ("MiB", 1 << 20),
        ("KiB", 1 << 10),
    ];
    for (unit, size) in UNITS {
        if bytes >= size {
            let v = bytes as f64 / size as f64;
            return if bytes.is_multiple_of(size) {
                format!("{} {unit}", bytes / size)
            } else {
                format!("{v:.1} {unit}")
            };
        }
    }
    format!("{bytes} bytes")
}

fn too_large(size: u64, limit: u64) -> io::Error {
    io::Error::new(io::ErrorKind::FileTooLarge, TooLarge { size, limit })
}

/// Reads a UTF-8 text file of at most `limit` bytes. A larger file is refused before it is read
/// (from its metadata) with an [`io::ErrorKind::FileTooLarge`] error carrying [`TooLarge`]; so is
/// one that turns out larger while it is read. Text that is not UTF-8 is an
/// [`io::ErrorKind::InvalidData`] error, as with [`std::fs::read_to_string`].
pub fn read_to_string_capped(path: impl AsRef<Path>, limit: u64) -> io::Result<String> {
    let file = File::open(path.as_ref())?;
    let size = file.metadata()?.len();
    if size > limit {
        return Err(too_large(size, limit));
    }
    let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64, limit));
    }
    String::from_utf8(bytes).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
}

/// Distinguishes the temporary files of one process.
static COUNTER: AtomicU64 = AtomicU64::new(0);

/// The prefix of the temporary files of `name` (`.NAME.tmp-`).
fn temporary_prefix(name: &str) -> String {
    format!(".{name}.tmp-")
}

/// Writes `contents` to `path` atomically (see the [module docs](self)): a temporary file in the
/// same folder, `fsync`, rename over `path`, `fsync` of the folder. On an error the temporary file
/// is removed and `path` is left as it was.
pub fn write_atomic(path: impl AsRef<Path>, contents: &[u8]) -> io::Result<()> {
    let path = path.as_ref();
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("{} names no file", path.display()),
            )
        })?
        .to_string();
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(
        "{}{}-{n}",
        temporary_prefix(&name),
        std::process::id()
    ));
    let written = (|| {
        let mut file = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        file.write_all(contents)?;
        file.sync_all()
    })();
    if let Err(e) = written {
        let _ = fs::remove_file(&tmp);
        return Err(e);
    }
    fault_point(&name);
    if let Err(e) = fs::rename(&tmp, path) {
        let _ = fs::remove_file(&tmp);
        return Err(e);
    }
    // The rename is durable once the folder's entry is; some file systems cannot sync a folder,
    // which costs durability after a power loss only, never atomicity.
    if let Ok(d) = File::open(&dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// Aborts the process if [`FAULT_ENV`] names this file (see the [module docs](self)).
fn fault_point(name: &str) {
    if let Some(wanted) = std::env::var_os(FAULT_ENV) {
        if wanted == "*" || wanted == name {
            eprintln!("{FAULT_ENV}: aborting before renaming {name} into place");
            std::process::abort();
        }
    }
}

/// Removes, in `dir`, the temporary files that killed [`write_atomic`] calls for files called
/// `names` left behind. Returns how many it removed.
pub fn remove_stale_temporaries(dir: &Path, names: &[&str]) -> io::Result<usize> {
    let mut removed = 0;
    let entries = match fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(0),
        Err(e) => return Err(e),
    };
    for entry in entries {
        let entry = entry?;
        let file_name = entry.file_name();
        let Some(file_name) = file_name.to_str() else {
            continue;
        };
        let stale = names
            .iter()
            .any(|n| file_name.starts_with(&temporary_prefix(n)));
        if stale && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("rccs-files-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).expect("scratch dir");
        dir
    }

    #[test]
    fn atomic_writes_replace_and_leave_no_temporary() {
        let dir = scratch("replace");
        let path = dir.join("out.json");
        write_atomic(&path, b"{\"old\": 1}").expect("first");
        write_atomic(&path, b"{\"new\": 2}").expect("second");
        assert_eq!(fs::read_to_string(&path).unwrap(), "{\"new\": 2}");
        let names: Vec<String> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["out.json"]);
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_failed_write_leaves_the_old_file() {
        let dir = scratch("fail");
        let path = dir.join("sub");
        // A directory of that name cannot be replaced by a file: the rename fails.
        fs::create_dir_all(path.join("inner")).unwrap();
        assert!(write_atomic(&path, b"x").is_err());
        assert!(path.join("inner").is_dir());
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 1, "no temporary left");
        assert!(write_atomic(dir.join("missing/file.txt"), b"x").is_err());
        assert!(write_atomic(Path::new("/"), b"x").is_err());
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn stale_temporaries_are_removed_by_name() {
        let dir = scratch("stale");
        fs::write(dir.join(".plan.json.tmp-1-0"), "partial").unwrap();
        fs::write(dir.join(".other.txt.tmp-1-0"), "not ours").unwrap();
        fs::write(dir.join("plan.json"), "{}").unwrap();
        assert_eq!(remove_stale_temporaries(&dir, &["plan.json"]).unwrap(), 1);
        assert!(dir.join(".other.txt.tmp-1-0").exists());
        assert!(dir.join("plan.json").exists());
        assert_eq!(
            remove_stale_temporaries(&dir.join("none"), &["x"]).unwrap(),
            0
        );
        let _ = fs::remove_dir_all(&dir);
    }

    /// A sparse file: its metadata says 8 GiB, so it is refused before a byte is read.
    #[test]
    fn oversized_files_are_refused_before_reading() {
        let dir = scratch("sparse");
        let path = dir.join("huge.toml");
        let f = File::create(&path).unwrap();
        f.set_len(8 << 30).unwrap();
        drop(f);
        let err = read_to_string_capped(&path, limits::SCENARIO).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::FileTooLarge);
        let text = err.to_string();
        assert!(
            text.contains("8 GiB") && text.contains("16 MiB limit"),
            "{text}"
        );
        let _ = fs::remove_dir_all(&dir);
    }

    /// A device whose metadata says nothing: the read stops past the cap.
    #[test]
    fn endless_files_are_cut_at_the_cap() {
        let err = read_to_string_capped("/dev/zero", 1000).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::FileTooLarge);
        assert!(err.to_string().contains("1001 bytes"), "{err}");
    }

    #[test]
    fn sizes_read_as_people_write_them() {
        assert_eq!(human(512), "512 bytes");
        assert_eq!(human(16 << 20), "16 MiB");
        assert_eq!(human(3 << 29), "1.5 GiB");
    }
}
