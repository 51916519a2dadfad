//! Static check that every exact intermediate of the datapath fits the model's `i128`.
//!
//! It follows the order of operations documented in `crate::datapath` with magnitudes only:
//! a product needs the sum of its operands' magnitude bits, a sum one bit more than its larger
//! aligned operand.

use super::{ConfigError, DatapathConfig, IterMethod, Method, RegId};
use crate::fixed_point::Format;

#[derive(Clone, Copy)]
struct Bits {
    mag: u32,
    frac: i32,
}

fn of(f: Format) -> Bits {
    Bits {
        mag: f.magnitude_bits(),
        frac: f.frac(),
    }
}

fn mul(a: Bits, b: Bits) -> Bits {
    Bits {
        mag: a.mag + b.mag,
        frac: a.frac + b.frac,
    }
}

fn add(a: Bits, b: Bits) -> Bits {
    let f = a.frac.max(b.frac);
    let ma = a.mag as i64 + (f - a.frac) as i64;
    let mb = b.mag as i64 + (f - b.frac) as i64;
    Bits {
        mag: (ma.max(mb) + 1).min(u32::MAX as i64) as u32,
        frac: f,
    }
}

fn fits(op: &'static str, b: Bits) -> Result<Bits, ConfigError> {
    if b.mag > 127 {
        Err(ConfigError::TooWide {
            op,
            bits: b.mag + 1,
        })
    } else {
        Ok(b)
    }
}

pub fn check(cfg: &DatapathConfig) -> Result<(), ConfigError> {
    if cfg.method != Method::Quadratic {
        return super::method_widths::check(cfg);
    }
    let f = &cfg.formats;
    let (inp, r, h, coef, s, g, p, dt) = (
        of(f[RegId::In]),
        of(f[RegId::R]),
        of(f[RegId::H]),
        of(f[RegId::Coef]),
        of(f[RegId::S]),
        of(f[RegId::G]),
        of(f[RegId::P]),
        of(f[RegId::Dt]),
    );
    let prod = fits("r = Nl·Np", mul(inp, inp))?;
    // The dot product accumulates from an exact 0·2^0 (`Exact::new(0, 0)`): a product with a
    // negative fraction count is shifted up to 2^0 before it is added.
    let zero = Bits { mag: 0, frac: 0 };
    fits("r = Nl·Np", add(add(add(zero, prod), prod), prod))?;
    if cfg.h.coefficients().is_some() {
        fits("h = c·r + c (first Horner step)", add(mul(coef, r), coef))?;
        fits("h = h·r + c", add(mul(h, r), coef))?;
    }
    fits("S = Nl + Np", add(inp, inp))?;
    let four_h = Bits {
        mag: h.mag,
        frac: h.frac - 2,
    };
    let k = fits("2 - 4h", add(Bits { mag: 2, frac: 0 }, four_h))?;
    fits("G = (2 - 4h)·S", mul(k, s))?;
    fits("P = (Np - Nl) - G", add(add(inp, inp), g))?;
    let gdt = fits("G·dt", mul(g, dt))?;
    fits("W0 = (G·dt + P)·dt", mul(add(gdt, p), dt))?;
    fits("D = 2·G·dt·dt", mul(gdt, dt))?;
    match cfg.iter {
        IterMethod::Fdiff => {
            fits("N + W", add(of(f[RegId::N]), of(f[RegId::W])))?;
            fits("W + D", add(of(f[RegId::W]), of(f[RegId::D])))?;
        }
        IterMethod::Horner => {
            let counter = Bits {
                mag: cfg.counter_bits(),
                frac: 0,
            };
            fits("t = i·dt", mul(counter, dt))?;
            fits("A = G·t + P", add(mul(g, of(f[RegId::T])), p))?;
            fits(
                "N = A·t + Q",
                add(mul(of(f[RegId::A]), of(f[RegId::T])), of(f[RegId::Q])),
            )?;
        }
    }
    Ok(())
}

/// An exact intermediate's size: a signed (two's-complement) word of `width` bits with `frac`
/// fraction bits. Every register value enters arithmetic as such a word (an unsigned format
/// gains a zero sign bit), so RTL needs one kind of arithmetic and the sizes compose by two
/// rules: a product of `a` and `b` bits takes `a + b` bits, a sum one bit more than its wider
/// operand once both are aligned to the finer binary point. Both bounds hold for every operand
/// value, so an intermediate of this size is exact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sized {
    pub width: u32,
    pub frac: i32,
}

