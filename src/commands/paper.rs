//! `spanshade paper`: the paper's accuracy claims beside this project's own measurements.

use crate::output::{render, OutputFormat};
use crate::paper::{measure_claims, speed_rows, ClaimRow, Grid};
use std::time::Duration;

#[derive(clap::Args, Debug)]
pub struct PaperArgs {
    /// Output: a table, CSV (columns id,claim,paper,measured,holds) or JSON.
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
    /// Leave out the speed rows (their built-in timing takes about a second and varies).
    #[arg(long)]
    pub no_timing: bool,
}

pub fn run(a: PaperArgs) -> anyhow::Result<()> {
    let grid = Grid::default();
    let mut rows: Vec<ClaimRow> = measure_claims(&grid);
    if !a.no_timing {
        rows.extend(speed_rows(&crate::speed::indicative_ratios(
            Duration::from_millis(150),
        )));
    }
    let mut out = Vec::new();
    if a.format == OutputFormat::Table {
        out.extend_from_slice(format!("{}\n", grid.describe()).as_bytes());
    }
    let failed: Vec<&str> = rows
        .iter()
        .filter(|r| r.holds == "no")
        .map(|r| r.id.as_str())
        .collect();
    out.extend(render(a.format, &rows)?);
    if !failed.is_empty() && a.format == OutputFormat::Table {
        out.extend_from_slice(
            format!("claims that do not hold here: {}\n", failed.join(", ")).as_bytes(),
        );
    }
    super::print_bytes(&out)
}
