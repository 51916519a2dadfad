//! Building combinational Verilog from exact operations: every net is a named signed wire of
//! the exact size [`Sized`] gives it, and quantization into a register format is spelled out
//! bit by bit (round, then range check, then wrap or saturate), as `quantize_raw` does it.

use crate::config::Sized;
use crate::fixed_point::{Format, OverflowMode, Rounding};
use std::collections::HashSet;
use std::fmt::Write;

/// A signed wire holding the exact value `raw · 2^-frac`.
#[derive(Clone, Debug)]
pub struct Net {
    pub name: String,
    pub size: Sized,
}

/// A quantized result: the register-format bits and the overflow flag.
#[derive(Clone, Debug)]
pub struct Quantized {
    pub bits: String,
    pub ovf: String,
}

/// Wire declarations, in dependency order.
#[derive(Default)]
pub struct Nets {
    pub text: String,
    declared: HashSet<String>,
}

impl Nets {
    fn declare(&mut self, name: &str, decl: &str, expr: &str, why: &str) -> bool {
        if !self.declared.insert(name.to_string()) {
            return false;
        }
        let pad = if why.is_empty() {
            String::new()
        } else {
            format!("  // {why}")
        };
        writeln!(self.text, "    {decl} {name} = {expr};{pad}").expect("string");
        true
    }

    /// A plain (unsigned) wire of `width` bits, declared with a range even for one bit, since
    /// the quantizer selects bits of it.
    pub fn bits(&mut self, name: &str, width: u32, expr: &str, why: &str) -> String {
        self.declare(name, &format!("wire [{}:0]", width - 1), expr, why);
        name.to_string()
    }

    /// The signed view of a register's bits in format `f` (an unsigned format gains a 0 sign bit).
    pub fn view(&mut self, reg: &str, f: Format) -> Net {
        let size = Sized::of(f);
        let name = format!("v_{reg}");
        let expr = if f.is_signed() {
            reg.to_string()
        } else {
            format!("{{1'b0, {reg}}}")
        };
        self.declare(&name, &vrange("wire signed", size.width), &expr, "");
        Net { name, size }
    }

    /// A signed constant.
    pub fn constant(&mut self, name: &str, raw: i128, frac: i32) -> Net {
        let size = Sized::constant(raw, frac);
        let w = size.width;
        let pattern = (raw as u128) & (u128::MAX >> (128 - w));
        self.declare(
            name,
            &vrange("wire signed", w),
            &format!("{w}'sh{pattern:x}"),
            "",
        );
        Net {
            name: name.to_string(),
            size,
        }
    }

    /// `a` sign-extended to `width` bits after a left shift by `shl` (the binary point moves
    /// with it, so the value is unchanged).
    pub fn extend(&mut self, a: &Net, width: u32, shl: u32) -> Net {
        let w = a.size.width;
        assert!(width >= w + shl, "extend narrows {}", a.name);
        if width == w && shl == 0 {
            return a.clone();
        }
        let rep = width - w - shl;
        let mut parts = Vec::new();
        if rep > 0 {
            parts.push(format!("{{{rep}{{{}[{}]}}}}", a.name, w - 1));
        }
        parts.push(a.name.clone());
        if shl > 0 {
            parts.push(format!("{{{shl}{{1'b0}}}}"));
        }
        let name = format!("{}_e{width}s{shl}", a.name);
        self.declare(
            &name,
            &vrange("wire signed", width),
            &format!("{{{}}}", parts.join(", ")),
            "",
        );
        Net {
            name,
            size: Sized {
                width,
                frac: a.size.frac + shl as i32,
            },
        }
    }

    /// Exact `a + b` (or `a - b`), one bit wider than the wider aligned operand.
    pub fn add(&mut self, name: &str, a: &Net, b: &Net, subtract: bool, why: &str) -> Net {
        let size = a.size.plus(b.size);
        let ea = self.extend(a, size.width, (size.frac - a.size.frac) as u32);
        let eb = self.extend(b, size.width, (size.frac - b.size.frac) as u32);
        let op = if subtract { '-' } else { '+' };
        self.declare(
            name,
            &vrange("wire signed", size.width),
            &format!("{} {op} {}", ea.name, eb.name),
            why,
        );
        Net {
            name: name.to_string(),
            size,
        }
    }

