//! The datapath of a design point as synthesizable Verilog-2001, one module per stage
//! ([`super::modules`] lists them): `spanshade_setup` (the input latch, the setup schedule and
//! the setup bank, which is also the shadow bank), `spanshade_iter` (the iteration bank and the
//! per-pixel arithmetic) and the top `spanshade_dp`, which only connects the two.
//!
//! One clock, a synchronous active-high reset. Every register is a plain bit vector of its
//! format's width; every intermediate is a signed wire of the exact size the model's arithmetic
//! needs ([`crate::config::intermediates`]); every rounding point is one [`Nets::quantize`].
//! The setup stage computes all its steps' results from its registers in parallel and the step
//! counter chooses which registers take them, so the schedule, the shadow bank and the
//! handshake are those of [`crate::datapath`], edge for edge. The stages' ports: see
//! [`super::bank`] for the setup bank's words the iteration stage reads (`bank_<word>`), and
//! `load` (iteration to setup), `bank_full`, `setup_busy` (setup to iteration).

use super::bank;
use super::net::{vrange, Net, Nets, Quantized};
use super::rsqrt::{Rounds, RsqrtRtl};
use super::{check_buildable, Module, RtlError, TOP};
use crate::config::registers::{rtl_bank, Bank, Port, Role};
use crate::config::{RegId, Register, NREG};
use crate::fixed_point::{reciprocal_raw, Format, OverflowMode, Rounding};
use crate::units::RsqrtUnit;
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

pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

/// Every module of `dp`'s RTL in one text (top last): a single-file view of [`super::modules`].
pub fn verilog(dp: &Datapath) -> Result<String, RtlError> {
    Ok(join(&stage_modules(dp, None)?))
}

/// [`verilog`] with one fault in it.
pub fn verilog_mutant(dp: &Datapath, m: Mutation) -> Result<String, RtlError> {
    Ok(join(&stage_modules(dp, Some(m))?))
}

fn join(modules: &[Module]) -> String {
    modules
        .iter()
        .map(|m| m.text.as_str())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The modules of `dp` (with one fault in them, if `m`), top last.
pub(super) fn stage_modules(dp: &Datapath, m: Option<Mutation>) -> Result<Vec<Module>, RtlError> {
    check_buildable(dp)?;
    Ok(Design::new(dp, m).modules())
}

/// One stage's generated parts: its nets, its clocked arms (setup: the step case arms;
/// iteration: the load arm, and `adv` the arm of every further pixel) and the overflow flag
/// wires of each clock (name, (register, flag) terms).
pub(super) struct Stage {
    pub nets: Nets,
    pub arms: String,
    pub adv: String,
    pub flags: Vec<(String, Vec<(RegId, String)>)>,
}

pub(super) struct Design<'a> {
    pub dp: &'a Datapath,
    pub fmt: [Format; NREG],
    pub rnd: [Rounding; NREG],
    pub ovf: [OverflowMode; NREG],
    /// Setup clocks (L).
    pub latency: u32,
}

/// Bits of an unsigned counter holding 0 ..= n.
pub(super) fn bits_for(n: u32) -> u32 {
    (32 - n.leading_zeros()).max(1)
}

pub(super) fn lit(width: u32, v: u64) -> String {
    format!("{width}'d{v}")
}

pub(super) fn zeros(width: u32) -> String {
    format!("{{{width}{{1'b0}}}}")
}

