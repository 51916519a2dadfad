//! CSV: one row per record, the header from the field names.

use super::Exporter;
use serde::Serialize;

pub struct CsvExporter;

impl Exporter for CsvExporter {
    fn export<T: Serialize>(&self, rows: &[T]) -> anyhow::Result<Vec<u8>> {
        let mut out = Vec::new();
        write(rows, &mut out)?;
        Ok(out)
    }
}

/// The CSV of `rows`, streamed into `out`.
pub fn write<T: Serialize>(rows: &[T], out: &mut dyn std::io::Write) -> anyhow::Result<()> {
    let mut w = ::csv::Writer::from_writer(out);
    for r in rows {
        w.serialize(r)?;
    }
    w.flush()?;
    Ok(())
}
