//! A plain aligned text table for a terminal: numbers right-aligned, floats shortened.

use super::{human_f64, Exporter};
use serde::Serialize;
use serde_json::Value;

pub struct TableExporter;

fn cell(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Number(n) if n.is_f64() => human_f64(n.as_f64().unwrap_or(f64::NAN)),
        Value::Null => "-".to_string(),
        other => other.to_string(),
    }
}

impl Exporter for TableExporter {
    fn export<T: Serialize>(&self, rows: &[T]) -> anyhow::Result<Vec<u8>> {
        let mut header: Vec<String> = Vec::new();
        let mut body: Vec<Vec<(String, bool)>> = Vec::new();
        for r in rows {
            let Value::Object(map) = serde_json::to_value(r)? else {
                anyhow::bail!("table rows must be records");
            };
            if header.is_empty() {
                header = map.keys().cloned().collect();
            }
            body.push(map.values().map(|v| (cell(v), v.is_number())).collect());
        }
        Ok(format_table(&header, &body).into_bytes())
    }
}

/// Columns padded to their widest cell; `(text, right_align)` per cell.
pub fn format_table(header: &[String], body: &[Vec<(String, bool)>]) -> String {
    let mut widths: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for row in body {
        for (i, (c, _)) in row.iter().enumerate() {
            widths[i] = widths[i].max(c.chars().count());
        }
    }
    let mut out = String::new();
    let line = |cells: Vec<(String, bool)>, out: &mut String| {
        let parts: Vec<String> = cells
            .iter()
            .enumerate()
            .map(|(i, (c, right))| {
                if *right {
                    format!("{c:>w$}", w = widths[i])
                } else {
                    format!("{c:<w$}", w = widths[i])
                }
            })
            .collect();
        out.push_str(parts.join("  ").trim_end());
        out.push('\n');
    };
    line(
        header.iter().map(|h| (h.clone(), false)).collect(),
        &mut out,
    );
    line(
        widths.iter().map(|w| ("-".repeat(*w), false)).collect(),
        &mut out,
    );
    for row in body {
        line(row.clone(), &mut out);
    }
    out
}
