//! Everything the program puts out: the one file writer ([`file`]), the one stdout writer
//! ([`stdout`]), and the output formats for row records.
//!
//! A command builds a `Vec` of serde records; [`render`] turns them into a readable table, CSV
//! (header from the field names) or JSON (an array of objects with the same fields).

mod csv;
pub mod file;
pub mod flags;
mod json;
mod recording;
pub mod stdout;
mod table;

use serde::Serialize;

/// `--format` of the commands that print records.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum OutputFormat {
    #[default]
    Table,
    Csv,
    Json,
}

/// An exporter turns records into the bytes of one output format.
pub trait Exporter {
    fn export<T: Serialize>(&self, rows: &[T]) -> anyhow::Result<Vec<u8>>;
}

/// The records in `format`.
pub fn render<T: Serialize>(format: OutputFormat, rows: &[T]) -> anyhow::Result<Vec<u8>> {
    match format {
        OutputFormat::Table => table::TableExporter.export(rows),
        OutputFormat::Csv => csv::CsvExporter.export(rows),
        OutputFormat::Json => json::JsonExporter.export(rows),
    }
}

/// The records in `format`, streamed into `w` (the same bytes as [`render`]): CSV and JSON
/// row by row, without holding the output; a table needs every row first, so it is rendered
/// whole.
pub fn render_to<T: Serialize>(
    format: OutputFormat,
    rows: &[T],
    w: &mut dyn std::io::Write,
) -> anyhow::Result<()> {
    match format {
        OutputFormat::Table => w.write_all(&render(format, rows)?)?,
        OutputFormat::Csv => csv::write(rows, w)?,
        OutputFormat::Json => json::write(rows, w)?,
    }
    Ok(())
}

/// A float for a human: 6 significant digits, exponent form only when very small or large.
pub fn human_f64(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return v.to_string();
    }
    let a = v.abs();
    if (1e-4..1e6).contains(&a) {
        let digits = (5 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.digits$}")
    } else {
        format!("{v:.5e}")
    }
}
