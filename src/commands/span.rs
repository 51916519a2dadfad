//! `spanshade span`: one span through the datapath, every pixel beside slerp.

use crate::design::DesignArgs;
use crate::output::stdout::note_raw;
use crate::output::{render, OutputFormat};
use crate::span_report::run_one;
use crate::workload::one_span;
use anyhow::anyhow;
use rtl_model::Datapath;

#[derive(clap::Args, Debug)]
pub struct SpanArgs {
    /// Left end normal (t = 0), X,Y,Z; normalised first.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub nl: String,
    /// Right end normal (t = 1), X,Y,Z; normalised first.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub np: String,
    /// Span length in pixels, ends included (1 ..= the unit's max length).
    #[arg(long, value_parser = crate::workload::args::parse_len)]
    pub len: u32,
    #[command(flatten)]
    pub design: DesignArgs,
    /// Output: a table (setup registers above the pixels), CSV (one row per pixel; the setup
    /// registers go to stderr) or JSON (setup, overflows and pixels in one object).
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
}

pub fn run(a: SpanArgs) -> anyhow::Result<()> {
    let cfg = a.design.resolve()?;
    let span = one_span(&a.nl, &a.np, a.len, &cfg.h)?;
    for note in &span.notes {
        crate::output::stdout::note(note);
    }
    let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point: {e}"))?;
    let rep = run_one(&dp, &span.span)?;
    let summary = format!(
        "setup latency {} clocks; max err_vec {} (float {}, nothing quantized: {}); overflows: {}{}",
        dp.setup_latency(),
        rep.max_err_vec,
        dp.config().method,
        rep.floor_max_err_vec,
        rep.overflow_summary(),
        rep.degenerate_summary()
    );
    match a.format {
        OutputFormat::Table => {
            let mut out = render(OutputFormat::Table, &rep.setup)?;
            out.extend_from_slice(b"\n");
            if !rep.overflows.is_empty() {
                out.extend(render(OutputFormat::Table, &rep.overflows)?);
                out.extend_from_slice(b"\n");
            }
            out.extend(render(OutputFormat::Table, &rep.pixels)?);
            out.extend_from_slice(format!("\n{summary}\n").as_bytes());
            super::print_bytes(&out)
        }
        OutputFormat::Csv => {
            note_raw(&String::from_utf8_lossy(&render(
                OutputFormat::Table,
                &rep.setup,
            )?));
            crate::output::stdout::note(&summary);
            super::print_bytes(&render(OutputFormat::Csv, &rep.pixels)?)
        }
        OutputFormat::Json => {
            let doc = serde_json::json!({
                "design_point": dp.config(),
                "setup_latency": dp.setup_latency(),
                "setup": rep.setup,
                "overflows": rep.overflows,
                "max_err_vec": rep.max_err_vec,
                "floor_max_err_vec": rep.floor_max_err_vec,
                "antiparallel": rep.antiparallel,
                "zero_n_pixels": rep.zero_n_pixels,
                "pixels": rep.pixels,
            });
            let mut bytes = serde_json::to_vec_pretty(&doc)?;
            bytes.push(b'\n');
            super::print_bytes(&bytes)
        }
    }
}
