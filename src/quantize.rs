//! What decimal values become in a fixed-point format (`spanshade quantize`): raw integer,
//! hex word, the value it stands for, the error, and whether (and how) it overflowed.

use anyhow::anyhow;
use rtl_model::fixed_point::{Format, Fx, OverflowMode, Rounding};
use serde::Serialize;

#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct QuantizeRow {
    pub format: String,
    pub value: String,
    pub raw: String,
    pub hex: String,
    pub quantized: f64,
    pub error: f64,
    /// The overflow mode that was applied (`sat`, `wrap`) if the value overflowed; `no` if not.
    #[serde(serialize_with = "crate::output::flags::ser_no_or")]
    pub overflow: Option<OverflowMode>,
}

/// Parse a decimal value; an infinity or NaN (or text that is not a number) is an error.
pub fn parse_value(text: &str) -> anyhow::Result<f64> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| anyhow!("value `{text}` is not a decimal number"))?;
    if v.is_nan() {
        return Err(anyhow!("value `{text}` is not a number (NaN)"));
    }
    if v.is_infinite() {
        return Err(anyhow!("value `{text}` is outside the range of f64"));
    }
    Ok(v)
}

pub fn quantize_row(
    fmt: Format,
    text: &str,
    rounding: Rounding,
    overflow: OverflowMode,
) -> anyhow::Result<QuantizeRow> {
    let v = parse_value(text)?;
    let (q, o) = Fx::from_f64_rounded(v, fmt, rounding, overflow)?;
    let quantized = q.to_f64();
    Ok(QuantizeRow {
        format: fmt.to_string(),
        value: text.trim().to_string(),
        raw: q.raw().to_string(),
        hex: format!("0x{}", fmt.hex(q.raw())),
        quantized,
        error: quantized - v,
        overflow: o.then_some(overflow),
    })
}

/// Every value of `texts` quantized into `fmt`, in order; the first value that is not a
/// finite decimal number is the error.
pub fn quantize_values(
    fmt: Format,
    texts: &[String],
    rounding: Rounding,
    overflow: OverflowMode,
) -> anyhow::Result<Vec<QuantizeRow>> {
    texts
        .iter()
        .map(|v| quantize_row(fmt, v, rounding, overflow))
        .collect()
}

impl QuantizeRow {
    /// The warning an overflowed value gets (`None` if it fits): its format's range and what
    /// the overflow mode made of it.
    pub fn overflow_warning(&self, fmt: Format) -> Option<String> {
        let mode = self.overflow?;
        Some(format!(
            "warning: {} overflows {} (range [{}, {}]); {} gives {}",
            self.value,
            fmt,
            fmt.min_value(),
            fmt.max_value(),
            mode,
            self.quantized
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::{render, OutputFormat};

    #[test]
    fn the_engineers_question() {
        let r = quantize_row(
            "s16f14".parse().unwrap(),
            "0.7071",
            Rounding::Even,
            OverflowMode::Sat,
        )
        .unwrap();
        assert_eq!(
            (r.raw.as_str(), r.hex.as_str(), r.overflow),
            ("11585", "0x2d41", None)
        );
        let n = quantize_row(
            "s16f14".parse().unwrap(),
            "-0.5",
            Rounding::Even,
            OverflowMode::Sat,
        )
        .unwrap();
        assert_eq!(n.hex, "0xe000");
    }

    #[test]
    fn out_of_range_is_reported_with_the_modes_result() {
        let f: Format = "s8f4".parse().unwrap();
        let s = quantize_row(f, "9", Rounding::Even, OverflowMode::Sat).unwrap();
        assert_eq!(
            (s.raw.as_str(), s.overflow),
            ("127", Some(OverflowMode::Sat))
        );
        let w = quantize_row(f, "9", Rounding::Even, OverflowMode::Wrap).unwrap();
        assert_eq!(
            (w.raw.as_str(), w.overflow),
            ("-112", Some(OverflowMode::Wrap))
        );
        let csv = String::from_utf8(render(OutputFormat::Csv, &[s, w, r_ok()]).unwrap()).unwrap();
        let col: Vec<&str> = csv
            .lines()
            .skip(1)
            .map(|l| l.rsplit(',').next().unwrap())
            .collect();
        assert_eq!(col, ["sat", "wrap", "no"]);
    }

    fn r_ok() -> QuantizeRow {
        quantize_row(
            "s8f4".parse().unwrap(),
            "1",
            Rounding::Even,
            OverflowMode::Sat,
        )
        .unwrap()
    }

    #[test]
    fn bad_values_are_named() {
        for bad in ["abc", "nan", "1e400", "-inf"] {
            let e = parse_value(bad).unwrap_err().to_string();
            assert!(e.contains(bad), "{e}");
        }
    }
}
