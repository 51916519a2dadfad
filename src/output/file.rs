//! The one way spanshade writes a file. Every output (sweep results, golden sets, trace VCDs and
//! savefiles, plots, configs, anything added later) goes through this module, with one policy:
//!
//! * **A path that does not exist, or a regular file**: the bytes go to a temporary file in the
//!   same folder (`.NAME.PID.K.tmp`), which is `sync_all`ed and then renamed over the target, so a
//!   reader sees the old file or the new one, never a mix, and a crash or a full disk leaves the
//!   old file as it was. An existing file keeps its permission bits (and, where we may, its
//!   owner); a new one gets the usual `0666 & !umask`.
//! * **A symlink**: the same, applied to the file it points to (followed to the end of its
//!   chain); the link stays a link.
//! * **Anything else** (character or block device, FIFO, socket, `/dev/stdout`, `/proc/self/fd/N`):
//!   opened and written directly, in order; never renamed over, never created beside.
//!   `/dev/stdout` (and `/dev/fd/1`, `/proc/self/fd/1`) is written through the process's own
//!   stdout, so a shell's `>>` or a pipe behave as for plain stdout.
//! * **Errors** (ENOSPC, EACCES, EISDIR, a missing folder, ...) name the path and the flag that
//!   gave it; a failed write leaves the old file untouched and no temporary file behind.
//!
//! Three ways in:
//! * [`write_file`]: whole bytes at once.
//! * [`FileWriter`]: a streaming [`Write`] (the trace VCD); nothing appears at the path until
//!   [`FileWriter::commit`]; dropping it uncommitted removes the temporary file.
//! * [`Incremental`]: a file re-written as results come in (the sweep's `--output`): each
//!   [`Incremental::update`] replaces `FILE.partial`, and only [`Incremental::finish`] writes FILE
//!   and removes `FILE.partial`, so nothing named FILE ever looks complete and is not. A target
//!   that is not a regular file (a device, a FIFO) gets no `.partial`: it is written once, at the
//!   end.

use super::recording::Recording;
use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};

/// A write failure, naming the flag and the path (the OS error follows as its source, which
/// the CLI's `{:#}` prints after a colon).
#[derive(Debug, thiserror::Error)]
#[error("{flag} {}: {what}", path.display())]
pub struct WriteError {
    pub flag: String,
    pub path: PathBuf,
    pub what: &'static str,
    #[source]
    pub source: io::Error,
}

fn err(flag: &str, path: &Path, what: &'static str) -> impl FnOnce(io::Error) -> WriteError {
    let (flag, path) = (flag.to_string(), path.to_path_buf());
    move |source| WriteError {
        flag,
        path,
        what,
        source,
    }
}

/// Where the bytes for a path go, by the policy above.
#[derive(Debug, Clone)]
enum Target {
    /// Temp file in `path`'s folder, renamed over `path`; `existing` is the file's metadata if
    /// there is one.
    Replace {
        path: PathBuf,
        existing: Option<fs::Metadata>,
    },
    /// The process's own stdout.
    Stdout,
    /// Opened and written in place (device, FIFO, socket, a /proc fd link).
    Direct { path: PathBuf, append: bool },
}

/// Follow `path` through its symlinks and decide how to write it.
fn resolve(path: &Path, flag: &str) -> Result<Target, WriteError> {
    if is_stdout_name(path) {
        return Ok(Target::Stdout);
    }
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        // Links through /proc (what /dev/stdout and /dev/fd/N point to) name open files,
        // pipes and sockets, not folders to put a temporary file in: open them as they are.
        if p.starts_with("/proc") || p.starts_with("/dev/fd") {
            return Ok(Target::Direct {
                path: path.to_path_buf(),
                append: true,
            });
        }
        match fs::symlink_metadata(&p) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                return Ok(Target::Replace {
                    path: p,
                    existing: None,
                })
            }
            Err(e) => return Err(err(flag, path, "cannot write")(e)),
            Ok(m) if m.file_type().is_symlink() => {
                let to = fs::read_link(&p).map_err(err(flag, path, "cannot read the link"))?;
                p = match p.parent() {
                    Some(dir) => dir.join(to),
                    None => to,
                };
            }
            Ok(m) if m.is_file() => {
                return Ok(Target::Replace {
                    path: p,
                    existing: Some(m),
                })
            }
            Ok(m) if m.is_dir() => {
                return Err(err(flag, path, "cannot write")(io::Error::other(
                    "is a directory",
                )))
            }
            Ok(_) => {
                return Ok(Target::Direct {
                    path: p,
                    append: false,
                })
            }
        }
    }
    Err(err(flag, path, "cannot write")(io::Error::other(
        "too many levels of symbolic links",
    )))
}

