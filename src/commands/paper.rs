//! `spanshade paper`: the paper's accuracy claims beside this project's own measurements.

use crate::output::{render, OutputFormat};
use crate::paper::{measure_claims, speed_rows, ClaimRow, Grid, SPEED_NOTE};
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
    let body = render(a.format, &rows)?;
    if a.format != OutputFormat::Table {
        return super::print_bytes(&body);
    }
    // A table is for a reader: the grid above it, the notes below it.
    let mut out = format!("{}\n", grid.describe()).into_bytes();
    out.extend_from_slice(&body);
    if !a.no_timing {
        out.extend_from_slice(format!("{SPEED_NOTE}\n").as_bytes());
    }
    let failed: Vec<&str> = rows
        .iter()
        .filter(|r| r.holds == Some(false))
        .map(|r| r.id.as_str())
        .collect();
    if !failed.is_empty() {
        out.extend_from_slice(b"claims that do not hold here:");
        // one id per line once they no longer fit on one
        let one_line = failed.join(", ");
        if one_line.len() <= 48 {
            out.extend_from_slice(format!(" {one_line}\n").as_bytes());
        } else {
            out.push(b'\n');
            for id in failed {
                out.extend_from_slice(format!("  {id}\n").as_bytes());
            }
        }
    }
    super::print_bytes(&out)
}
