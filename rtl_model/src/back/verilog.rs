//! `spanshade_dp.v`: the datapath of a design point as synthesizable Verilog-2001.
//!
//! One module, one clock, a synchronous active-high reset. Every register is a plain bit
//! vector of its format's width; every intermediate is a signed wire of the exact size the
//! model's arithmetic needs ([`crate::config::intermediates`]); every rounding point is one
//! [`Nets::quantize`]. The setup stage computes all its steps' results from its registers in
//! parallel and the step counter chooses which registers take them, so the schedule, the
//! shadow bank and the handshake are those of [`crate::datapath`], edge for edge.

use super::net::{vrange, Net, Nets, Quantized};
use super::{check_buildable, RtlError};
use crate::config::registers::{rtl_bank, Bank, Port, Role};
use crate::config::{IterMethod, Method, RegId, Register, Sized, NREG};
use crate::datapath::SetupStep;
use crate::fixed_point::{reciprocal_raw, Format, OverflowMode, Rounding};
use crate::Datapath;
use std::fmt::Write;

/// A deliberate fault, for the mutation check: the testbench must fail on each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mutation {
    /// Register `reg` rounds by another mode (trunc → nearest, nearest → trunc, even → trunc).
    Rounding(RegId),
    /// Register `reg` is one bit narrower: one fraction bit fewer.
    Narrower(RegId),
    /// The setup stage takes one clock more (an idle step before the bank is full).
    ExtraLatency,
    /// Register `reg` swaps saturate and wrap.
    Overflow(RegId),
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// The Verilog of `dp`.
pub fn verilog(dp: &Datapath) -> Result<String, RtlError> {
    check_buildable(dp)?;
    Ok(Design::new(dp, None).emit())
}

/// The Verilog of `dp` with one fault in it.
pub fn verilog_mutant(dp: &Datapath, m: Mutation) -> Result<String, RtlError> {
    check_buildable(dp)?;
    Ok(Design::new(dp, Some(m)).emit())
}

struct Design<'a> {
    dp: &'a Datapath,
    fmt: [Format; NREG],
    rnd: [Rounding; NREG],
    ovf: [OverflowMode; NREG],
    /// Setup clocks (L).
    latency: u32,
}

/// Bits of an unsigned counter holding 0 ..= n.
fn bits_for(n: u32) -> u32 {
    (32 - n.leading_zeros()).max(1)
}

fn lit(width: u32, v: u64) -> String {
    format!("{width}'d{v}")
}

fn zeros(width: u32) -> String {
    format!("{{{width}{{1'b0}}}}")
}

impl super::method::Emitter for Design<'_> {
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
        Design::step_bits(self)
    }
    fn len_bits(&self) -> u32 {
        Design::len_bits(self)
    }
}