fn is_stdout_name(path: &Path) -> bool {
    ["/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"]
        .iter()
        .any(|s| path == Path::new(s))
}

/// Whether `path` is written by temporary file and rename (it does not exist, or is a regular
/// file, or a symlink to one), as opposed to in place.
pub fn is_replaced(path: &Path) -> bool {
    matches!(resolve(path, ""), Ok(Target::Replace { .. }))
}

/// The folder a temporary file for `path` goes in.
fn folder(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A temporary file being written beside its target; removed on drop unless persisted.
struct Temp {
    file: Option<File>,
    path: PathBuf,
}

impl Drop for Temp {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = fs::remove_file(&self.path);
        }
    }
}

/// A temporary file beside `target` (`.NAME.PID.K.tmp`), with the permissions the result
/// should have.
fn temp_beside(
    target: &Path,
    existing: Option<&fs::Metadata>,
    flag: &str,
    shown: &Path,
) -> Result<Temp, WriteError> {
    use std::os::unix::fs::OpenOptionsExt;
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let name = target.file_name().unwrap_or(target.as_os_str());
    let (file, path) = loop {
        let mut tmp_name = OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(
            ".{}.{}.tmp",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        ));
        let path = folder(target).join(tmp_name);
        // A new file: the kernel applies the umask to 0666 at creation, as for any program.
        let mode = existing.map_or(0o666, |m| m.permissions().mode() & 0o7777);
        match OpenOptions::new()
            .write(true)
            .create_new(true)
            .mode(mode)
            .open(&path)
        {
            Ok(f) => break (f, path),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(err(flag, shown, "cannot create a file in its folder")(e)),
        }
    };
    let tmp = Temp {
        file: Some(file),
        path,
    };
    if let Some(m) = existing {
        let f = tmp.file.as_ref().expect("just opened");
        // Exactly the old bits (the umask applied at creation may have cleared some).
        f.set_permissions(m.permissions())
            .map_err(err(flag, shown, "cannot set permissions"))?;
        // Keep the owner when someone else's file is rewritten (root can; others cannot
        // change the owner, and then the file is theirs: nothing to keep).
        let _ = std::os::unix::fs::fchown(f, Some(m.uid()), Some(m.gid()));
    }
    Ok(tmp)
}

impl Write for Temp {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.file.as_mut().expect("open until persisted").write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.file.as_mut().expect("open until persisted").flush()
    }
}

/// Durably put `tmp` at `target`: sync, rename, sync the folder.
fn commit_temp(mut tmp: Temp, target: &Path, flag: &str, shown: &Path) -> Result<(), WriteError> {
    let file = tmp.file.as_ref().expect("open until persisted");
    file.sync_all().map_err(err(flag, shown, "cannot write"))?;
    fs::rename(&tmp.path, target).map_err(err(flag, shown, "cannot rename into place"))?;
    tmp.file = None;
    // The rename is durable once the folder is; not every file system lets a folder be synced.
    if let Ok(dir) = File::open(folder(target)) {
        let _ = dir.sync_all();
    }
    Ok(())
}

fn open_direct(path: &Path, append: bool, flag: &str, shown: &Path) -> Result<File, WriteError> {
    let mut o = OpenOptions::new();
    if append {
        o.append(true);
    } else {
        o.write(true);
    }
    o.open(path).map_err(err(flag, shown, "cannot open"))
}

