//! `spanshade trace --out traces/NAME.vcd`: a VCD trace of the cycle driver, with a GTKWave
//! savefile beside it.

use crate::design::DesignArgs;
use crate::output::stdout::note;
use crate::trace::write_trace;
use crate::workload::args::{parse_len, WorkloadArgs};
use crate::workload::{one_span, SpanF64};
use anyhow::{anyhow, bail};
use rtl_model::Datapath;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
// The shared workload flags, with a trace's smaller defaults (a trace is for reading).
#[command(mut_arg("spans", |a| a.default_value("8")))]
#[command(mut_arg("max_len", |a| a.default_value("16")))]
pub struct TraceArgs {
    /// The VCD file to write; NAME.gtkw is written beside it.
    #[arg(long, value_name = "FILE.vcd")]
    pub out: PathBuf,
    #[command(flatten)]
    pub design: DesignArgs,
    /// One span: left end normal X,Y,Z (with --np and --len).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, requires_all = ["np", "len"])]
    pub nl: Option<String>,
    /// One span: right end normal X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, requires_all = ["nl", "len"])]
    pub np: Option<String>,
    /// One span: its length in pixels, 1 to the unit's max length.
    #[arg(long, requires_all = ["nl", "np"], value_parser = parse_len)]
    pub len: Option<u32>,
    /// Without --nl/--np/--len: a seeded workload streamed back to back.
    #[command(flatten)]
    pub workload: WorkloadArgs,
    /// Stop after this many clock edges.
    #[arg(long, default_value_t = 100_000)]
    pub max_cycles: u64,
}

pub fn run(a: TraceArgs) -> anyhow::Result<()> {
    if a.out.extension().and_then(|e| e.to_str()) != Some("vcd") {
        bail!("--out {}: the trace file must end in .vcd", a.out.display());
    }
    if a.max_cycles == 0 {
        bail!("--max-cycles 0: at least one clock edge");
    }
    let cfg = a.design.resolve()?;
    let spans: Vec<SpanF64> = match (&a.nl, &a.np, a.len) {
        (Some(nl), Some(np), Some(len)) => {
            let s = one_span(nl, np, len, &cfg.h)?;
            for note in &s.notes {
                crate::output::stdout::note(note);
            }
            vec![s.span]
        }
        _ => {
            a.workload.validate_for_unit(cfg.max_len)?;
            a.workload.build()?.spans()
        }
    };
    let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point: {e}"))?;
    if let Some(s) = spans.iter().find(|s| s.len > dp.config().max_len) {
        bail!(
            "--max-len/--len {}: longer than the unit's max length {} (--unit-max-len)",
            s.len,
            dp.config().max_len
        );
    }
    let sum = write_trace(&dp, &spans, a.max_cycles, &a.out)?;
    note(&format!(
        "{}: {} cycles, {} pixels, {} of {} spans done{}; savefile {}",
        a.out.display(),
        sum.cycles,
        sum.pixels,
        sum.spans_done,
        spans.len(),
        if sum.truncated {
            " (stopped by --max-cycles)"
        } else {
            ""
        },
        a.out.with_extension("gtkw").display()
    ));
    Ok(())
}
