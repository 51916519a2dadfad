//! `spanshade merge`: shard outputs of one sweep into the one-machine output.

use crate::output::file::{check_writable, write_file};
use crate::output::stdout::note_raw;
use crate::sweep::answer::answer;
use crate::sweep::merge::merge;
use std::path::PathBuf;

#[derive(clap::Args, Debug, Clone)]
pub struct MergeArgs {
    /// The shard outputs (`sweep --shard K/N --format csv|json --output ...`), in any order.
    #[arg(value_name = "SHARD", required = true)]
    pub shards: Vec<PathBuf>,
    /// Write the merged output to FILE instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Nothing on stderr.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

pub fn run(a: MergeArgs) -> anyhow::Result<()> {
    if let Some(p) = &a.output {
        check_writable(p, "--output")?;
    }
    let m = merge(&a.shards)?;
    match &a.output {
        Some(p) => write_file(p, "--output", &m.bytes)?,
        None => super::print_bytes(&m.bytes)?,
    }
    if !a.quiet {
        let rows = m.rows()?;
        note_raw(&format!(
            "merged {} shards, {} design points{}",
            a.shards.len(),
            rows.len(),
            answer(&rows, m.target()?, &m.definition.workload)
        ));
    }
    Ok(())
}
