//! `spanshade quantize FORMAT VALUE...`: what a decimal value becomes in a fixed-point format.

use crate::output::stdout::note;
use crate::output::{render, OutputFormat};
use crate::quantize::quantize_values;
use anyhow::Context;
use rtl_model::fixed_point::{Format, OverflowMode, Rounding};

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

pub fn run(a: QuantizeArgs) -> anyhow::Result<()> {
    let fmt: Format = a
        .format
        .parse()
        .with_context(|| format!("FORMAT `{}`", a.format))?;
    let rows = quantize_values(fmt, &a.values, a.rounding, a.overflow)?;
    for warning in rows.iter().filter_map(|r| r.overflow_warning(fmt)) {
        note(&warning);
    }
    super::print_bytes(&render(a.format_out, &rows)?)
}
