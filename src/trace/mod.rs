//! VCD traces of the cycle driver, for GTKWave: a VCD observer, the signal list, the savefile.

pub mod gtkw;
pub mod signals;
pub mod vcd_observer;

use crate::workload::SpanF64;
use anyhow::{anyhow, Context};
use rtl_model::datapath::{Simulator, StreamSummary};
use rtl_model::Datapath;
use std::io::BufWriter;
use std::path::Path;
use vcd_observer::VcdObserver;

/// Run `spans` through the cycle driver, writing a VCD trace to `vcd_path` and its savefile
/// beside it (same name, `.gtkw`).
pub fn write_trace(
    dp: &Datapath,
    spans: &[SpanF64],
    max_cycles: u64,
    vcd_path: &Path,
) -> anyhow::Result<StreamSummary> {
    let inputs = spans
        .iter()
        .map(|s| dp.span_from_f64(s.nl, s.np, s.len as u64))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| anyhow!("span: {e}"))?;
    let file = std::fs::File::create(vcd_path)
        .with_context(|| format!("--out {}: cannot create", vcd_path.display()))?;
    let mut out = BufWriter::with_capacity(1 << 20, file);
    let comment = format!(
        "spanshade trace: timescale 1 ns, clock period {} ns; design point (TOML):\n{}",
        vcd_observer::CLOCK_PERIOD_NS,
        dp.config().to_toml_string()
    );
    let ctx = || format!("--out {}: cannot write", vcd_path.display());
    let mut obs = VcdObserver::new(&mut out, dp, spans, &comment).with_context(ctx)?;
    let summary = Simulator::new(dp).run_stream(inputs, max_cycles, &mut obs);
    obs.finish().with_context(ctx)?;
    drop(out);
    let gtkw_path = vcd_path.with_extension("gtkw");
    let name = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let save = gtkw::savefile(dp, &name(vcd_path), &name(&gtkw_path), summary.cycles);
    std::fs::write(&gtkw_path, save)
        .with_context(|| format!("{}: cannot write", gtkw_path.display()))?;
    Ok(summary)
}
