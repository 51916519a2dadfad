//! Files written whole or not at all: a temporary file beside the target, then a rename.

use anyhow::Context;
use std::io::Write;
use std::path::Path;

pub fn write_atomic(path: &Path, bytes: &[u8], flag: &str) -> anyhow::Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let ctx = || format!("{flag} {}: cannot write", path.display());
    let mut tmp = tempfile::NamedTempFile::new_in(dir).with_context(ctx)?;
    tmp.write_all(bytes).with_context(ctx)?;
    tmp.flush().with_context(ctx)?;
    tmp.persist(path).map_err(|e| e.error).with_context(ctx)?;
    Ok(())
}

/// Fail early, before a long run, if `path` cannot be written.
pub fn check_writable(path: &Path, flag: &str) -> anyhow::Result<()> {
    if path.is_dir() {
        anyhow::bail!("{flag} {}: is a directory", path.display());
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    tempfile::NamedTempFile::new_in(dir)
        .with_context(|| format!("{flag} {}: cannot write", path.display()))?;
    Ok(())
}
