//! `spanshade quantize FORMAT VALUE...`: what a decimal value becomes in a fixed-point format.

use crate::output::stdout::note;
use crate::output::{render, OutputFormat};
use anyhow::{anyhow, Context};
use rtl_model::fixed_point::{Format, Fx, OverflowMode, Rounding};
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct QuantizeArgs {
    /// The fixed-point format, e.g. s16f14 (signed, 16 bits, 14 fraction bits) or u12f0.
    #[arg(value_name = "FORMAT")]
    pub format: String,
    /// Decimal values to quantize (read as f64 first, then rounded into the format).
    #[arg(required = true, allow_negative_numbers = true)]
    pub values: Vec<String>,
    /// Rounding of the bits below the LSB: trunc (toward -inf), nearest (ties up), even (ties to even).
    #[arg(long, default_value = "even")]
    pub rounding: Rounding,
    /// What an out-of-range value becomes: sat (clamped) or wrap (low bits kept). Always reported.
    #[arg(long, default_value = "sat")]
    pub overflow: OverflowMode,
    /// Output: a table, CSV (columns format,value,raw,hex,quantized,error,overflow) or JSON.
    #[arg(long = "format", value_enum, default_value_t)]
    pub format_out: OutputFormat,
}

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

pub fn run(a: QuantizeArgs) -> anyhow::Result<()> {
    let fmt: Format = a
        .format
        .parse()
        .with_context(|| format!("FORMAT `{}`", a.format))?;
    let rows = a
        .values
        .iter()
        .map(|v| quantize_row(fmt, v, a.rounding, a.overflow))
        .collect::<anyhow::Result<Vec<_>>>()?;
    for (r, mode) in rows.iter().filter_map(|r| r.overflow.map(|m| (r, m))) {
        note(&format!(
            "warning: {} overflows {} (range [{}, {}]); {} gives {}",
            r.value,
            fmt,
            fmt.min_value(),
            fmt.max_value(),
            mode,
            r.quantized
        ));
    }
    super::print_bytes(&render(a.format_out, &rows)?)
}

#[cfg(test)]
mod tests {
    use super::*;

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
