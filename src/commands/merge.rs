//! `spanshade merge`: shard outputs of one sweep into the one-machine output.

use crate::atomic_file::{check_writable, write_atomic};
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
        Some(p) => write_atomic(p, &m.bytes, "--output")?,
        None => super::print_bytes(&m.bytes)?,
    }
    if !a.quiet {
        let rows = m.rows()?;
        eprint!(
            "merged {} shards, {} design points{}",
            a.shards.len(),
            rows.len(),
            answer(&rows, m.target()?, &m.definition.workload)
        );
    }
    Ok(())
}
