//! `spanshade_rsqrt.v`: the reciprocal square root unit ([`crate::units::rsqrt`], whose page
//! is its specification) as one combinational module, generated from its parameters: the
//! formats of its registers, their rounding and overflow modes, S (the seed ROM's address
//! bits) and I (Newton steps) and the ROM words the model computed.
//!
//! The module is ONE CLOCK of the iterative unit; its registers stay in the user's bank (for h:
//! the setup bank's `s_rs_*`). From the rs_x word `x` it computes the domain flag `ok` (x > 0),
//! the normalisation (`m = x·4^-j` by a leading-one detect and a left shift), the seed
//! `y0 = ROM[top S bits of m]` and `ys = q_rs_y(y0)`; with I >= 1, one Newton step from the
//! rs_y word `y`: `y2 = q_rs_y2(y·y)`, `xy2 = q_rs_xy2(m·y2)`, `yn = q_rs_y((3 − xy2)·y/2)`;
//! and the output `yo = (I = 0 ? ys : yn)·2^-j`, exact at a fixed binary point
//! ([`RsqrtRtl::output_format`]), which the user rounds into its own register. When `!ok`
//! every word and flag is 0 (the model clears the unit's registers), and the user counts the
//! rs_x overflow and saturates its destination. A second unit with other formats is a second
//! module of another name.

use super::net::{vrange, Net, Nets};
use crate::config::{RegId, Sized};
use crate::fixed_point::{Format, OverflowMode, Rounding};
use crate::units::rsqrt::RsqrtRows;
use crate::units::Rsqrt;
use std::fmt::Write;

/// A register the unit rounds into: its format, rounding and overflow mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rounds {
    pub format: Format,
    pub rounding: Rounding,
    pub overflow: OverflowMode,
}

/// One rsqrt unit's RTL parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct RsqrtRtl {
    /// Its Verilog module name (and file stem).
    pub name: &'static str,
    pub spec: Rsqrt,
    /// The register-table rows it rounds into and counts overflows against
    /// (`RsqrtRows::SETUP`: rs_*; `RsqrtRows::PIXEL`: ny_*).
    pub rows: RsqrtRows,
    /// rs_x's format (the word `x` the caller rounded).
    pub x: Format,
    /// rs_y0's format (the ROM's words).
    pub y0: Format,
    pub y: Rounds,
    pub y2: Rounds,
    pub xy2: Rounds,
    /// The seed ROM: raw rs_y0 words for indices `2^(S-2) ..= 2^S - 1`, and whether each
    /// overflowed (`crate::units::RsqrtUnit::rom`).
    pub rom: Vec<(i128, bool)>,
}

impl RsqrtRtl {
    /// j's range over every positive word of rs_x: `floor((p − F)/2)` for p in 0 ..= W − 1.
    fn j_range(&self) -> (i32, i32) {
        let (w, f) = (self.x.width() as i32, self.x.frac());
        ((-f).div_euclid(2), (w - 1 - f).div_euclid(2))
    }

    /// The format of `yo`: rs_y's word shifted left by `j_max − j` (0 ..= j_max − j_min),
    /// so its binary point is rs_y's plus j_max.
    pub fn output_format(&self) -> Format {
        let (lo, hi) = self.j_range();
        let y = self.y.format;
        Format::new(y.is_signed(), y.width() + (hi - lo) as u32, y.frac() + hi)
            .expect("a shifted rs_y is a format")
    }

    /// Whether the module has the Newton step's ports (I >= 1).
    pub fn newton(&self) -> bool {
        self.spec.iters >= 1
    }

    /// (port, width) of its outputs, in port order (for the user's wires and instance).
    pub fn outputs(&self) -> Vec<(&'static str, u32)> {
        let mut v = vec![
            ("ok", 1),
            ("y0", self.y0.width()),
            ("ys", self.y.format.width()),
        ];
        if self.newton() {
            v.push(("y2", self.y2.format.width()));
            v.push(("xy2", self.xy2.format.width()));
            v.push(("yn", self.y.format.width()));
        }
        v.push(("yo", self.output_format().width()));
        for (f, _) in self.flags() {
            v.push((f, 1));
        }
        v
    }

    /// The overflow flags it has: (port, the row it counts against).
    pub fn flags(&self) -> Vec<(&'static str, RegId)> {
        let r = self.rows;
        let mut v = vec![("o_y0", r.y0), ("o_ys", r.y)];
        if self.newton() {
            v.extend([("o_y2", r.y2), ("o_xy2", r.xy2), ("o_yn", r.y)]);
        }
        v
    }

    /// (port, width) of its inputs: `x`, and `y` with a Newton step.
    pub fn inputs(&self) -> Vec<(&'static str, u32)> {
        let mut v = vec![("x", self.x.width())];
        if self.newton() {
            v.push(("y", self.y.format.width()));
        }
        v
    }

