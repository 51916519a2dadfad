//! CSV: one row per record, the header from the field names.

use super::Exporter;
use serde::Serialize;

pub struct CsvExporter;

impl Exporter for CsvExporter {
    fn export<T: Serialize>(&self, rows: &[T]) -> anyhow::Result<Vec<u8>> {
        let mut w = ::csv::Writer::from_writer(Vec::new());
        for r in rows {
            w.serialize(r)?;
        }
        w.into_inner().map_err(|e| anyhow::anyhow!("csv: {e}"))
    }
}
