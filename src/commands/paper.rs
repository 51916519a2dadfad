//! `spanshade paper`: the paper's accuracy claims beside this project's own measurements.

use crate::output::{render, OutputFormat};
use crate::paper::{measure_claims, ClaimRow, Grid};

#[derive(clap::Args, Debug)]
pub struct PaperArgs {
    /// Output: a table, CSV (columns id,claim,paper,measured,holds) or JSON.
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
}

pub fn run(a: PaperArgs) -> anyhow::Result<()> {
    let grid = Grid::default();
    let rows: Vec<ClaimRow> = measure_claims(&grid);
    if a.format == OutputFormat::Table {
        println!("{}", grid.describe());
    }
    let failed: Vec<&str> = rows
        .iter()
        .filter(|r| r.holds == "no")
        .map(|r| r.id.as_str())
        .collect();
    super::print_bytes(&render(a.format, &rows)?)?;
    if !failed.is_empty() && a.format == OutputFormat::Table {
        println!("claims that do not hold here: {}", failed.join(", "));
    }
    Ok(())
}