/// Write `bytes` to `path` by the module's policy; `flag` names where the path came from in errors.
pub fn write_file(path: &Path, flag: &str, bytes: &[u8]) -> Result<(), WriteError> {
    let mut w = FileWriter::create(path, flag)?;
    w.write_all(bytes)
        .map_err(err(flag, path, "cannot write"))?;
    w.commit()
}

/// Fail early, before a long run, if `path` cannot be written: a folder, a missing folder, a
/// folder we may not create files in. Creates nothing that stays.
pub fn check_writable(path: &Path, flag: &str) -> Result<(), WriteError> {
    match resolve(path, flag)? {
        Target::Replace { path: t, existing } => {
            temp_beside(&t, existing.as_ref(), flag, path).map(drop)
        }
        Target::Stdout => Ok(()),
        // Opening a FIFO blocks until a reader comes; it is opened when there is something to say.
        Target::Direct { .. } => Ok(()),
    }
}

/// Create `dir` and its parents (a golden set's folder), naming `flag` on failure.
pub fn create_dir_all(dir: &Path, flag: &str) -> Result<(), WriteError> {
    fs::create_dir_all(dir).map_err(err(flag, dir, "cannot create the folder"))
}

enum Sink {
    Temp {
        tmp: BufWriter<Temp>,
        target: PathBuf,
    },
    Direct(BufWriter<File>),
    Stdout(BufWriter<io::Stdout>),
}

/// A streaming writer to one output path: temp + rename for files (at [`commit`](Self::commit)),
/// in place for devices and FIFOs. Dropped without `commit`, a temporary file is removed.
pub struct FileWriter {
    sink: Sink,
    path: PathBuf,
    flag: String,
}

impl FileWriter {
    pub fn create(path: &Path, flag: &str) -> Result<FileWriter, WriteError> {
        let sink = match resolve(path, flag)? {
            Target::Replace { path: t, existing } => Sink::Temp {
                tmp: BufWriter::with_capacity(
                    1 << 16,
                    temp_beside(&t, existing.as_ref(), flag, path)?,
                ),
                target: t,
            },
            Target::Direct { path: p, append } => Sink::Direct(BufWriter::with_capacity(
                1 << 16,
                open_direct(&p, append, flag, path)?,
            )),
            Target::Stdout => Sink::Stdout(BufWriter::with_capacity(1 << 16, io::stdout())),
        };
        Ok(FileWriter {
            sink,
            path: path.to_path_buf(),
            flag: flag.to_string(),
        })
    }

    /// The path this writer was created for (for messages).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Finish the file: flush, and for a regular target sync and rename it into place.
    pub fn commit(self) -> Result<(), WriteError> {
        let (flag, path) = (self.flag.as_str(), self.path.as_path());
        match self.sink {
            Sink::Temp { tmp, target } => {
                let tmp = tmp
                    .into_inner()
                    .map_err(|e| err(flag, path, "cannot write")(e.into_error()))?;
                commit_temp(tmp, &target, flag, path)
            }
            Sink::Direct(mut f) => {
                f.flush().map_err(err(flag, path, "cannot write"))?;
                Ok(())
            }
            Sink::Stdout(mut s) => s.flush().map_err(err(flag, path, "cannot write")),
        }
    }
}

impl Write for FileWriter {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.sink {
            Sink::Temp { tmp, .. } => tmp.write(buf),
            Sink::Direct(f) => f.write(buf),
            Sink::Stdout(s) => s.write(buf),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.sink {
            Sink::Temp { tmp, .. } => tmp.flush(),
            Sink::Direct(f) => f.flush(),
            Sink::Stdout(s) => s.flush(),
        }
    }
}

/// An output re-written as results come in: `FILE.partial` while running, FILE at the end.
pub struct Incremental {
    path: PathBuf,
    flag: String,
    /// `FILE.partial` for a file target; `None` for a device or FIFO (written once, at the end).
    partial: Option<PathBuf>,
}