    /// An instance `inst` whose ports connect to `prefix<port>` wires (declared here, the
    /// outputs; the inputs are given).
    pub fn instance(&self, inst: &str, prefix: &str, inputs: &[(&str, &str)]) -> String {
        let mut t = String::new();
        for (p, w) in self.outputs() {
            writeln!(t, "    {} {prefix}{p};", vrange("wire", w)).unwrap();
        }
        let mut conns: Vec<String> = inputs
            .iter()
            .map(|(p, net)| format!(".{p}({net})"))
            .collect();
        conns.extend(
            self.outputs()
                .iter()
                .map(|(p, _)| format!(".{p}({prefix}{p})")),
        );
        writeln!(
            t,
            "    {} {inst} (\n        {}\n    );",
            self.name,
            conns.join(",\n        ")
        )
        .unwrap();
        t
    }

    /// The module's text.
    pub fn module(&self) -> String {
        let x = self.x;
        let w = x.width();
        let s = self.spec.seed_bits;
        let (jlo, jhi) = self.j_range();
        let mut n = Nets::default();
        // domain: every positive word
        let ok = if x.is_signed() {
            if w == 1 {
                "1'b0".to_string()
            } else {
                format!("~x[{}] & (|x[{}:0])", w - 1, w - 2)
            }
        } else {
            "|x".to_string()
        };
        n.bits("ok_w", 1, &ok, "x > 0: the unit's domain");
        // normaliser: the leading one at p gives sh = W − 1 − F − 2j and osh = j_max − j
        let top = if x.is_signed() {
            w as i32 - 2
        } else {
            w as i32 - 1
        };
        let shb = super::verilog::bits_for(w);
        let ob = super::verilog::bits_for((jhi - jlo) as u32);
        let mut f = String::new();
        writeln!(
            f,
            "    // leading one of x at bit p: {{sh, osh}} with m = x << sh and yo = y << osh\n    \
             // (j = floor((p - F)/2), sh = W - 1 - F - 2j, osh = j_max - j; F = {}, j in {jlo} ..= {jhi})\n    \
             function [{}:0] norm;\n        input [{}:0] v;\n        begin\n            casez (v)",
            x.frac(),
            shb + ob - 1,
            w - 1
        )
        .unwrap();
        for p in (0..=top).rev() {
            let j = (p - x.frac()).div_euclid(2);
            let sh = w as i32 - 1 - x.frac() - 2 * j;
            let osh = jhi - j;
            let pattern: String = (0..w as i32)
                .rev()
                .map(|b| match b.cmp(&p) {
                    std::cmp::Ordering::Greater => '0',
                    std::cmp::Ordering::Equal => '1',
                    std::cmp::Ordering::Less => '?',
                })
                .collect();
            writeln!(
                f,
                "                {w}'b{pattern}: norm = {{{shb}'d{sh}, {ob}'d{osh}}};"
            )
            .unwrap();
        }
        writeln!(
            f,
            "                default: norm = {{{}{{1'b0}}}};\n            endcase\n        end\n    endfunction",
            shb + ob
        )
        .unwrap();
        n.text.push_str(&f);
        n.bits("nrm", shb + ob, "norm(x)", "");
        let m_size = Sized {
            width: w + 2,
            frac: w as i32 - 1,
        };
        let m_expr = format!("{{2'b00, x}} << nrm[{}:{ob}]", shb + ob - 1);
        n.text.push_str(&format!(
            "    wire signed [{}:0] rsqm = {m_expr};  // m = x·4^-j in [1, 4), u{}f{}\n",
            w + 1,
            w + 1,
            w - 1
        ));
        let m = Net {
            name: "rsqm".into(),
            size: m_size,
        };
        // seed ROM, addressed by m's top S bits (below m's sign bit)
        let idx = if w + 1 >= s {
            format!("rsqm[{}:{}]", w, w + 1 - s)
        } else {
            format!("{{rsqm[{w}:0], {}'d0}}", s - w - 1)
        };
        n.bits("idx", s, &idx, "top S bits of m");
        let yw = self.y0.width();
        let mut rom = String::new();
        writeln!(
            rom,
            "    // seed ROM: {{overflow, y0}} for indices {} ..= {} (2/(sqrt(a) + sqrt(b)) on\n    \
             // [a, b) = [i, i + 1)·2^(2-S), rounded into {})\n    \
             function [{yw}:0] seed;\n        input [{}:0] i;\n        begin\n            case (i)",
            self.spec.first_index(),
            (1u32 << s) - 1,
            self.y0,
            s - 1
        )
        .unwrap();
        for (k, (raw, o)) in self.rom.iter().enumerate() {
            let word = ((*o as u128) << yw) | self.y0.bit_pattern(*raw);
            writeln!(
                rom,
                "                {s}'d{}: seed = {}'h{word:x};",
                self.spec.first_index() + k as u32,
                yw + 1
            )
            .unwrap();
        }
        writeln!(
            rom,
            "                default: seed = {{{}{{1'b0}}}};\n            endcase\n        end\n    endfunction",
            yw + 1
        )
        .unwrap();
        n.text.push_str(&rom);
        n.bits("rom", yw + 1, "seed(idx)", "");
        let y0q = n.bits("y0_w", yw, &format!("rom[{}:0]", yw - 1), "");
        let y0v = n.view(&y0q, self.y0);
        let qs = self.q(&mut n, "q_ys", &y0v, self.y);
        let mut outs: Vec<(String, String)> = vec![
            ("ok".into(), "ok_w".into()),
            ("y0".into(), gate(&y0q, yw)),
            ("ys".into(), gate(&qs.bits, self.y.format.width())),
            ("o_y0".into(), format!("ok_w & rom[{yw}]")),
            ("o_ys".into(), format!("ok_w & {}", qs.ovf)),
        ];
        let ysel = if self.newton() {
            let yv = n.view("y", self.y.format);
            let yy = n.mul("rsqyy", &yv, &yv, "y·y");
            let q2 = self.q(&mut n, "q_y2", &yy, self.y2);
            let y2v = n.view(&q2.bits, self.y2.format);
            let xy = n.mul("rsqxy2", &m, &y2v, "m·y2");
            let qx = self.q(&mut n, "q_xy2", &xy, self.xy2);
            let xyv = n.view(&qx.bits, self.xy2.format);
            let three = n.constant("three", 3, 0);
            let t = n.add("rsqt", &three, &xyv, true, "3 - xy2");
            let ty = n.mul("rsqty", &t, &yv, "(3 - xy2)·y");
            let half = Net {
                name: ty.name.clone(),
                size: ty.size.scale_pow2(-1),
            };
            let qn = self.q(&mut n, "q_yn", &half, self.y);
            outs.push(("y2".into(), gate(&q2.bits, self.y2.format.width())));
            outs.push(("xy2".into(), gate(&qx.bits, self.xy2.format.width())));
            outs.push(("yn".into(), gate(&qn.bits, self.y.format.width())));
            outs.push(("o_y2".into(), format!("ok_w & {}", q2.ovf)));
            outs.push(("o_xy2".into(), format!("ok_w & {}", qx.ovf)));
            outs.push(("o_yn".into(), format!("ok_w & {}", qn.ovf)));
            gate(&qn.bits, self.y.format.width())
        } else {
            gate(&qs.bits, self.y.format.width())
        };
        // output: y·2^-j = (y << osh)·2^-(F_y + j_max)
        let of = self.output_format();
        let yw = self.y.format.width();
        let ext = of.width() - yw;
        let fill = if self.y.format.is_signed() {
            format!("{{{ext}{{ysel[{}]}}}}", yw - 1)
        } else {
            format!("{{{ext}{{1'b0}}}}")
        };
        n.bits("ysel", yw, &ysel, "the y this clock computed");
        n.bits(
            "yo_w",
            of.width(),
            &format!("{{{fill}, ysel}} << nrm[{}:0]", ob - 1),
            &format!("y·2^-j in {of}"),
        );
        outs.push(("yo".into(), "yo_w".into()));

        let mut t = String::new();
        writeln!(
            t,
            "// {}: the reciprocal square root unit (rtl_model::units::rsqrt), one clock of it,\n\
             // combinational, Verilog-2001. Generated by spanshade (rtl_model::back). Do not edit.\n\
             //\n\
             // S = {s}, I = {}; rs_x {}, rs_y0 {}, rs_y {}, rs_y2 {}, rs_xy2 {}; yo is {of}.\n\
             // Outputs are 0 when !ok (x <= 0).\n\n`default_nettype none\n",
            self.name,
            self.spec.iters,
            self.x,
            self.y0,
            self.y.format,
            self.y2.format,
            self.xy2.format,
        )
        .unwrap();
        let mut ports: Vec<String> = self
            .inputs()
            .iter()
            .map(|(p, w)| format!("    input  {} {p}", vrange("wire", *w)))
            .collect();
        ports.extend(
            self.outputs()
                .iter()
                .map(|(p, w)| format!("    output {} {p}", vrange("wire", *w))),
        );
        writeln!(t, "module {} (\n{}\n);", self.name, ports.join(",\n")).unwrap();
        t.push_str(&n.text);
        t.push('\n');
        for (p, _) in self.outputs() {
            let e = &outs.iter().find(|(o, _)| o == p).expect("an output").1;
            writeln!(t, "    assign {p} = {e};").unwrap();
        }
        t.push_str("endmodule\n\n`default_nettype wire\n");
        t
    }

    fn q(&self, n: &mut Nets, name: &str, a: &Net, r: Rounds) -> super::net::Quantized {
        n.quantize(name, a, r.format, r.rounding, r.overflow)
    }
}

/// `ok_w ? word : 0`.
fn gate(word: &str, width: u32) -> String {
    format!("ok_w ? {word} : {{{width}{{1'b0}}}}")
}
