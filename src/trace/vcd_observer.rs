//! The VCD observer: sees the datapath's registers after every edge and writes what changed.
//!
//! Timescale 1 ns, clock period 10 ns. Edge c (0-based) is the rising edge at t = 10(c + 1);
//! the inputs it samples (rst, in_valid) and the `in_ready` it sees are shown from the falling
//! edge before it, t = 10c + 5; the registers after it from t = 10(c + 1).

use super::signals::{len_bits, register_signals, RegSignal};
use crate::metrics::PixelError;
use crate::reference::{slerp, V3};
use crate::workload::{t_of, SpanF64};
use rtl_model::datapath::{CycleView, Observer};
use rtl_model::Datapath;
use std::io::{self, Write};
use vcd::{IdCode, ReferenceIndex, TimescaleUnit, VarType};

pub const TIMESCALE_NS: u32 = 1;
pub const CLOCK_PERIOD_NS: u64 = 10;

struct Bits {
    id: IdCode,
    width: u32,
    last: Option<u128>,
}

struct Real {
    id: IdCode,
    last: Option<u64>,
}

/// Writes a VCD trace of the datapath. The design knows nothing of it.
pub struct VcdObserver<'a, W: Write> {
    w: vcd::Writer<W>,
    regs: Vec<(RegSignal, Bits)>,
    clk: Bits,
    rst: Bits,
    in_valid: Bits,
    in_ready: Bits,
    out_valid: Bits,
    busy: Bits,
    shadow_full: Bits,
    step: Bits,
    pixel: Bits,
    len: Bits,
    span: Bits,
    refs: [Real; 3],
    err_vec: Real,
    err_ang: Real,
    spans: &'a [SpanF64],
    n_lsb: f64,
    error: Option<io::Error>,
}

impl<'a, W: Write> VcdObserver<'a, W> {
    /// Write the header; `spans` are the float inputs, in the order they are fed, for the
    /// reference signals. `comment` goes into the header (the design point, say).
    pub fn new(out: W, dp: &Datapath, spans: &'a [SpanF64], comment: &str) -> io::Result<Self> {
        let mut w = vcd::Writer::new(out);
        w.comment(comment)?;
        w.timescale(TIMESCALE_NS, TimescaleUnit::NS)?;
        w.add_module("spanshade")?;
        let bits = |w: &mut vcd::Writer<W>,
                    width: u32,
                    name: &str,
                    index: Option<ReferenceIndex>|
         -> io::Result<Bits> {
            let ty = if name == "clk" || name == "rst" || name == "in_valid" {
                VarType::Wire
            } else {
                VarType::Reg
            };
            Ok(Bits {
                id: w.add_var(ty, width, name, index)?,
                width,
                last: None,
            })
        };
        w.add_module("control")?;
        let clk = bits(&mut w, 1, "clk", None)?;
        let rst = bits(&mut w, 1, "rst", None)?;
        let in_valid = bits(&mut w, 1, "in_valid", None)?;
        let in_ready = bits(&mut w, 1, "in_ready", None)?;
        let out_valid = bits(&mut w, 1, "out_valid", None)?;
        let busy = bits(&mut w, 1, "busy", None)?;
        let shadow_full = bits(&mut w, 1, "shadow_full", None)?;
        let step = bits(&mut w, 4, "setup_step", Some(ReferenceIndex::Range(3, 0)))?;
        let cb = dp.config().counter_bits();
        let pixel = bits(
            &mut w,
            cb,
            "pixel",
            Some(ReferenceIndex::Range(cb as i32 - 1, 0)),
        )?;
        let lb = len_bits(dp);
        let len = bits(
            &mut w,
            lb,
            "len",
            Some(ReferenceIndex::Range(lb as i32 - 1, 0)),
        )?;
        let span = bits(&mut w, 32, "span", Some(ReferenceIndex::Range(31, 0)))?;
        w.upscope()?;
        let mut regs = Vec::new();
        let signals = register_signals(dp);
        let mut scopes: Vec<&str> = signals.iter().map(|s| s.scope).collect();
        scopes.dedup();
        for scope in scopes {
            w.add_module(scope)?;
            for s in signals.iter().filter(|s| s.scope == scope) {
                let (msb, lsb) = s.range();
                let b = bits(
                    &mut w,
                    s.format.width(),
                    &s.name,
                    Some(ReferenceIndex::Range(msb, lsb)),
                )?;
                regs.push((s.clone(), b));
            }
            w.upscope()?;
        }
        w.add_module("reference")?;
        let mut real = |name: &str| -> io::Result<Real> {
            Ok(Real {
                id: w.add_var(VarType::Real, 64, name, None)?,
                last: None,
            })
        };
        let refs = [real("ref_x")?, real("ref_y")?, real("ref_z")?];
        let err_vec = real("err_vec")?;
        let err_ang = real("err_ang_deg")?;
        w.upscope()?;
        w.upscope()?;
        w.enddefinitions()?;
        let mut obs = VcdObserver {
            w,
            regs,
            clk,
            rst,
            in_valid,
            in_ready,
            out_valid,
            busy,
            shadow_full,
            step,
            pixel,
            len,
            span,
            refs,
            err_vec,
            err_ang,
            spans,
            n_lsb: dp.format(rtl_model::config::RegId::N).lsb(),
            error: None,
        };
        obs.initial()?;
        Ok(obs)
    }