impl Incremental {
    /// Check `path` can be written (see [`check_writable`]) and plan its `.partial`.
    pub fn new(path: &Path, flag: &str) -> Result<Incremental, WriteError> {
        check_writable(path, flag)?;
        let partial = is_replaced(path).then(|| partial_path(path));
        Ok(Incremental {
            path: path.to_path_buf(),
            flag: flag.to_string(),
            partial,
        })
    }

    /// Where the results so far are written while running (`None`: nowhere until the end).
    pub fn partial(&self) -> Option<&Path> {
        self.partial.as_deref()
    }

    /// Replace `FILE.partial` with the results so far (nothing for a non-file target).
    pub fn update(&self, bytes: &[u8]) -> Result<(), WriteError> {
        match &self.partial {
            Some(p) => write_file(p, &self.flag, bytes),
            None => Ok(()),
        }
    }

    /// [`update`](Self::update) by a function that streams the bytes (for results too large
    /// to hold twice): `FILE.partial` is replaced only if it returns `Ok`.
    pub fn update_with(
        &self,
        write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        match &self.partial {
            Some(p) => stream_into(p, &self.flag, write),
            None => Ok(()),
        }
    }

    /// [`finish`](Self::finish) by a function that streams the bytes: FILE is replaced only if
    /// it returns `Ok`.
    pub fn finish_with(
        self,
        write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        stream_into(&self.path, &self.flag, write)?;
        Ok(self.remove_partial()?)
    }

    /// Write the finished output to FILE and remove `FILE.partial`.
    pub fn finish(self, bytes: &[u8]) -> Result<(), WriteError> {
        write_file(&self.path, &self.flag, bytes)?;
        self.remove_partial()
    }

    fn remove_partial(&self) -> Result<(), WriteError> {
        if let Some(p) = &self.partial {
            match fs::remove_file(p) {
                Err(e) if e.kind() != io::ErrorKind::NotFound => {
                    return Err(err(&self.flag, p, "cannot remove")(e))
                }
                _ => {}
            }
        }
        Ok(())
    }
}

/// A [`FileWriter`] to `path` fed by `write`, committed if it succeeds; a failed write is a
/// [`WriteError`] naming the flag and the path, whatever the serializer made of it.
fn stream_into(
    path: &Path,
    flag: &str,
    write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let mut w = Recording::new(FileWriter::create(path, flag)?);
    match (write(&mut w).and_then(|()| Ok(w.flush()?)), w.failed.take()) {
        (Ok(()), _) => {}
        (Err(_), Some(e)) => return Err(err(flag, path, "cannot write")(e).into()),
        (Err(e), None) => return Err(e),
    }
    Ok(w.into_inner().commit()?)
}

/// `FILE.partial` for FILE.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_os_string();
    s.push(".partial");
    PathBuf::from(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incremental_writes_only_the_partial_until_finished() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r.csv");
        fs::write(&out, "previous run\n").unwrap();
        let inc = Incremental::new(&out, "--output").unwrap();
        assert_eq!(inc.partial(), Some(partial_path(&out).as_path()));
        inc.update(b"row 1\n").unwrap();
        inc.update(b"row 1\nrow 2\n").unwrap();
        assert_eq!(fs::read(partial_path(&out)).unwrap(), b"row 1\nrow 2\n");
        assert_eq!(fs::read(&out).unwrap(), b"previous run\n");
        inc.finish(b"all rows\n").unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"all rows\n");
        assert!(!partial_path(&out).exists());
    }

    #[test]
    fn an_uncommitted_writer_leaves_nothing_behind() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("t.vcd");
        let mut w = FileWriter::create(&out, "--out").unwrap();
        w.write_all(b"half a trace").unwrap();
        drop(w);
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    #[test]
    fn errors_name_the_flag_and_the_path() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_file(&dir.path().join("no/such/dir/x"), "--plot", b"x").unwrap_err();
        let msg = format!("{e}");
        assert!(
            msg.starts_with("--plot ") && msg.contains("no/such/dir/x"),
            "{msg}"
        );
        assert_eq!(e.source.kind(), io::ErrorKind::NotFound);
    }
}
