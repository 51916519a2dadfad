//! The GTKWave savefile written beside each trace, so that `gtkwave NAME.gtkw` opens it ready
//! to read, at its own window size, without scrolling to what matters:
//! * first the output: per component, N and slerp as analog step curves of equal height one
//!   directly under the other (GTKWave cannot overlay two traces in one band, so they share an
//!   edge instead), then the error against slerp as a curve and as values;
//! * then control, the difference engine, setup and coefficients, grouped as the register table
//!   groups them, fixed-point registers as signed decimals with the binary point applied;
//! * the whole run zoomed to fit, and the primary marker on an output pixel, so that the names
//!   column shows every signal's value there in full (per-pixel values are far too narrow to
//!   print inside the waves at this zoom; click elsewhere to move the marker).

use super::signals::{len_bits, register_signals, RegSignal, AXES};
use super::vcd_observer::CLOCK_PERIOD_NS;
use rtl_model::config::registers::TraceGroup;
use rtl_model::config::RegId;
use rtl_model::Datapath;
use std::fmt::Write;

// Trace flag bits of GTKWave's savefile (`@` lines), from its TraceEntFlagBits.
const RJUSTIFY: u64 = 0x20;
const BIN: u64 = 0x8;
const DEC: u64 = 0x4;
const BLANK: u64 = 0x200;
const SIGNED: u64 = 0x400;
const ANALOG_STEP: u64 = 0x8000;
const ANALOG_BLANK_STRETCH: u64 = 0x20000;
const REAL: u64 = 0x40000;
const GRP_BEGIN: u64 = 0x80_0000;
const GRP_END: u64 = 0x100_0000;
const FPDECSHIFT: u64 = 0x4000_0000;

/// Rows of extra height under each analog trace.
const ANALOG_ROWS: usize = 3;
/// Width of the names column: a name and its value at the marker, in full.
const SIGNALS_WIDTH: u32 = 470;
/// Pixels of the wave area GTKWave 3.3.118 gets with `[size] 1600 1000`, the signal search tree
/// closed and `SIGNALS_WIDTH` for names (`gtkwave::getWaveWidth`).
const WAVE_PIXELS: f64 = 1050.0;
/// Where the primary marker goes, as a fraction of the run: on an output pixel of a single span,
/// near the error's first hump.
const MARKER_AT: f64 = 0.4;
/// GTKWave's zoom z shows 2^-z / ZOOM_UNITS time units per pixel (measured: its Zoom_Full
/// gives z = -6.3606 for 400 ns in 980 pixels, and -7.7089 for 1020 ns).
const ZOOM_UNITS: f64 = 201.0;

struct Save {
    text: String,
}

impl Save {
    fn line(&mut self, s: &str) {
        self.text.push_str(s);
        self.text.push('\n');
    }
    fn flags(&mut self, f: u64) {
        let _ = writeln!(self.text, "@{f:x}");
    }
    fn group(&mut self, name: &str, body: impl FnOnce(&mut Save)) {
        self.flags(GRP_BEGIN | BLANK);
        self.line(&format!("-{name}"));
        body(self);
        self.flags(GRP_END | BLANK);
        self.line(&format!("-{name}"));
    }
    /// A fixed-point register: signed (or unsigned) decimal with `frac` bits shifted out.
    fn fixed(&mut self, name: &str, signed: bool, frac: i32, extra: u64) {
        let sign = if signed { SIGNED } else { DEC };
        if frac > 0 {
            self.flags(FPDECSHIFT | sign | RJUSTIFY | extra);
            self.line(&format!("[fpshift_count] {frac}"));
        } else {
            self.flags(sign | RJUSTIFY | extra);
        }
        self.line(name);
    }
    fn analog_height(&mut self) {
        self.flags(ANALOG_BLANK_STRETCH | BLANK);
        for _ in 0..ANALOG_ROWS {
            self.line("-");
        }
    }
}

/// How GTKWave names a VCD vector's range: as declared (`N_x[1:-22]`), except that a range
/// whose MSB index is 0 or below is renamed `[W-1:0]` (seen with GTKWave 3.3.118: `[0:-14]`
/// loads as `[14:0]`). The binary point then comes from the savefile's fpshift alone.
pub fn gtkwave_range(sig: &RegSignal) -> String {
    let (msb, lsb) = sig.range();
    if msb <= 0 {
        format!("[{}:0]", sig.format.width() - 1)
    } else {
        format!("[{msb}:{lsb}]")
    }
}

