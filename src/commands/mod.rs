//! One module per subcommand: its flags, their validation, and its run.

pub mod config;
pub mod golden;
pub mod paper;
pub mod quantize;
pub mod rtl;
pub mod span;
pub mod sweep;
pub mod trace;

use std::io::Write;

/// Write a command's output to stdout, turning a closed pipe into a quiet success.
pub fn print_bytes(bytes: &[u8]) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}