impl<'a> Design<'a> {
    fn new(dp: &'a Datapath, m: Option<Mutation>) -> Design<'a> {
        let cfg = dp.config();
        let mut d = Design {
            dp,
            fmt: RegId::ALL.map(|r| dp.format(r)),
            rnd: [cfg.rounding; NREG],
            ovf: [cfg.overflow; NREG],
            latency: dp.setup_latency(),
        };
        match m {
            None => {}
            Some(Mutation::Rounding(r)) => {
                d.rnd[r.index()] = match cfg.rounding {
                    Rounding::Trunc => Rounding::Nearest,
                    _ => Rounding::Trunc,
                }
            }
            Some(Mutation::Narrower(r)) => {
                let f = d.fmt[r.index()];
                d.fmt[r.index()] = Format::new(f.is_signed(), f.width().max(2) - 1, f.frac() - 1)
                    .expect("one bit narrower is a format");
            }
            Some(Mutation::ExtraLatency) => d.latency += 1,
            Some(Mutation::Overflow(r)) => {
                d.ovf[r.index()] = match cfg.overflow {
                    OverflowMode::Sat => OverflowMode::Wrap,
                    OverflowMode::Wrap => OverflowMode::Sat,
                }
            }
        }
        d
    }

    fn f(&self, r: RegId) -> Format {
        self.fmt[r.index()]
    }

    fn w(&self, r: RegId) -> u32 {
        self.f(r).width()
    }

    fn q(&self, nets: &mut Nets, name: &str, a: &Net, r: RegId) -> Quantized {
        let i = r.index();
        nets.quantize(name, a, self.fmt[i], self.rnd[i], self.ovf[i])
    }

    fn len_bits(&self) -> u32 {
        bits_for(self.dp.config().max_len)
    }

    fn counter_bits(&self) -> u32 {
        self.dp.config().counter_bits()
    }

    fn step_bits(&self) -> u32 {
        bits_for(self.latency)
    }

    fn emit(&self) -> String {
        let cfg = self.dp.config();
        let horner = cfg.iter == IterMethod::Horner;
        let mut nets = Nets::default();
        let mut seq = String::new(); // the setup stage's case arms
        let mut flags_of: Vec<(String, Vec<(RegId, String)>)> = Vec::new();

        // ---- setup stage: one arm per step, from the model's schedule
        let (coef, coef_overflows) = self.dp.coefficients();
        let n_coef = coef.len().saturating_sub(1);
        let cf = self.f(RegId::Coef);
        let coef_net = |nets: &mut Nets, k: usize| -> Net {
            let raw = cf.from_bit_pattern(cf.bit_pattern(coef[k]));
            let name = format!("c{k}");
            let size = Sized::of(cf);
            nets.bits(
                &format!("{name}_bits"),
                cf.width(),
                &format!("{}'h{}", cf.width(), cf.hex(raw)),
                &format!("coefficient c{k} in {cf}"),
            );
            nets.view(&format!("{name}_bits"), cf);
            Net {
                name: format!("v_{name}_bits"),
                size,
            }
        };
        for (k, step) in self.dp.schedule().iter().enumerate() {
            let mut arm = String::new();
            let mut fl: Vec<(RegId, String)> = Vec::new();
            match step {
                SetupStep::Prep => {
                    let nl: Vec<Net> = AXES
                        .iter()
                        .map(|a| nets.view(&format!("s_nl_{a}"), self.f(RegId::In)))
                        .collect();
                    let np: Vec<Net> = AXES
                        .iter()
                        .map(|a| nets.view(&format!("s_np_{a}"), self.f(RegId::In)))
                        .collect();
                    let rp: Vec<Net> = (0..3)
                        .map(|c| nets.mul(&format!("rp_{}", AXES[c]), &nl[c], &np[c], "Nl.c·Np.c"))
                        .collect();
                    let rs2 = nets.add("rs2", &rp[0], &rp[1], false, "");
                    let rs3 = nets.add("rs3", &rs2, &rp[2], false, "r exact");
                    let qr = self.q(&mut nets, "q_r", &rs3, RegId::R);
                    writeln!(arm, "                s_r <= {};", qr.bits).unwrap();
                    fl.push((RegId::R, qr.ovf));
                    for c in 0..3 {
                        let a = AXES[c];
                        let se = nets.add(&format!("se_{a}"), &nl[c], &np[c], false, "S exact");
                        let qs = self.q(&mut nets, &format!("q_s_{a}"), &se, RegId::S);
                        writeln!(arm, "                s_s_{a} <= {};", qs.bits).unwrap();
                        fl.push((RegId::S, qs.ovf));
                    }
                    let dtw = self.w(RegId::Dt);
                    writeln!(arm, "                s_dt <= dt_rom[{}:0];", dtw - 1).unwrap();
                    fl.push((RegId::Dt, format!("dt_rom[{dtw}]")));
                }
                SetupStep::H(j) if self.dp.rsqrt_unit().is_some() => {
                    // EXPERIMENT (mrtl): rsqrt h by back/method/rsqrt.rs
                    let u = self.dp.rsqrt_unit().unwrap();
                    let r = nets.view("s_r", self.f(RegId::R));
                    let two = nets.constant("two", 2, 0);
                    let r2 = Net {
                        name: r.name.clone(),
                        size: r.size.scale_pow2(1),
                    };
                    let x = nets.add("rsq_xin", &two, &r2, false, "2 + 2r");
                    let seed_step = (k - *j) as u64 + 1;
                    let m = super::method::rsqrt::setup_clock(
                        self,
                        &mut nets,
                        u,
                        &x,
                        None,
                        seed_step,
                        *j as u32,
                        RegId::H,
                    );
                    for (reg, value) in m.writes {
                        writeln!(arm, "                {reg} <= {value};").unwrap();
                    }
                    fl = m.flags;
                }
                SetupStep::H(j) => {
                    let j = *j;
                    let r = nets.view("s_r", self.f(RegId::R));
                    let acc = if j == 0 {
                        coef_net(&mut nets, n_coef)
                    } else {
                        nets.view("s_h", self.f(RegId::H))
                    };
                    let m = nets.mul(&format!("hm{j}"), &acc, &r, "");
                    let c = coef_net(&mut nets, n_coef - 1 - j);
                    let hs = nets.add(&format!("hs{j}"), &m, &c, false, "h exact");
                    let qh = self.q(&mut nets, &format!("q_h{j}"), &hs, RegId::H);
                    writeln!(arm, "                s_h <= {};", qh.bits).unwrap();
                    fl.push((RegId::H, qh.ovf));
                    if j == 0 && coef_overflows > 0 {
                        fl.push((RegId::Coef, "1'b1".into()));
                    }
                }
                SetupStep::G => {
                    let two = nets.constant("two", 2, 0);
                    let h = nets.view("s_h", self.f(RegId::H));
                    let four_h = Net {
                        name: h.name.clone(),
                        size: h.size.scale_pow2(2),
                    };
                    let k2 = nets.add("k2", &two, &four_h, true, "2 - 4h");
                    for a in AXES {
                        let s = nets.view(&format!("s_s_{a}"), self.f(RegId::S));
                        let ge = nets.mul(&format!("ge_{a}"), &k2, &s, "G exact");
                        let qg = self.q(&mut nets, &format!("q_g_{a}"), &ge, RegId::G);
                        writeln!(arm, "                s_g_{a} <= {};", qg.bits).unwrap();
                        fl.push((RegId::G, qg.ovf));
                    }
                }
                SetupStep::PQ => {
                    for a in AXES {
                        let nl = nets.view(&format!("s_nl_{a}"), self.f(RegId::In));
                        let np = nets.view(&format!("s_np_{a}"), self.f(RegId::In));
                        let g = nets.view(&format!("s_g_{a}"), self.f(RegId::G));
                        let pd = nets.add(&format!("pd_{a}"), &np, &nl, true, "Np - Nl");
                        let pe = nets.add(&format!("pe_{a}"), &pd, &g, true, "P exact");
                        let qp = self.q(&mut nets, &format!("q_p_{a}"), &pe, RegId::P);
                        let qq = self.q(&mut nets, &format!("q_q_{a}"), &nl, RegId::Q);
                        writeln!(arm, "                s_p_{a} <= {};", qp.bits).unwrap();
                        writeln!(arm, "                s_q_{a} <= {};", qq.bits).unwrap();
                        fl.push((RegId::P, qp.ovf));
                        fl.push((RegId::Q, qq.ovf));
                    }
                }
                SetupStep::Diff => {
                    let dt = nets.view("s_dt", self.f(RegId::Dt));
                    for a in AXES {
                        let g = nets.view(&format!("s_g_{a}"), self.f(RegId::G));
                        let p = nets.view(&format!("s_p_{a}"), self.f(RegId::P));
                        let gdt = nets.mul(&format!("gdt_{a}"), &g, &dt, "G·dt");
                        let w0a = nets.add(&format!("w0a_{a}"), &gdt, &p, false, "G·dt + P");
                        let w0e = nets.mul(&format!("w0e_{a}"), &w0a, &dt, "W0 exact");
                        let de = nets.mul(&format!("de_{a}"), &gdt, &dt, "G·dt·dt");
                        let de2 = Net {
                            name: de.name.clone(),
                            size: de.size.scale_pow2(1),
                        };
                        let qw = self.q(&mut nets, &format!("q_w0_{a}"), &w0e, RegId::W);
                        let qd = self.q(&mut nets, &format!("q_d_{a}"), &de2, RegId::D);
                        writeln!(arm, "                s_w0_{a} <= {};", qw.bits).unwrap();
                        writeln!(arm, "                s_d_{a} <= {};", qd.bits).unwrap();
                        fl.push((RegId::W, qw.ovf));
                        fl.push((RegId::D, qd.ovf));
                    }
                }
                other => {
                    // nlerp's and the recurrence's steps: back/method/
                    let m = super::method::setup_step(self, &mut nets, k, *other);
                    for (reg, value) in m.writes {
                        writeln!(arm, "                {reg} <= {value};").unwrap();
                    }
                    fl = m.flags;
                }
            }
            let fname = format!("f_step{}", k + 1);
            writeln!(
                seq,
                "            {}: begin  // {}\n{arm}                s_ovf <= s_ovf | {fname};\n            end",
                lit(self.step_bits(), k as u64 + 1),
                step.name()
            )
            .unwrap();
            flags_of.push((fname, fl));
        }

        // ---- iteration stage
        let cb = self.counter_bits();
        let lw = self.len_bits();
        let mut load_arm = String::new();
        let mut adv_arm = String::new();
        let (pix0_flags, adv_flags);
        if cfg.method != Method::Quadratic {
            let m = super::method::iteration(self, &mut nets);
            for (reg, value) in &m.load.writes {
                writeln!(load_arm, "            {reg} <= {value};").unwrap();
            }
            for (reg, value) in &m.advance.writes {
                writeln!(adv_arm, "            {reg} <= {value};").unwrap();
            }
            pix0_flags = m.load.flags;
            adv_flags = m.advance.flags;
        } else if horner {
            // one Horner datapath: on a load it sees the shadow bank and i = 0
            let mux = |nets: &mut Nets, name: &str, w: u32| {
                nets.bits(
                    &format!("hx_{name}"),
                    w,
                    &format!("load ? s_{name} : it_{name}"),
                    "",
                )
            };
            let hdt = mux(&mut nets, "dt", self.w(RegId::Dt));
            let hi = nets.bits("hx_i", cb, &format!("load ? {} : i_inc", lit(cb, 0)), "");
            let iv = nets.view(&hi, Format::unsigned(cb, 0));
            let dtv = nets.view(&hdt, self.f(RegId::Dt));
            let te = nets.mul("te", &iv, &dtv, "t exact");
            let qt = self.q(&mut nets, "q_t", &te, RegId::T);
            let tv = nets.view(&qt.bits, self.f(RegId::T));
            let mut fl = vec![(RegId::T, qt.ovf.clone())];
            for a in AXES {
                let g = mux(&mut nets, &format!("g_{a}"), self.w(RegId::G));
                let p = mux(&mut nets, &format!("p_{a}"), self.w(RegId::P));
                let q = mux(&mut nets, &format!("q_{a}"), self.w(RegId::Q));
                let gv = nets.view(&g, self.f(RegId::G));
                let pv = nets.view(&p, self.f(RegId::P));
                let qv = nets.view(&q, self.f(RegId::Q));
                let gt = nets.mul(&format!("gt_{a}"), &gv, &tv, "G·t");
                let ae = nets.add(&format!("ae_{a}"), &gt, &pv, false, "A exact");
                let qa = self.q(&mut nets, &format!("q_a_{a}"), &ae, RegId::A);
                let av = nets.view(&qa.bits, self.f(RegId::A));
                let at = nets.mul(&format!("at_{a}"), &av, &tv, "A·t");
                let ne = nets.add(&format!("ne_{a}"), &at, &qv, false, "N exact");
                let qn = self.q(&mut nets, &format!("q_n_{a}"), &ne, RegId::N);
                fl.push((RegId::A, qa.ovf));
                fl.push((RegId::N, qn.ovf));
                writeln!(load_arm, "            it_g_{a} <= s_g_{a};").unwrap();
                writeln!(load_arm, "            it_p_{a} <= s_p_{a};").unwrap();
                writeln!(load_arm, "            it_q_{a} <= s_q_{a};").unwrap();
                writeln!(load_arm, "            it_n_{a} <= {};", qn.bits).unwrap();
                writeln!(adv_arm, "            it_n_{a} <= {};", qn.bits).unwrap();
            }
            writeln!(load_arm, "            it_dt <= s_dt;").unwrap();
            pix0_flags = fl.clone();
            adv_flags = fl;
        } else {
            let mut f0 = Vec::new();
            let mut fa = Vec::new();
            for a in AXES {
                let q = nets.view(&format!("s_q_{a}"), self.f(RegId::Q));
                let qn0 = self.q(&mut nets, &format!("q_n0_{a}"), &q, RegId::N);
                let n = nets.view(&format!("it_n_{a}"), self.f(RegId::N));
                let w = nets.view(&format!("it_w_{a}"), self.f(RegId::W));
                let d = nets.view(&format!("it_d_{a}"), self.f(RegId::D));
                let nw = nets.add(&format!("nw_{a}"), &n, &w, false, "N + W");
                let wd = nets.add(&format!("wd_{a}"), &w, &d, false, "W + D");
                let qnw = self.q(&mut nets, &format!("q_nw_{a}"), &nw, RegId::N);
                let qwd = self.q(&mut nets, &format!("q_wd_{a}"), &wd, RegId::W);
                writeln!(load_arm, "            it_n_{a} <= {};", qn0.bits).unwrap();
                writeln!(load_arm, "            it_w_{a} <= s_w0_{a};").unwrap();
                writeln!(load_arm, "            it_d_{a} <= s_d_{a};").unwrap();
                writeln!(adv_arm, "            it_n_{a} <= {};", qnw.bits).unwrap();
                writeln!(adv_arm, "            it_w_{a} <= {};", qwd.bits).unwrap();
                f0.push((RegId::N, qn0.ovf));
                fa.push((RegId::N, qnw.ovf));
                fa.push((RegId::W, qwd.ovf));
            }
            pix0_flags = f0;
            adv_flags = fa;
        }
        flags_of.push(("f_pix0".into(), pix0_flags));
        flags_of.push(("f_pix".into(), adv_flags));

        // ---- text
        let mut v = String::new();
        self.header(&mut v);
        self.ports(&mut v);
        self.registers(&mut v);
        writeln!(v, "\n    // ---- control (crate::datapath: Timing)").unwrap();
        let sb = self.step_bits();
        writeln!(
            v,
            "    wire [{}:0] i_next = {} + {};  // the pixel after this one\n    \
             wire [{}:0] i_inc = it_i + {};\n    \
             wire last_pixel = it_busy & (i_next >= it_len);\n    \
             wire load = shadow_full & (~it_busy | last_pixel);\n    \
             assign in_ready = ~rst & (step == {}) & (~shadow_full | load);\n    \
             wire accept = in_valid & in_ready;\n    \
             assign out_valid = it_busy;\n    \
             assign out_first = it_busy & (it_i == {});\n    \
             assign out_last = last_pixel;\n    \
             assign busy = it_busy | shadow_full | (step != {});\n    \
             assign ovf = it_ovf;",
            lw - 1,
            if lw > cb {
                format!("{{{}, it_i}}", zeros(lw - cb))
            } else {
                "it_i".into()
            },
            lit(lw, 1),
            cb - 1,
            lit(cb, 1),
            lit(sb, 0),
            lit(cb, 0),
            lit(sb, 0),
        )
        .unwrap();
        for (port, _) in self.ports_of(Port::Output) {
            writeln!(v, "    assign {port} = it_{port};").unwrap();
        }
        self.dt_rom(&mut v);
        writeln!(
            v,
            "\n    // ---- datapath: every intermediate at its exact width"
        )
        .unwrap();
        v.push_str(&nets.text);
        writeln!(
            v,
            "\n    // ---- overflow flags of each clock's quantizations (bit = register)"
        )
        .unwrap();
        for (name, fl) in &flags_of {
            let mut bits = Vec::new();
            for r in RegId::ALL.iter().rev() {
                let terms: Vec<&str> = fl
                    .iter()
                    .filter(|(x, _)| x == r)
                    .map(|(_, s)| s.as_str())
                    .collect();
                bits.push(if terms.is_empty() {
                    "1'b0".to_string()
                } else {
                    format!("({})", terms.join(" | "))
                });
            }
            writeln!(
                v,
                "    wire [{}:0] {name} = {{{}}};",
                NREG - 1,
                bits.join(", ")
            )
            .unwrap();
        }
        self.always(&mut v, &seq, &load_arm, &adv_arm);
        v.push_str("endmodule\n\n`default_nettype wire\n");
        v
    }

    fn header(&self, v: &mut String) {
        let cfg = self.dp.config();
        writeln!(
            v,
            "// spanshade_dp: the span-shading datapath of one design point, Verilog-2001.\n\
             // Generated by spanshade (rtl_model::back); the specification is rtl_model's\n\
             // crate::datapath page. Do not edit: regenerate with `spanshade rtl`.\n\
             //\n\
             // {}, rounding {}, overflow {}, max_len {}, setup latency {} clocks.",
            match cfg.method {
                Method::Quadratic => format!("h {}, iter {}", cfg.h, cfg.iter),
                m => format!("method {m}"),
            },
            cfg.rounding,
            cfg.overflow,
            cfg.max_len,
            self.latency
        )
        .unwrap();
        let list: Vec<String> = RegId::ALL
            .iter()
            .map(|r| format!("{}={}", r.name(), self.f(*r)))
            .collect();
        writeln!(v, "// formats: {}", list.join(" ")).unwrap();
        writeln!(
            v,
            "// ovf bit k is register k of: {}",
            RegId::ALL.map(|r| r.name()).join(" ")
        )
        .unwrap();
        v.push_str("\n`default_nettype none\n\n");
    }

    fn ports(&self, v: &mut String) {
        let mut p = vec![
            "    input  wire clk".to_string(),
            "    input  wire rst".into(),
            "    input  wire in_valid".into(),
            "    output wire in_ready".into(),
        ];
        for (port, r) in self.ports_of(Port::Input) {
            p.push(format!(
                "    input  {} {port}",
                vrange("wire", self.w(r.id))
            ));
        }
        p.push(format!(
            "    input  {} len",
            vrange("wire", self.len_bits())
        ));
        p.push("    output wire out_valid".into());
        p.push("    output wire out_first".into());
        p.push("    output wire out_last".into());
        for (port, r) in self.ports_of(Port::Output) {
            p.push(format!(
                "    output {} {port}",
                vrange("wire", self.w(r.id))
            ));
        }
        p.push(format!("    output wire [{}:0] ovf", NREG - 1));
        p.push("    output wire busy".into());
        writeln!(v, "module spanshade_dp (\n{}\n);", p.join(",\n")).unwrap();
    }

    /// The table's registers of one RTL bank: (register, its Verilog name in the bank).
    fn bank(&self, bank: Bank) -> Vec<(&'static Register, &'static str)> {
        let cfg = self.dp.config();
        rtl_bank(bank, cfg)
            .into_iter()
            .flat_map(|(r, slot)| slot.names.iter().map(move |n| (r, *n)))
            .collect()
    }

    /// (name, width) of every register word: the setup stage's bank (the latched inputs and
    /// their length first), the control state, the iteration stage's bank, from the register
    /// table ([`crate::config::registers::Rtl`]).
    fn register_list(&self) -> Vec<(String, u32)> {
        let mut list: Vec<(String, u32)> = Vec::new();
        let push = |list: &mut Vec<(String, u32)>, prefix: &str, r: &Register, name: &str| {
            for c in r.component_names(&format!("{prefix}_{name}")) {
                list.push((c, self.w(r.id)));
            }
        };
        let (inputs, setup): (Vec<_>, Vec<_>) = self
            .bank(Bank::Setup)
            .into_iter()
            .partition(|(r, _)| r.role == Role::Input);
        for (r, name) in inputs {
            push(&mut list, "s", r, name);
        }
        list.push(("s_len".into(), self.len_bits()));
        for (r, name) in setup {
            push(&mut list, "s", r, name);
        }
        list.push(("s_ovf".into(), NREG as u32));
        list.push(("step".into(), self.step_bits()));
        list.push(("shadow_full".into(), 1));
        list.push(("it_busy".into(), 1));
        list.push(("it_len".into(), self.len_bits()));
        list.push(("it_i".into(), self.counter_bits()));
        for (r, name) in self.bank(Bank::Iteration) {
            push(&mut list, "it", r, name);
        }
        list.push(("it_ovf".into(), NREG as u32));
        list
    }

    /// The register words that are ports of `dir`: (port name, register).
    fn ports_of(&self, dir: Port) -> Vec<(String, &'static Register)> {
        let bank = match dir {
            Port::Output => Bank::Iteration,
            _ => Bank::Setup,
        };
        self.bank(bank)
            .into_iter()
            .filter(|(r, _)| r.rtl.port == dir)
            .flat_map(|(r, name)| r.component_names(name).into_iter().map(move |c| (c, r)))
            .collect()
    }

    fn registers(&self, v: &mut String) {
        writeln!(
            v,
            "\n    // ---- registers (all reset to 0). s_*: the setup stage, which is also the\n    \
             // shadow bank; it_*: the iteration stage. step: 0 idle, k: setup step k next."
        )
        .unwrap();
        for (name, w) in self.register_list() {
            writeln!(v, "    {} {name};", vrange("reg", w)).unwrap();
        }
    }

    fn dt_rom(&self, v: &mut String) {
        let cfg = self.dp.config();
        let f = self.f(RegId::Dt);
        let w = f.width();
        let lw = self.len_bits();
        writeln!(
            v,
            "\n    // ---- dt ROM: {{overflow, dt}} = 1/(len - 1) rounded ({}) from the exact rational\n    \
             // into {f}; len 1 (and any length the unit does not take) gives 0.\n    \
             reg [{w}:0] dt_rom;\n    always @(*) begin\n        case (s_len)",
            self.rnd[RegId::Dt.index()]
        )
        .unwrap();
        for len in 2..=cfg.max_len {
            let (raw, o) = reciprocal_raw(
                (len - 1) as u64,
                f,
                self.rnd[RegId::Dt.index()],
                self.ovf[RegId::Dt.index()],
            );
            let word = ((o as u128) << w) | f.bit_pattern(raw);
            writeln!(
                v,
                "            {}: dt_rom = {}'h{word:x};",
                lit(lw, len as u64),
                w + 1
            )
            .unwrap();
        }
        writeln!(
            v,
            "            default: dt_rom = {};\n        endcase\n    end",
            zeros(w + 1)
        )
        .unwrap();
    }

    fn always(&self, v: &mut String, seq: &str, load_arm: &str, adv_arm: &str) {
        let sb = self.step_bits();
        let cb = self.counter_bits();
        writeln!(
            v,
            "\n    // ---- one clock edge (crate::datapath::next_state)"
        )
        .unwrap();
        v.push_str("    always @(posedge clk) begin\n        if (rst) begin\n");
        for (name, w) in self.register_list() {
            writeln!(v, "            {name} <= {};", zeros(w)).unwrap();
        }
        v.push_str("        end else begin\n");
        // iteration stage first: it reads the bank before the setup stage overwrites it
        writeln!(
            v,
            "        // iteration stage\n        if (load) begin\n            \
             it_busy <= 1'b1;\n            it_i <= {};\n            it_len <= s_len;\n\
             {load_arm}            it_ovf <= s_ovf | f_pix0;\n        \
             end else if (it_busy & ~last_pixel) begin\n            it_i <= i_inc;\n\
             {adv_arm}            it_ovf <= it_ovf | f_pix;\n        \
             end else begin\n            it_busy <= 1'b0;\n        end",
            lit(cb, 0)
        )
        .unwrap();
        let l = lit(sb, self.latency as u64);
        writeln!(
            v,
            "        // shadow bank: full after the last setup step, empty when loaded\n        \
             shadow_full <= (shadow_full & ~load) | (step == {l});"
        )
        .unwrap();
        let mut latch = String::new();
        for (port, _) in self.ports_of(Port::Input) {
            writeln!(latch, "                s_{port} <= {port};").unwrap();
        }
        writeln!(
            v,
            "        // setup stage\n        if (step == {}) begin\n            \
             if (accept) begin\n{latch}                s_len <= len;\n                \
             s_ovf <= {};\n                step <= {};\n            end\n        \
             end else begin\n            case (step)\n{seq}            default: ;\n            \
             endcase\n            step <= (step == {l}) ? {} : step + {};\n        end",
            lit(sb, 0),
            zeros(NREG as u32),
            lit(sb, 1),
            lit(sb, 0),
            lit(sb, 1),
        )
        .unwrap();
        v.push_str("        end\n    end\n");
    }
}
