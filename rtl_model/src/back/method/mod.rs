//! The RTL of the methods the paper competes with (`--method nlerp`, `--method recurrence`):
//! their setup steps and their per-pixel stage, built from the same nets, quantizers and
//! register banks as the quadratic's ([`super::verilog`]), bit for bit what
//! `crate::datapath`'s nlerp and recurrence pages specify, on the same clock schedule.
//!
//! A method's emitter returns, for each setup step, the registers it writes and the overflow
//! flags of its quantizations ([`Arm`]), and for the iteration stage the writes of a load and of
//! an advance ([`IterArms`]); the caller places them in its case arms and flag words, as it does
//! for the quadratic's steps. Everything here reads formats, rounding and overflow modes through
//! [`Emitter`], so that the mutation check's faults reach these registers too.

mod nlerp;
mod recurrence;
pub(crate) mod rsqrt;

use super::net::{Net, Nets, Quantized};
use crate::config::{Method, RegId, Sized};
use crate::datapath::SetupStep;
use crate::fixed_point::Format;
use crate::Datapath;
use std::fmt::Write;

pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

/// What a method's emitter needs of the design it is part of.
pub(crate) trait Emitter {
    fn dp(&self) -> &Datapath;
    /// Register `r`'s format in this RTL (a mutant's narrower format included).
    fn fmt(&self, r: RegId) -> Format;
    /// `a` quantized into register `r` by this RTL's rounding and overflow modes.
    fn quant(&self, nets: &mut Nets, name: &str, a: &Net, r: RegId) -> Quantized;
    /// Width of the setup stage's step counter `step`.
    fn step_bits(&self) -> u32;
    /// Width of `len`, `it_len` and `i_next`.
    fn len_bits(&self) -> u32;
}

impl Emitter for super::verilog::Design<'_> {
    fn dp(&self) -> &Datapath {
        self.dp
    }
    fn fmt(&self, r: RegId) -> Format {
        self.f(r)
    }
    fn quant(&self, nets: &mut Nets, name: &str, a: &Net, r: RegId) -> Quantized {
        self.q(nets, name, a, r)
    }
    fn step_bits(&self) -> u32 {
        super::verilog::Design::step_bits(self)
    }
    fn len_bits(&self) -> u32 {
        super::verilog::Design::len_bits(self)
    }
}

/// One setup step's (or one clock's) register writes `(register, value)` and the overflow flags
/// of its quantizations `(register, 1-bit expression)`.
#[derive(Default, Debug)]
pub(crate) struct Arm {
    pub writes: Vec<(String, String)>,
    pub flags: Vec<(RegId, String)>,
}

impl Arm {
    fn write(&mut self, reg: impl Into<String>, value: impl Into<String>) {
        self.writes.push((reg.into(), value.into()));
    }
    fn flag(&mut self, r: RegId, expr: impl Into<String>) {
        self.flags.push((r, expr.into()));
    }
}

/// The iteration stage of a method: the writes (and flags) of the edge that loads the shadow
/// bank and computes pixel 0, and of the edge that steps to the next pixel.
#[derive(Default, Debug)]
pub(crate) struct IterArms {
    pub load: Arm,
    pub advance: Arm,
}

/// Setup step `step` (schedule position `k`, run at `step == k + 1`) of a non-quadratic design.
pub(crate) fn setup_step(e: &impl Emitter, nets: &mut Nets, k: usize, step: SetupStep) -> Arm {
    match e.dp().config().method {
        Method::Nlerp => nlerp::setup_step(e, nets, step),
        Method::Recurrence => recurrence::setup_step(e, nets, k, step),
        Method::Quadratic => unreachable!("the quadratic's steps are verilog.rs's"),
    }
}

/// The iteration stage of a non-quadratic design.
pub(crate) fn iteration(e: &impl Emitter, nets: &mut Nets) -> IterArms {
    match e.dp().config().method {
        Method::Nlerp => nlerp::iteration(e, nets),
        Method::Recurrence => recurrence::iteration(e, nets),
        Method::Quadratic => unreachable!("the quadratic's iteration is verilog.rs's"),
    }
}

/// The signed view of a vector register's components `s_<name>_x` .. (or `it_..`).
fn views(e: &impl Emitter, nets: &mut Nets, prefix: &str, name: &str, r: RegId) -> Vec<Net> {
    AXES.iter()
        .map(|a| nets.view(&format!("{prefix}_{name}_{a}"), e.fmt(r)))
        .collect()
}

