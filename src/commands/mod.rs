//! One module per subcommand: its flags, their validation, and its run.

pub mod compare;
pub mod completions;
pub mod config;
pub mod fit_h;
pub mod golden;
pub mod man;
pub mod merge;
pub mod optimize;
pub mod paper;
pub mod quantize;
pub mod render;
pub mod rtl;
pub mod span;
pub mod spans;
pub mod sweep;
pub mod trace;

/// Write a command's output to stdout (see [`crate::output::stdout`] for the policy).
pub fn print_bytes(bytes: &[u8]) -> anyhow::Result<()> {
    Ok(crate::output::stdout::print(bytes)?)
}
