//! JSON: an array of objects, fields in record order.

use super::Exporter;
use serde::Serialize;

pub struct JsonExporter;

impl Exporter for JsonExporter {
    fn export<T: Serialize>(&self, rows: &[T]) -> anyhow::Result<Vec<u8>> {
        let mut out = serde_json::to_vec_pretty(rows)?;
        out.push(b'\n');
        Ok(out)
    }
}
