//! The one way spanshade prints. Everything meant for stdout goes through [`print`] (or
//! [`stream`]); notes and warnings go to stderr through [`note`].
//!
//! Policy: a closed pipe (`spanshade paper | head -1`) ends the program quietly with exit 0,
//! as `SIGPIPE` would end a C tool; any other write error (a full disk, a closed descriptor)
//! is one `Error:` line on stderr and a non-zero exit. `print!`/`println!`/`eprint!`/`eprintln!`
//! are refused by clippy (`clippy.toml`) everywhere else.

use super::recording::Recording;
use std::io::{self, Write};

/// Stdout could not be written (other than a closed pipe, which is [`is_closed_pipe`]). The
/// OS error is the source, not part of the message: the CLI's `{:#}` prints it once, after a
/// colon (as for [`super::file::WriteError`]).
#[derive(Debug, thiserror::Error)]
#[error("stdout: cannot write")]
pub struct StdoutError(#[source] pub io::Error);

/// Write `bytes` to stdout and flush.
pub fn print(bytes: &[u8]) -> Result<(), StdoutError> {
    let mut out = io::stdout().lock();
    out.write_all(bytes)
        .and_then(|()| out.flush())
        .map_err(StdoutError)
}

/// stdout as a stream, for output too large to hold: `write` gets a buffered writer, flushed
/// at the end. The same policy as [`print`] (a failed write is a [`StdoutError`], a closed
/// pipe among them: see [`is_closed_pipe`]).
pub fn stream(write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>) -> anyhow::Result<()> {
    let mut out = Recording::new(io::BufWriter::with_capacity(1 << 16, io::stdout().lock()));
    let r = write(&mut out).and_then(|()| Ok(out.flush()?));
    match (r, out.failed) {
        (Ok(()), _) => Ok(()),
        // the write error itself, whatever the layer above made of it
        (Err(_), Some(e)) => Err(StdoutError(e).into()),
        (Err(e), None) => Err(e),
    }
}

/// [`print`] for text.
pub fn print_str(text: &str) -> Result<(), StdoutError> {
    print(text.as_bytes())
}

/// A line on stderr (a note, a warning, a summary). If stderr itself cannot be written there is
/// nowhere left to say so, and the result on stdout or in the files still stands.
pub fn note(line: &str) {
    let mut err = io::stderr().lock();
    let _ = err.write_all(line.as_bytes());
    if !line.ends_with('\n') {
        let _ = err.write_all(b"\n");
    }
}

/// Text on stderr as it is (no newline added).
pub fn note_raw(text: &str) {
    let _ = io::stderr().lock().write_all(text.as_bytes());
}

/// Whether an error came from writing into a pipe whose reader has gone (`| head`): the
/// program then stops quietly with exit 0.
pub fn is_closed_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<io::Error>()
            .is_some_and(|io| io.kind() == io::ErrorKind::BrokenPipe)
    })
}