/// The savefile for `vcd_name` (a path relative to the savefile's folder), for a run of
/// `cycles` clock edges.
pub fn savefile(dp: &Datapath, vcd_name: &str, gtkw_name: &str, cycles: u64) -> String {
    let mut s = Save {
        text: String::new(),
    };
    s.line("[*] spanshade trace view (written by `spanshade trace`; open with gtkwave NAME.gtkw)");
    s.line(&format!("[dumpfile] \"{vcd_name}\""));
    s.line(&format!("[savefile] \"{gtkw_name}\""));
    s.line("[timestart] 0");
    s.line("[size] 1600 1000");
    s.line("[pos] -1 -1");
    // Fit the whole run into the wave area, with a little room at the right.
    let end = ((cycles + 1) * CLOCK_PERIOD_NS) as f64 * 1.02;
    let zoom = -(end * ZOOM_UNITS / WAVE_PIXELS).log2();
    // The marker mid-way between clock edges, where every register holds its value.
    let edge = ((cycles as f64 * MARKER_AT).round() as u64).max(1);
    let marker = edge * CLOCK_PERIOD_NS + CLOCK_PERIOD_NS / 2;
    let mut markers = format!("*{zoom:.6} {marker}");
    for _ in 0..26 {
        markers.push_str(" -1");
    }
    s.line(&markers);
    s.line("[treeopen] spanshade.");
    s.line(&format!("[signals_width] {SIGNALS_WIDTH}"));
    s.line("[sst_expanded] 0");
    s.line("[sst_vpaned_height] 300");
    let signals = register_signals(dp);
    let path = |scope: &str, name: &str| format!("spanshade.{scope}.{name}");
    let vector =
        |sig: &RegSignal| format!("spanshade.{}.{}{}", sig.scope, sig.name, gtkwave_range(sig));
    // Short titles: GTKWave right-aligns names to the longest title, and a long one would push
    // the values at the marker out of the names column.
    let output: Vec<&RegSignal> = signals
        .iter()
        .filter(|x| x.group == TraceGroup::Output)
        .collect();
    let mut out_regs: Vec<RegId> = output.iter().map(|m| m.reg).collect();
    out_regs.dedup();
    let mut title = TraceGroup::Output.title().to_string();
    for reg in out_regs {
        title = format!("{title} {reg}");
    }
    s.group(&format!("{title} vs slerp"), |s| {
        for (c, sig) in output.iter().enumerate() {
            s.fixed(
                &vector(sig),
                sig.format.is_signed(),
                sig.format.frac(),
                ANALOG_STEP,
            );
            s.analog_height();
            s.flags(REAL | ANALOG_STEP | RJUSTIFY);
            s.line(&path("reference", &format!("ref_{}", AXES[c])));
            s.analog_height();
        }
    });
    s.group("error against slerp", |s| {
        s.flags(REAL | ANALOG_STEP | RJUSTIFY);
        s.line(&path("reference", "err_vec"));
        s.analog_height();
        s.flags(REAL | RJUSTIFY);
        s.line(&path("reference", "err_vec"));
        s.line(&path("reference", "err_ang_deg"));
    });
    s.group("control", |s| {
        s.flags(BIN | RJUSTIFY);
        for n in [
            "clk",
            "rst",
            "in_valid",
            "in_ready",
            "out_valid",
            "busy",
            "shadow_full",
        ] {
            s.line(&path("control", n));
        }
        s.flags(DEC | RJUSTIFY);
        let cb = dp.config().counter_bits();
        let lb = len_bits(dp);
        for (n, w) in [("setup_step", 4), ("span", 32), ("len", lb), ("pixel", cb)] {
            s.line(&format!("{}[{}:0]", path("control", n), w - 1));
        }
    });
    // One group per trace group of the register table, titled by its registers, the per-pixel
    // difference engine first.
    let mut groups: Vec<TraceGroup> = TraceGroup::ALL
        .into_iter()
        .filter(|g| *g != TraceGroup::Output)
        .collect();
    groups.sort_by_key(|g| *g != TraceGroup::DifferenceEngine);
    for group in groups {
        let members: Vec<&RegSignal> = signals.iter().filter(|x| x.group == group).collect();
        if members.is_empty() {
            continue; // e.g. the rsqrt unit of a design point without one
        }
        let mut regs: Vec<RegId> = members.iter().map(|m| m.reg).collect();
        regs.dedup();
        let mut title = group.title().to_string();
        for reg in regs {
            title = format!("{title} {reg}");
        }
        s.group(&title, |s| {
            for sig in &members {
                s.fixed(&vector(sig), sig.format.is_signed(), sig.format.frac(), 0);
            }
        });
    }
    s.line("[pattern_trace] 1");
    s.line("[pattern_trace] 0");
    s.text
}
