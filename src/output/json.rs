//! JSON: an array of objects, fields in record order.

use super::Exporter;
use serde::Serialize;

pub struct JsonExporter;

impl Exporter for JsonExporter {
    fn export<T: Serialize>(&self, rows: &[T]) -> anyhow::Result<Vec<u8>> {
        let mut out = Vec::new();
        write(rows, &mut out)?;
        Ok(out)
    }
}

/// The JSON of `rows`, streamed into `out`.
pub fn write<T: Serialize>(rows: &[T], out: &mut dyn std::io::Write) -> anyhow::Result<()> {
    serde_json::to_writer_pretty(&mut *out, rows)?;
    out.write_all(b"\n")?;
    Ok(())
}
