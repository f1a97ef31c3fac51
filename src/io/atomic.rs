//! Saving without losing what was there: every file the library writes goes
//! to a temporary beside its target, is synced, and is renamed over the
//! target. A reader sees the old file or the whole new one, never a part; on
//! any failure (a full disk, a file-size limit, a folder that is not there)
//! the temporary is removed and the old file is left as it was.

use std::fs::{self, File, OpenOptions};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{Error, Result};

/// Writes `bytes` to `path` atomically (see the module docs).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    replace_file(path, |file, _| file.write_all(bytes))
}

/// Replaces `path` with what `write` puts in a new temporary file beside it
/// (given both as an open file and as its path, for writers that want a
/// path: the temporary keeps `path`'s extension). The temporary is synced,
/// takes the permissions of the file it replaces, and is renamed over
/// `path`; on any error it is removed and `path` is untouched.
pub fn replace_file(path: &Path, write: impl FnOnce(&mut File, &Path) -> std::io::Result<()>) -> Result<()> {
    let io = |e: std::io::Error| Error::Io { file: path.display().to_string(), message: e.to_string() };
    let (mut file, temp) = create_temp(path).map_err(io)?;
    let done = write(&mut file, &temp)
        .and_then(|()| file.flush())
        .and_then(|()| file.sync_all())
        .and_then(|()| match fs::metadata(path) {
            Ok(old) if old.is_file() => fs::set_permissions(&temp, old.permissions()),
            _ => Ok(()),
        })
        .and_then(|()| {
            drop(file);
            fs::rename(&temp, path)
        });
    match done {
        Ok(()) => {
            // the rename itself, durable: sync the folder (best effort; some
            // file systems cannot open a folder for it)
            if let Ok(dir) = File::open(folder_of(path)) {
                let _ = dir.sync_all();
            }
            Ok(())
        }
        Err(e) => {
            let _ = fs::remove_file(&temp);
            Err(io(e))
        }
    }
}

fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A new file beside `path`, `.NAME.posewarp-PID-N.tmp.EXT`, made with
/// `create_new` so no other file is ever opened in its place.
fn create_temp(path: &Path) -> std::io::Result<(File, PathBuf)> {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let name = path.file_name().ok_or_else(|| std::io::Error::other("the path names no file"))?;
    let ext = path.extension().map(|e| format!(".{}", e.to_string_lossy())).unwrap_or_default();
    loop {
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let temp =
            folder_of(path).join(format!(".{}.posewarp-{}-{n}.tmp{ext}", name.to_string_lossy(), std::process::id()));
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(f) => return Ok((f, temp)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}