impl<'a> Design<'a> {
    pub(super) fn new(dp: &'a Datapath, m: Option<Mutation>) -> Design<'a> {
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

    /// The rsqrt unit of an `rsqrt:S,I` h, with this design's (possibly mutated) formats and
    /// modes; its seed ROM is the model's ([`crate::units::RsqrtUnit`]) for those formats.
    pub(super) fn rsqrt(&self) -> Option<RsqrtRtl> {
        let spec = super::rsqrt_h(self.dp.config())?;
        let mut formats = self.dp.config().formats;
        for r in RegId::ALL {
            formats.set(r, self.f(r));
        }
        let y0 = RegId::RsY0.index();
        let unit = RsqrtUnit::new(spec, &formats, self.rnd[y0], self.ovf[y0]);
        let rounds = |r: RegId| Rounds {
            format: self.f(r),
            rounding: self.rnd[r.index()],
            overflow: self.ovf[r.index()],
        };
        Some(RsqrtRtl {
            name: super::RSQRT,
            spec,
            rows: crate::units::rsqrt::RsqrtRows::SETUP,
            x: self.f(RegId::RsX),
            y0: self.f(RegId::RsY0),
            y: rounds(RegId::RsY),
            y2: rounds(RegId::RsY2),
            xy2: rounds(RegId::RsXy2),
            rom: unit.rom().to_vec(),
        })
    }

    pub(super) fn f(&self, r: RegId) -> Format {
        self.fmt[r.index()]
    }

    pub(super) fn w(&self, r: RegId) -> u32 {
        self.f(r).width()
    }

    pub(super) fn q(&self, nets: &mut Nets, name: &str, a: &Net, r: RegId) -> Quantized {
        let i = r.index();
        nets.quantize(name, a, self.fmt[i], self.rnd[i], self.ovf[i])
    }

    pub(super) fn len_bits(&self) -> u32 {
        bits_for(self.dp.config().max_len)
    }

    pub(super) fn counter_bits(&self) -> u32 {
        self.dp.config().counter_bits()
    }

    pub(super) fn step_bits(&self) -> u32 {
        bits_for(self.latency)
    }

    /// The modules: setup, iteration, top (last).
    fn modules(&self) -> Vec<Module> {
        let setup = self.setup_stage();
        let iter = self.iter_stage();
        let setup_regs = self.setup_registers();
        let body = self.iter_body(&iter);
        let (body, bank) = bank::ports(&body, &setup_regs);
        let layout = super::layout(self.dp);
        let at = |name: &str| {
            layout
                .iter()
                .find(|m| m.name == name)
                .expect("a module of the layout")
        };
        let module = |name: &str, text: String| {
            let m = at(name);
            Module {
                file: m.file,
                name: m.name,
                stage: m.stage,
                text,
            }
        };
        let mut v = Vec::new();
        if let Some(u) = self.rsqrt() {
            v.push(module(u.name, u.module()));
        }
        v.extend([
            module(super::SETUP, self.setup_module(&setup, &setup_regs, &bank)),
            module(super::ITER, self.iter_module(&body, &bank)),
            module(TOP, self.top_module(&bank)),
        ]);
        v
    }

    fn header(&self, v: &mut String, module: &str, what: &str) {
        let cfg = self.dp.config();
        writeln!(
            v,
            "// {module}: {what}, Verilog-2001.\n\
             // Generated by spanshade (rtl_model::back); the specification is rtl_model's\n\
             // crate::datapath page. Do not edit: regenerate with `spanshade rtl`.\n\
             //\n\
             // {}, rounding {}, overflow {}, max_len {}, setup latency {} clocks.",
            match cfg.method {
                crate::config::Method::Quadratic => format!("h {}, iter {}", cfg.h, cfg.iter),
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

    fn module_text(&self, name: &str, what: &str, ports: &[String], body: &str) -> String {
        let mut v = String::new();
        self.header(&mut v, name, what);
        writeln!(v, "module {name} (\n{}\n);", ports.join(",\n")).unwrap();
        v.push_str(body);
        v.push_str("endmodule\n\n`default_nettype wire\n");
        v
    }

    fn port(dir: &str, width: u32, name: &str) -> String {
        format!("    {dir} {} {name}", vrange("wire", width))
    }

    /// The unit's ports (the top's): the handshake, the input words and len, the outputs.
    fn unit_ports(&self) -> (Vec<String>, Vec<String>) {
        let mut inputs = vec![
            Self::port("input ", 1, "clk"),
            Self::port("input ", 1, "rst"),
            Self::port("input ", 1, "in_valid"),
            Self::port("output", 1, "in_ready"),
        ];
        for (port, r) in self.ports_of(Port::Input) {
            inputs.push(Self::port("input ", self.w(r.id), &port));
        }
        inputs.push(Self::port("input ", self.len_bits(), "len"));
        let mut outputs = vec![
            Self::port("output", 1, "out_valid"),
            Self::port("output", 1, "out_first"),
            Self::port("output", 1, "out_last"),
        ];
        for (port, r) in self.ports_of(Port::Output) {
            outputs.push(Self::port("output", self.w(r.id), &port));
        }
        outputs.push(Self::port("output", NREG as u32, "ovf"));
        outputs.push(Self::port("output", 1, "busy"));
        (inputs, outputs)
    }

    /// The table's registers of one RTL bank: (register, its Verilog name in the bank).
    fn bank(&self, bank: Bank) -> Vec<(&'static Register, &'static str)> {
        let cfg = self.dp.config();
        rtl_bank(bank, cfg)
            .into_iter()
            .flat_map(|(r, slot)| slot.names.iter().map(move |n| (r, *n)))
            .collect()
    }

    fn words_of(&self, list: &mut Vec<(String, u32)>, prefix: &str, r: &Register, name: &str) {
        for c in r.component_names(&format!("{prefix}_{name}")) {
            list.push((c, self.w(r.id)));
        }
    }

    /// (name, width) of every register word of the setup stage: its bank (the latched inputs
    /// and their length first) from the register table ([`crate::config::registers::Rtl`]),
    /// its overflow flags and its control state.
    fn setup_registers(&self) -> Vec<(String, u32)> {
        let mut list: Vec<(String, u32)> = Vec::new();
        let (inputs, setup): (Vec<_>, Vec<_>) = self
            .bank(Bank::Setup)
            .into_iter()
            .partition(|(r, _)| r.role == Role::Input);
        for (r, name) in inputs {
            self.words_of(&mut list, "s", r, name);
        }
        list.push(("s_len".into(), self.len_bits()));
        for (r, name) in setup {
            self.words_of(&mut list, "s", r, name);
        }
        list.push(("s_ovf".into(), NREG as u32));
        list.push(("step".into(), self.step_bits()));
        list.push(("shadow_full".into(), 1));
        list
    }

    /// (name, width) of every register word of the iteration stage.
    fn iter_registers(&self) -> Vec<(String, u32)> {
        let mut list: Vec<(String, u32)> = vec![
            ("it_busy".into(), 1),
            ("it_len".into(), self.len_bits()),
            ("it_i".into(), self.counter_bits()),
        ];
        for (r, name) in self.bank(Bank::Iteration) {
            self.words_of(&mut list, "it", r, name);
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

    fn declare_registers(v: &mut String, what: &str, list: &[(String, u32)]) {
        writeln!(v, "\n    // ---- registers (all reset to 0). {what}").unwrap();
        for (name, w) in list {
            writeln!(v, "    {} {name};", vrange("reg", *w)).unwrap();
        }
    }

    fn reset_registers(v: &mut String, list: &[(String, u32)]) {
        v.push_str("    always @(posedge clk) begin\n        if (rst) begin\n");
        for (name, w) in list {
            writeln!(v, "            {name} <= {};", zeros(*w)).unwrap();
        }
        v.push_str("        end else begin\n");
    }

    /// The overflow flags of each clock's quantizations, one wire per clock (bit = register).
    fn flag_wires(v: &mut String, flags_of: &[(String, Vec<(RegId, String)>)]) {
        writeln!(
            v,
            "\n    // ---- overflow flags of each clock's quantizations (bit = register)"
        )
        .unwrap();
        for (name, fl) in flags_of {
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
    }

    /// The setup stage's ports to its rsqrt unit (output?, port, width): `rsq_x` (and `rsq_y`
    /// with a Newton step) out, every output of the unit in as `rsq_<port>`. The unit is a
    /// sibling of the stages under the top, not nested in the setup stage: one level of
    /// hierarchy (Yosys 0.23's `stat -json` prints a stray text line for a nested one).
    fn rsqrt_ports(u: &RsqrtRtl) -> Vec<(bool, String, u32)> {
        let mut v: Vec<(bool, String, u32)> = u
            .inputs()
            .iter()
            .map(|(p, w)| (true, format!("rsq_{p}"), *w))
            .collect();
        v.extend(
            u.outputs()
                .iter()
                .map(|(p, w)| (false, format!("rsq_{p}"), *w)),
        );
        v
    }

    /// `spanshade_setup`: the input latch, the step counter, the setup bank (= shadow bank)
    /// and its arithmetic. `bank`: the words the iteration stage reads, driven as `bank_<word>`.
    fn setup_module(&self, st: &Stage, regs: &[(String, u32)], bank: &[(String, u32)]) -> String {
        let sb = self.step_bits();
        let (mut ports, _) = self.unit_ports();
        ports.push(Self::port("input ", 1, "load"));
        ports.push(Self::port("output", 1, "bank_full"));
        ports.push(Self::port("output", 1, "setup_busy"));
        for (name, w) in bank {
            ports.push(Self::port("output", *w, &bank::port_name(name)));
        }
        let rsqrt = self.rsqrt();
        if let Some(u) = &rsqrt {
            for (dir, p, w) in Self::rsqrt_ports(u) {
                ports.push(Self::port(if dir { "output" } else { "input " }, w, &p));
            }
        }
        let mut v = String::new();
        Self::declare_registers(
            &mut v,
            "s_*: the setup stage's bank, which is also\n    \
             // the shadow bank; step: 0 idle, k: setup step k next; shadow_full: the bank holds a\n    \
             // span the iteration stage has not loaded.",
            regs,
        );
        writeln!(
            v,
            "\n    // ---- control (crate::datapath: Timing)\n    \
             assign in_ready = ~rst & (step == {}) & (~shadow_full | load);\n    \
             wire accept = in_valid & in_ready;\n    \
             assign bank_full = shadow_full;\n    \
             assign setup_busy = shadow_full | (step != {});",
            lit(sb, 0),
            lit(sb, 0),
        )
        .unwrap();
        if !bank.is_empty() {
            writeln!(
                v,
                "\n    // ---- the shadow bank, as the iteration stage reads it"
            )
            .unwrap();
        }
        for (name, _) in bank {
            writeln!(v, "    assign {} = {name};", bank::port_name(name)).unwrap();
        }
        self.dt_rom(&mut v);
        writeln!(
            v,
            "\n    // ---- datapath: every intermediate at its exact width"
        )
        .unwrap();
        v.push_str(&st.nets.text);
        if let Some(u) = &rsqrt {
            writeln!(v, "    assign rsq_x = rsq_xin;").unwrap();
            if u.newton() {
                writeln!(v, "    assign rsq_y = s_rs_y;").unwrap();
            }
        }
        Self::flag_wires(&mut v, &st.flags);
        writeln!(
            v,
            "\n    // ---- one clock edge (crate::datapath::next_state)"
        )
        .unwrap();
        Self::reset_registers(&mut v, regs);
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
             end else begin\n            case (step)\n{}            default: ;\n            \
             endcase\n            step <= (step == {l}) ? {} : step + {};\n        end",
            lit(sb, 0),
            zeros(NREG as u32),
            lit(sb, 1),
            st.arms,
            lit(sb, 0),
            lit(sb, 1),
        )
        .unwrap();
        v.push_str("        end\n    end\n");
        self.module_text(
            super::SETUP,
            "the setup stage of the span-shading datapath of one design point",
            &ports,
            &v,
        )
    }

    /// The iteration stage's body, reading the setup bank as `s_<word>` (made ports by
    /// [`bank::ports`]).
    fn iter_body(&self, st: &Stage) -> String {
        let cb = self.counter_bits();
        let lw = self.len_bits();
        let regs = self.iter_registers();
        let mut v = String::new();
        Self::declare_registers(
            &mut v,
            "it_*: the iteration stage (the active bank,\n    \
             // the pixel counter it_i, the span's length and overflow flags).",
            &regs,
        );
        writeln!(
            v,
            "\n    // ---- control (crate::datapath: Timing)\n    \
             wire [{}:0] i_next = {} + {};  // the pixel after this one\n    \
             wire [{}:0] i_inc = it_i + {};\n    \
             wire last_pixel = it_busy & (i_next >= it_len);\n    \
             assign load = bank_full & (~it_busy | last_pixel);\n    \
             assign out_valid = it_busy;\n    \
             assign out_first = it_busy & (it_i == {});\n    \
             assign out_last = last_pixel;\n    \
             assign busy = it_busy | setup_busy;\n    \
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
            lit(cb, 0),
        )
        .unwrap();
        for (port, _) in self.ports_of(Port::Output) {
            writeln!(v, "    assign {port} = it_{port};").unwrap();
        }
        writeln!(
            v,
            "\n    // ---- datapath: every intermediate at its exact width"
        )
        .unwrap();
        v.push_str(&st.nets.text);
        Self::flag_wires(&mut v, &st.flags);
        writeln!(
            v,
            "\n    // ---- one clock edge (crate::datapath::next_state)"
        )
        .unwrap();
        Self::reset_registers(&mut v, &regs);
        writeln!(
            v,
            "        if (load) begin\n            \
             it_busy <= 1'b1;\n            it_i <= {};\n            it_len <= s_len;\n\
             {}            it_ovf <= s_ovf | f_pix0;\n        \
             end else if (it_busy & ~last_pixel) begin\n            it_i <= i_inc;\n\
             {}            it_ovf <= it_ovf | f_pix;\n        \
             end else begin\n            it_busy <= 1'b0;\n        end",
            lit(cb, 0),
            st.arms,
            st.adv,
        )
        .unwrap();
        v.push_str("        end\n    end\n");
        v
    }

    /// `spanshade_iter`: `body` with the setup bank's words as the inputs `bank`.
    fn iter_module(&self, body: &str, bank: &[(String, u32)]) -> String {
        let (_, outputs) = self.unit_ports();
        let mut ports = vec![
            Self::port("input ", 1, "clk"),
            Self::port("input ", 1, "rst"),
            Self::port("input ", 1, "bank_full"),
            Self::port("input ", 1, "setup_busy"),
            Self::port("output", 1, "load"),
        ];
        for (name, w) in bank {
            ports.push(Self::port("input ", *w, &bank::port_name(name)));
        }
        ports.extend(outputs);
        self.module_text(
            super::ITER,
            "the iteration stage of the span-shading datapath of one design point",
            &ports,
            body,
        )
    }

    /// `spanshade_dp`: the unit's ports, the two stages and the wires between them; no logic.
    fn top_module(&self, bank: &[(String, u32)]) -> String {
        let (inputs, outputs) = self.unit_ports();
        let ports: Vec<String> = inputs.into_iter().chain(outputs).collect();
        let mut v = String::new();
        writeln!(
            v,
            "\n    // ---- between the stages: the handshake of the shadow bank and its words\n    \
             wire load;\n    wire bank_full;\n    wire setup_busy;"
        )
        .unwrap();
        let bank_ports: Vec<String> = bank.iter().map(|(n, _)| bank::port_name(n)).collect();
        for ((_, w), p) in bank.iter().zip(&bank_ports) {
            writeln!(v, "    {} {p};", vrange("wire", *w)).unwrap();
        }
        let rsqrt = self.rsqrt();
        let mut rsq_names: Vec<String> = Vec::new();
        if let Some(u) = &rsqrt {
            writeln!(
                v,
                "\n    // ---- the setup stage's rsqrt unit (rtl_model::units::rsqrt)"
            )
            .unwrap();
            let mut inputs = Vec::new();
            for (p, w) in u.inputs() {
                writeln!(v, "    {} rsq_{p};", vrange("wire", w)).unwrap();
                inputs.push((p, format!("rsq_{p}")));
            }
            let inputs: Vec<(&str, &str)> = inputs.iter().map(|(p, n)| (*p, n.as_str())).collect();
            v.push_str(&u.instance(super::RSQRT_INSTANCE, "rsq_", &inputs));
            rsq_names = Self::rsqrt_ports(u)
                .into_iter()
                .map(|(_, p, _)| p)
                .collect();
        }
        let conn = |names: &[String]| -> String {
            names
                .iter()
                .map(|s| format!(".{s}({s})"))
                .collect::<Vec<_>>()
                .join(",\n        ")
        };
        let input_ports: Vec<String> = self
            .ports_of(Port::Input)
            .into_iter()
            .map(|p| p.0)
            .collect();
        let output_ports: Vec<String> = self
            .ports_of(Port::Output)
            .into_iter()
            .map(|p| p.0)
            .collect();
        let mut s: Vec<String> = ["clk", "rst", "in_valid", "in_ready"]
            .map(String::from)
            .to_vec();
        s.extend(input_ports);
        s.extend(["len", "load", "bank_full", "setup_busy"].map(String::from));
        s.extend(bank_ports.iter().cloned());
        s.extend(rsq_names);
        let mut i: Vec<String> = ["clk", "rst", "bank_full", "setup_busy", "load"]
            .map(String::from)
            .to_vec();
        i.extend(bank_ports.iter().cloned());
        i.extend(["out_valid", "out_first", "out_last"].map(String::from));
        i.extend(output_ports);
        i.extend(["ovf", "busy"].map(String::from));
        writeln!(
            v,
            "\n    {} {} (\n        {}\n    );\n\n    {} {} (\n        {}\n    );",
            super::SETUP,
            super::SETUP_INSTANCE,
            conn(&s),
            super::ITER,
            super::ITER_INSTANCE,
            conn(&i),
        )
        .unwrap();
        self.module_text(
            TOP,
            "the span-shading datapath of one design point (its two stages)",
            &ports,
            &v,
        )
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
}