/// A signed wire of `size` driven by a raw expression (a select, a shift, an add-or-subtract).
fn signed(nets: &mut Nets, name: &str, size: Sized, expr: &str, why: &str) -> Net {
    let why = if why.is_empty() {
        String::new()
    } else {
        format!("  // {why}")
    };
    let decl = format!("    wire signed [{}:0] {name} = ", size.width - 1);
    // a step built again (the CORDIC's, once per iteration) declares nothing new
    if !nets.text.contains(&decl) {
        writeln!(nets.text, "{decl}{expr};{why}").expect("string");
    }
    Net {
        name: name.to_string(),
        size,
    }
}

/// `a + b` when `plus` is high, else `a - b`: one adder-subtractor, exact (one bit wider than
/// the wider aligned operand, as [`Nets::add`]).
fn add_sub(nets: &mut Nets, name: &str, a: &Net, b: &Net, plus: &str, why: &str) -> Net {
    let size = a.size.plus(b.size);
    let ea = nets.extend(a, size.width, (size.frac - a.size.frac) as u32);
    let eb = nets.extend(b, size.width, (size.frac - b.size.frac) as u32);
    signed(
        nets,
        name,
        size,
        &format!("{plus} ? {0} + {1} : {0} - {1}", ea.name, eb.name),
        why,
    )
}

/// The register word of `f` holding `raw`, as a Verilog literal.
fn word(f: Format, raw: i128) -> String {
    format!("{}'h{}", f.width(), f.hex(raw))
}

/// `sel ? a : b` for two overflow-flag expressions.
fn either(sel: &str, a: &str, b: &str) -> String {
    format!("({sel} ? {a} : {b})")
}

/// The r = q_r(Nl·Np) of a prep step (one rounding for the whole dot product), as the
/// quadratic's prep forms it.
fn dot_r(e: &impl Emitter, nets: &mut Nets, arm: &mut Arm) {
    let nl = views(e, nets, "s", "nl", RegId::In);
    let np = views(e, nets, "s", "np", RegId::In);
    let rp: Vec<Net> = (0..3)
        .map(|c| nets.mul(&format!("rp_{}", AXES[c]), &nl[c], &np[c], "Nl.c·Np.c"))
        .collect();
    let rs2 = nets.add("rs2", &rp[0], &rp[1], false, "");
    let rs3 = nets.add("rs3", &rs2, &rp[2], false, "r exact");
    let qr = e.quant(nets, "q_r", &rs3, RegId::R);
    arm.write("s_r", qr.bits);
    arm.flag(RegId::R, qr.ovf);
}

/// dt = ROM(len) (the dt ROM the caller emits, `dt_rom` = {overflow, dt}).
fn dt_rom(e: &impl Emitter, arm: &mut Arm) {
    let w = e.fmt(RegId::Dt).width();
    arm.write("s_dt", format!("dt_rom[{}:0]", w - 1));
    arm.flag(RegId::Dt, format!("dt_rom[{w}]"));
}

#[cfg(test)]
mod tests {
    use crate::config::{intermediates, Method};
    use crate::{Datapath, DatapathConfig};

    /// Every intermediate of a method's widths table (what the bits cost model counts) is a
    /// wire of exactly that width in its RTL.
    #[test]
    fn the_method_rtl_sizes_every_intermediate_by_the_widths_table() {
        for method in [Method::Nlerp, Method::Recurrence] {
            for frac in [10, 14, 20] {
                let cfg = DatapathConfig {
                    method,
                    ..DatapathConfig::from_frac(frac, None, None, 256).unwrap()
                };
                let dp = Datapath::new(cfg.clone()).unwrap();
                let v = crate::back::verilog(&dp).unwrap();
                let table = intermediates(&cfg);
                assert!(table.len() >= 7);
                for i in table.iter().filter(|i| !i.expr.contains("rsqrt")) {
                    let decl = |n: &str| format!("wire signed [{}:0] {n} = ", i.size.width - 1);
                    let found =
                        v.contains(&decl(&i.key)) || v.contains(&decl(&format!("{}_x", i.key)));
                    assert!(
                        found,
                        "{method} frac {frac}: no {}-bit wire {} ({})",
                        i.size.width, i.key, i.expr
                    );
                }
            }
        }
    }
}