impl Sized {
    /// A register of format `f`, as a signed word.
    pub fn of(f: Format) -> Sized {
        Sized {
            width: f.width() + !f.is_signed() as u32,
            frac: f.frac(),
        }
    }
    /// The smallest signed word holding the constant `raw · 2^-frac`.
    pub fn constant(raw: i128, frac: i32) -> Sized {
        let mag = if raw < 0 { !raw } else { raw };
        Sized {
            width: 129 - mag.leading_zeros(),
            frac,
        }
    }
    pub fn times(self, b: Sized) -> Sized {
        Sized {
            width: self.width + b.width,
            frac: self.frac + b.frac,
        }
    }
    /// The aligned operand widths of a sum: (width of self, width of b) at the finer point.
    pub fn aligned(self, b: Sized) -> (u32, u32, i32) {
        let f = self.frac.max(b.frac);
        (
            self.width + (f - self.frac) as u32,
            b.width + (f - b.frac) as u32,
            f,
        )
    }
    /// A sum or a difference.
    pub fn plus(self, b: Sized) -> Sized {
        let (wa, wb, f) = self.aligned(b);
        Sized {
            width: wa.max(wb) + 1,
            frac: f,
        }
    }
    /// Times 2^k: no hardware, the binary point moves.
    pub fn scale_pow2(self, k: i32) -> Sized {
        Sized {
            width: self.width,
            frac: self.frac - k,
        }
    }
}

/// One exact intermediate of the datapath, in the order of operations of `crate::datapath`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Intermediate {
    /// Stable identifier (the RTL names its wire after it).
    pub key: String,
    /// The setup step or iteration stage that forms it.
    pub stage: &'static str,
    /// What it computes.
    pub expr: String,
    pub size: Sized,
}

/// The widest intermediate the RTL emitter builds (the model's own exact arithmetic is 128-bit).
pub const RTL_MAX_WIDTH: u32 = 128;

/// Every exact intermediate of the design point, its signed width and binary point. The RTL
/// emitter sizes its wires by the same rules ([`Sized`]); `spanshade config --widths` prints
/// this table.
pub fn intermediates(cfg: &DatapathConfig) -> Vec<Intermediate> {
    if cfg.method != Method::Quadratic {
        return super::method_widths::intermediates(cfg);
    }
    let f = &cfg.formats;
    let mut v = Vec::new();
    let mut put = |key: &str, stage: &'static str, expr: &str, size: Sized| {
        v.push(Intermediate {
            key: key.to_string(),
            stage,
            expr: expr.to_string(),
            size,
        });
        size
    };
    let (inp, r, h, coef, s, g, p, dt) = (
        Sized::of(f[RegId::In]),
        Sized::of(f[RegId::R]),
        Sized::of(f[RegId::H]),
        Sized::of(f[RegId::Coef]),
        Sized::of(f[RegId::S]),
        Sized::of(f[RegId::G]),
        Sized::of(f[RegId::P]),
        Sized::of(f[RegId::Dt]),
    );
    let prod = put("rp", "prep", "Nl.c·Np.c (each component)", inp.times(inp));
    let two = put("rs2", "prep", "Nl.x·Np.x + Nl.y·Np.y", prod.plus(prod));
    put(
        "rs3",
        "prep",
        "r exact: the whole dot product",
        two.plus(prod),
    );
    put("se", "prep", "Nl + Np (S exact)", inp.plus(inp));
    if let Some(c) = cfg.h.coefficients() {
        let n = c.len() - 1;
        for j in 0..n {
            let acc = if j == 0 { coef } else { h };
            let what = if j == 0 { "c_n·r" } else { "h·r" };
            let m = put(
                &format!("hm{j}"),
                "h",
                &format!("h step {}: {what}", j + 1),
                acc.times(r),
            );
            put(
                &format!("hs{j}"),
                "h",
                &format!("h step {}: {what} + c_{} (h exact)", j + 1, n - 1 - j),
                m.plus(coef),
            );
        }
    }
    let k = put(
        "k2",
        "G",
        "2 - 4h",
        Sized::constant(2, 0).plus(h.scale_pow2(2)),
    );
    put("ge", "G", "(2 - 4h)·S (G exact)", k.times(s));
    let diff = put("pd", "PQ", "Np - Nl", inp.plus(inp));
    put("pe", "PQ", "(Np - Nl) - G (P exact)", diff.plus(g));
    let gdt = put("gdt", "W0D", "G·dt", g.times(dt));
    let a = put("w0a", "W0D", "G·dt + P", gdt.plus(p));
    put("w0e", "W0D", "(G·dt + P)·dt (W0 exact)", a.times(dt));
    put(
        "de",
        "W0D",
        "2·(G·dt)·dt (D exact)",
        gdt.times(dt).scale_pow2(1),
    );
    match cfg.iter {
        IterMethod::Fdiff => {
            put(
                "nw",
                "pixel",
                "N + W",
                Sized::of(f[RegId::N]).plus(Sized::of(f[RegId::W])),
            );
            put(
                "wd",
                "pixel",
                "W + D",
                Sized::of(f[RegId::W]).plus(Sized::of(f[RegId::D])),
            );
        }
        IterMethod::Horner => {
            let i = Sized {
                width: cfg.counter_bits() + 1,
                frac: 0,
            };
            let t = Sized::of(f[RegId::T]);
            put("te", "pixel", "i·dt (t exact)", i.times(dt));
            let gt = put("gt", "pixel", "G·t", g.times(t));
            put("ae", "pixel", "G·t + P (A exact)", gt.plus(p));
            let at = put("at", "pixel", "A·t", Sized::of(f[RegId::A]).times(t));
            put(
                "ne",
                "pixel",
                "A·t + Q (N exact)",
                at.plus(Sized::of(f[RegId::Q])),
            );
        }
    }
    v
}
