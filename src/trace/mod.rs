//! VCD traces of the cycle driver, for GTKWave: a VCD observer, the signal list, the savefile.
//!
//! Round trip: write a trace, parse it back with the `vcd` crate, find the bits.
//!
//! ```
//! use rtl_model::{datapath::Simulator, Datapath, DatapathConfig};
//! use spanshade::{trace::vcd_observer::VcdObserver, workload::SpanF64};
//! let dp = Datapath::new(DatapathConfig::default()).unwrap();
//! let spans = [SpanF64 { nl: [1.0, 0.0, 0.0], np: [0.0, 1.0, 0.0], len: 4 }];
//! let input = dp.span_from_f64(spans[0].nl, spans[0].np, 4).unwrap();
//! let mut bytes = Vec::new();
//! let mut obs = VcdObserver::new(&mut bytes, &dp, &spans, "doc").unwrap();
//! Simulator::new(&dp).run_stream([input], 100, &mut obs);
//! obs.finish().unwrap();
//!
//! let mut p = vcd::Parser::new(&bytes[..]);
//! let header = p.parse_header().unwrap();
//! let nx = header.find_var(&["spanshade", "iteration", "N_x"]).unwrap();
//! assert_eq!(nx.index, Some(vcd::ReferenceIndex::Range(1, -22))); // s24f22: bit k weighs 2^k
//! let values: Vec<String> = p
//!     .filter_map(|c| match c.unwrap() {
//!         vcd::Command::ChangeVector(id, v) if id == nx.code => {
//!             Some(v.iter().map(|b| if b == vcd::Value::V1 { '1' } else { '0' }).collect())
//!         }
//!         _ => None,
//!     })
//!     .collect();
//! // the reset value, then pixel 0 = Nl.x = 1.0 = 2^22 raw
//! assert_eq!(values[0], "0".repeat(24));
//! assert_eq!(values[1], format!("{:024b}", 1 << 22));
//! ```

pub mod gtkw;
pub mod signals;
pub mod vcd_observer;

use crate::output::file::{write_file, FileWriter};
use crate::workload::SpanF64;
use anyhow::{anyhow, Context};
use rtl_model::datapath::{Simulator, StreamSummary};
use rtl_model::Datapath;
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
        .map(|s| dp.span_from_f64(s.nl, s.np, s.len.into()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| anyhow!("span: {e}"))?;
    // Streamed into a temporary file (or a FIFO as it comes), committed when complete.
    let mut out = FileWriter::create(vcd_path, "--out")?;
    let comment = format!(
        "spanshade trace: timescale 1 ns, clock period {} ns; design point (TOML):\n{}",
        vcd_observer::CLOCK_PERIOD_NS,
        dp.config().to_toml_string()
    );
    let ctx = || format!("--out {}: cannot write", vcd_path.display());
    let mut obs = VcdObserver::new(&mut out, dp, spans, &comment).with_context(ctx)?;
    let summary = Simulator::new(dp).run_stream(inputs, max_cycles, &mut obs);
    obs.finish().with_context(ctx)?;
    out.commit()?;
    let gtkw_path = vcd_path.with_extension("gtkw");
    let name = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let save = gtkw::savefile(dp, &name(vcd_path), &name(&gtkw_path), summary.cycles);
    write_file(&gtkw_path, "--out (its savefile)", save.as_bytes())?;
    Ok(summary)
}