    /// Time 0: every signal's reset value, in a `$dumpvars` block.
    fn initial(&mut self) -> io::Result<()> {
        self.w.timestamp(0)?;
        self.w.begin(vcd::SimulationCommand::Dumpvars)?;
        let out = self.w.writer();
        for b in [
            &mut self.clk,
            &mut self.rst,
            &mut self.in_valid,
            &mut self.in_ready,
            &mut self.out_valid,
            &mut self.busy,
            &mut self.shadow_full,
            &mut self.step,
            &mut self.pixel,
            &mut self.len,
            &mut self.span,
        ] {
            put_bits(out, b, 0)?;
        }
        for (s, b) in &mut self.regs {
            put_bits(out, b, s.format.bit_pattern(s.reg.reg().reset))?;
        }
        for r in self
            .refs
            .iter_mut()
            .chain([&mut self.err_vec, &mut self.err_ang])
        {
            put_real(out, r, 0.0)?;
        }
        self.w.end()
    }

    fn edge(&mut self, v: &CycleView<'_>) -> io::Result<()> {
        let t = v.cycle * CLOCK_PERIOD_NS;
        let out = self.w.writer();
        writeln!(out, "#{}", t + CLOCK_PERIOD_NS / 2)?;
        put_bits(out, &mut self.clk, 0)?;
        put_bits(out, &mut self.rst, v.inputs.rst as u128)?;
        put_bits(out, &mut self.in_valid, v.inputs.in_valid as u128)?;
        put_bits(out, &mut self.in_ready, v.outputs.in_ready as u128)?;
        writeln!(out, "#{}", t + CLOCK_PERIOD_NS)?;
        put_bits(out, &mut self.clk, 1)?;
        let r = v.regs;
        put_bits(out, &mut self.out_valid, r.out_valid as u128)?;
        put_bits(out, &mut self.busy, r.busy as u128)?;
        put_bits(out, &mut self.shadow_full, r.shadow_full as u128)?;
        put_bits(out, &mut self.step, r.step as u128)?;
        put_bits(out, &mut self.pixel, r.iter.i as u128)?;
        put_bits(out, &mut self.len, r.iter.len as u128)?;
        put_bits(out, &mut self.span, r.iter.span as u128)?;
        for (s, b) in &mut self.regs {
            let raw = s.raw(r);
            put_bits(out, b, s.format.bit_pattern(raw))?;
        }
        if r.out_valid {
            if let Some(span) = self.spans.get(r.iter.span as usize) {
                let reference: V3 = slerp(span.nl, span.np, t_of(r.iter.i, span.len));
                let n: V3 = r.iter.n.map(|x| x as f64 * self.n_lsb);
                let e = PixelError::of(n, reference);
                for (slot, value) in self.refs.iter_mut().zip(reference) {
                    put_real(out, slot, value)?;
                }
                put_real(out, &mut self.err_vec, e.vec)?;
                put_real(out, &mut self.err_ang, e.ang_deg)?;
            }
        }
        Ok(())
    }

    /// Flush, or report the first I/O error any edge met.
    pub fn finish(mut self) -> io::Result<()> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.w.flush()
    }
}

/// A vector (or scalar) change, only when the value changed.
fn put_bits<W: Write>(out: &mut W, b: &mut Bits, value: u128) -> io::Result<()> {
    if b.last == Some(value) {
        return Ok(());
    }
    b.last = Some(value);
    if b.width == 1 {
        writeln!(out, "{}{}", value & 1, b.id)
    } else {
        writeln!(out, "b{:0w$b} {}", value, b.id, w = b.width as usize)
    }
}

/// A real change in exponent form (`{}` would spell 1e300 with 301 digits, which readers
/// reject), only when the value changed.
fn put_real<W: Write>(out: &mut W, r: &mut Real, value: f64) -> io::Result<()> {
    if r.last == Some(value.to_bits()) {
        return Ok(());
    }
    r.last = Some(value.to_bits());
    writeln!(out, "r{:e} {}", value, r.id)
}

impl<W: Write> Observer for VcdObserver<'_, W> {
    fn observe(&mut self, view: &CycleView<'_>) {
        if self.error.is_none() {
            if let Err(e) = self.edge(view) {
                self.error = Some(e);
            }
        }
    }
}