    /// Exact `a · b`.
    pub fn mul(&mut self, name: &str, a: &Net, b: &Net, why: &str) -> Net {
        let size = a.size.times(b.size);
        let ea = self.extend(a, size.width, 0);
        let eb = self.extend(b, size.width, 0);
        self.declare(
            name,
            &vrange("wire signed", size.width),
            &format!("{} * {}", ea.name, eb.name),
            why,
        );
        Net {
            name: name.to_string(),
            size,
        }
    }

    /// `a` quantized into `dst`: rounded by `rounding` to dst's binary point, then, outside
    /// dst's range, wrapped (low bits) or saturated (nearest end); `ovf` is high when out of
    /// range. Names start with `name`.
    pub fn quantize(
        &mut self,
        name: &str,
        a: &Net,
        dst: Format,
        rounding: Rounding,
        overflow: OverflowMode,
    ) -> Quantized {
        let ow = dst.width();
        let k = a.size.frac - dst.frac();
        // the rounded value, a signed word of rw0 bits
        let (rounded, rw0) = if k > 0 {
            let k = k as u32;
            let a = if a.size.width < k + 1 {
                self.extend(a, k + 1, 0)
            } else {
                a.clone()
            };
            let wa = a.size.width;
            let hi = self.bits(
                &format!("{name}_hi"),
                wa - k,
                &format!("{}[{}:{k}]", a.name, wa - 1),
                &format!("drop {k} bits ({rounding})"),
            );
            let up = match rounding {
                Rounding::Trunc => None,
                Rounding::Nearest => Some(format!("{}[{}]", a.name, k - 1)),
                Rounding::Even if k == 1 => Some(format!("{0}[0] & {0}[1]", a.name)),
                Rounding::Even => Some(format!(
                    "{0}[{1}] & ((|{0}[{2}:0]) | {0}[{k}])",
                    a.name,
                    k - 1,
                    k - 2
                )),
            };
            match up {
                None => (hi, wa - k),
                Some(up) => {
                    let upw = self.bits(&format!("{name}_up"), 1, &up, "round up");
                    let w = wa - k + 1;
                    let pad = if w > 2 {
                        format!("{{{}{{1'b0}}}}, ", w - 1)
                    } else {
                        "1'b0, ".to_string()
                    };
                    let r = self.bits(
                        &format!("{name}_rnd"),
                        w,
                        &format!("{{{hi}[{}], {hi}}} + {{{pad}{upw}}}", wa - k - 1),
                        "",
                    );
                    (r, w)
                }
            }
        } else {
            let e = self.extend(a, a.size.width + (-k) as u32, (-k) as u32);
            (e.name, e.size.width)
        };
        // extended so that the range check has a bit above dst's
        let rw = rw0.max(ow + 1);
        let rq = if rw > rw0 {
            self.bits(
                &format!("{name}_wide"),
                rw,
                &format!("{{{{{}{{{rounded}[{}]}}}}, {rounded}}}", rw - rw0, rw0 - 1),
                "",
            )
        } else {
            rounded
        };
        let ok = if dst.is_signed() {
            let top = format!("{rq}[{}:{}]", rw - 1, ow - 1);
            format!("(&{top}) | ~(|{top})")
        } else {
            format!("~(|{rq}[{}:{ow}])", rw - 1)
        };
        let okw = self.bits(&format!("{name}_ok"), 1, &ok, &format!("fits {dst}"));
        let low = format!("{rq}[{}:0]", ow - 1);
        let neg = format!("{rq}[{}]", rw - 1);
        let value = match overflow {
            OverflowMode::Wrap => low,
            OverflowMode::Sat => {
                let sat = match (dst.is_signed(), ow) {
                    (true, 1) => neg.clone(),
                    (true, _) => format!(
                        "({neg} ? {{1'b1, {{{0}{{1'b0}}}}}} : {{1'b0, {{{0}{{1'b1}}}}}})",
                        ow - 1
                    ),
                    (false, _) => format!("({neg} ? {{{ow}{{1'b0}}}} : {{{ow}{{1'b1}}}})"),
                };
                format!("{okw} ? {low} : {sat}")
            }
        };
        let bits = self.bits(
            &format!("{name}_q"),
            ow,
            &value,
            &format!("{dst}, {overflow}"),
        );
        let ovf = self.bits(&format!("{name}_o"), 1, &format!("~{okw}"), "overflow");
        Quantized { bits, ovf }
    }
}

/// `wire [W-1:0]`, or `wire` alone for one bit.
pub fn vrange(kind: &str, width: u32) -> String {
    if width == 1 && !kind.contains("signed") {
        kind.to_string()
    } else {
        format!("{kind} [{}:0]", width - 1)
    }
}
