//! An aligned text table for a terminal, laid out by `comfy-table`: numbers right-aligned,
//! floats shortened, and text cells wrapped at word boundaries to at most [`MAX_CELL_WIDTH`]
//! columns, so that a table of a few text columns (`spanshade paper`) fits an 80-column
//! terminal. The layout never depends on the terminal: the same rows give the same bytes.

use super::{human_f64, Exporter};
use comfy_table::{
    Cell, CellAlignment, ColumnConstraint, ContentArrangement, LineStyle, Table, TableStyle, Width,
};
use serde::Serialize;
use serde_json::Value;

/// The widest a cell may be before its text wraps onto more lines.
pub const MAX_CELL_WIDTH: u16 = 34;

/// No borders; one blank column between columns; a dashed rule under the header.
const STYLE: TableStyle =
    TableStyle::new().header_separator(LineStyle::none().fill('-').junction(' '));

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

/// The table of `(text, right_align)` cells under `header`, one line per row (more where a cell
/// wraps), each line without trailing blanks.
pub fn format_table(header: &[String], body: &[Vec<(String, bool)>]) -> String {
    let mut t = Table::new();
    t.load_style(STYLE)
        .set_content_arrangement(ContentArrangement::Disabled)
        .set_header(header.iter().map(Cell::new));
    for row in body {
        t.add_row(row.iter().map(|(text, right)| {
            let align = if *right {
                CellAlignment::Right
            } else {
                CellAlignment::Left
            };
            Cell::new(text).set_alignment(align)
        }));
    }
    let last = header.len().saturating_sub(1);
    for c in t.column_iter_mut() {
        // the blank between columns is the right padding of the one before
        c.set_padding((0, u16::from(c.index < last)));
        c.set_constraint(ColumnConstraint::UpperBoundary(Width::Fixed(
            MAX_CELL_WIDTH + 1,
        )));
    }
    let mut out = String::new();
    for line in t.lines() {
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cells(row: &[(&str, bool)]) -> Vec<(String, bool)> {
        row.iter().map(|(s, r)| (s.to_string(), *r)).collect()
    }

    #[test]
    fn aligns_numbers_right_and_text_left() {
        let h = ["name".to_string(), "value".to_string()];
        let t = format_table(
            &h,
            &[
                cells(&[("a", false), ("1", true)]),
                cells(&[("bcd", false), ("100", true)]),
            ],
        );
        assert_eq!(t, "name  value\n----- -----\na         1\nbcd     100\n");
    }

    #[test]
    fn long_text_wraps_within_the_cell_width() {
        let long = "max angle N to slerp (deg), cheb3 h, psi <= 90 deg, and more words here";
        let h = [
            "id".to_string(),
            "claim".to_string(),
            "measured".to_string(),
        ];
        let t = format_table(
            &h,
            &[cells(&[
                ("ang_err_cheb3", false),
                (long, false),
                ("0.123", true),
            ])],
        );
        let lines: Vec<&str> = t.lines().collect();
        assert!(lines.len() >= 4, "{t}");
        let widest = lines.iter().map(|l| l.chars().count()).max().unwrap();
        // two blanks between columns: the padding and the junction
        assert!(widest <= 13 + 2 + MAX_CELL_WIDTH as usize + 2 + 8, "{t}");
        // every word survives the wrap, in order
        let words: Vec<&str> = lines[2..]
            .iter()
            .flat_map(|l| l.split_whitespace())
            .filter(|w| *w != "ang_err_cheb3" && *w != "0.123")
            .collect();
        assert_eq!(words.join(" "), long);
    }
}
