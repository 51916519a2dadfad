//! Static check that every exact intermediate of the datapath fits the model's `i128`.
//!
//! It follows the order of operations documented in `crate::datapath` with magnitudes only:
//! a product needs the sum of its operands' magnitude bits, a sum one bit more than its larger
//! aligned operand.

use super::{ConfigError, DatapathConfig, IterMethod, Method, RegId};
use crate::fixed_point::Format;
use crate::units::{Rsqrt, RsqrtRows};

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
    if let Some(u) = cfg.h.rsqrt() {
        fits("x = 2 + 2r", add(Bits { mag: 2, frac: 0 }, r))?;
        let mut l = List(Vec::new());
        rsqrt_unit(&mut l, u, RsqrtRows::SETUP, f, "h");
        for i in l.0 {
            if i.size.width > 128 {
                return Err(ConfigError::TooWide {
                    op: RSQRT_OPS[RSQRT_KEYS.iter().position(|k| *k == i.key).unwrap()],
                    bits: i.size.width,
                });
            }
        }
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

/// The hardware that forms an intermediate (for the cost model: `crate::config::intermediates`
/// lists every operator the RTL builds, with its operand widths).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// A product of an `a`-bit and a `b`-bit signed word: an array of `a·b` partial-product
    /// bits.
    Mul { a: u32, b: u32 },
    /// A sum or a difference: an adder as wide as its wider aligned operand.
    Add { width: u32 },
    /// A variable shift of a `width`-bit word by up to `2^stages - 1` places: a barrel shifter
    /// of `stages` rows of `width` 2:1 muxes (the rsqrt unit's normaliser and output shift).
    Shift { width: u32, stages: u32 },
}

/// One exact intermediate of the datapath, in the order of operations of `crate::datapath`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Intermediate {
    /// Stable identifier (the RTL names its wire after it; `_x`, `_y`, `_z` when 3 copies).
    pub key: String,
    /// The setup step or iteration stage that forms it.
    pub stage: &'static str,
    /// What it computes.
    pub expr: String,
    pub size: Sized,
    /// The operator that forms it.
    pub op: Op,
    /// How many of it the RTL builds: 3 for a vector's components, else 1.
    pub copies: u32,
}

impl Intermediate {
    /// Whether the setup stage (per span) or the iteration stage (per pixel) forms it.
    pub fn per_pixel(&self) -> bool {
        self.stage == PIXEL
    }
}

/// The stage name of the per-pixel intermediates.
pub const PIXEL: &str = "pixel";

/// The widest intermediate the RTL emitter builds (the model's own exact arithmetic is 128-bit).
pub const RTL_MAX_WIDTH: u32 = 128;

/// The list `intermediates` builds.
pub(super) struct List(pub(super) Vec<Intermediate>);

impl List {
    /// r's exact value, the dot product Nl·Np, formed in the prep step by three multipliers and
    /// two adders: the quadratic's and the recurrence's setup both start with it.
    pub(super) fn r_dot_product(&mut self, inp: Sized) -> Sized {
        let prod = self.mul("rp", "prep", "Nl.c·Np.c (each component)", inp, inp, 3);
        let two = self.add("rs2", "prep", "Nl.x·Np.x + Nl.y·Np.y", prod, prod, 1);
        self.add(
            "rs3",
            "prep",
            "r exact: the whole dot product",
            two,
            prod,
            1,
        )
    }

    pub(super) fn put(
        &mut self,
        key: &str,
        stage: &'static str,
        expr: &str,
        size: Sized,
        op: Op,
        copies: u32,
    ) -> Sized {
        self.0.push(Intermediate {
            key: key.to_string(),
            stage,
            expr: expr.to_string(),
            size,
            op,
            copies,
        });
        size
    }
    pub(super) fn mul(
        &mut self,
        key: &str,
        stage: &'static str,
        expr: &str,
        a: Sized,
        b: Sized,
        copies: u32,
    ) -> Sized {
        let op = Op::Mul {
            a: a.width,
            b: b.width,
        };
        self.put(key, stage, expr, a.times(b), op, copies)
    }
    pub(super) fn add(
        &mut self,
        key: &str,
        stage: &'static str,
        expr: &str,
        a: Sized,
        b: Sized,
        copies: u32,
    ) -> Sized {
        let (wa, wb, _) = a.aligned(b);
        self.put(
            key,
            stage,
            expr,
            a.plus(b),
            Op::Add { width: wa.max(wb) },
            copies,
        )
    }
}

/// The rsqrt unit's intermediates (keys and what they compute, in order of operations): the
/// setup unit's keys are these; the per-pixel unit's start `nyq` for `rsq`, and its Newton
/// stages' (the last four) end in the stage's number, 1 ..= I.
const RSQRT_KEYS: [&str; 6] = ["rsqm", "rsqo", "rsqyy", "rsqxy2", "rsqt", "rsqty"];
pub(super) const RSQRT_OPS: [&str; 6] = [
    "rsqrt: m = x·4^-j (x normalised)",
    "rsqrt: y·2^-j (the output)",
    "rsqrt: y·y",
    "rsqrt: m·y2",
    "rsqrt: 3 - xy2",
    "rsqrt: (3 - xy2)·y",
];
pub(super) const PIXEL_RSQRT_OPS: [&str; 6] = [
    "pixel rsqrt: m = x·4^-j (ny_x normalised)",
    "pixel rsqrt: y·2^-j (the output)",
    "pixel rsqrt stage: y·y",
    "pixel rsqrt stage: m·y2",
    "pixel rsqrt stage: 3 - xy2",
    "pixel rsqrt stage: (3 - xy2)·y",
];

/// Bits that count 0 ..= n.
fn bits_for(n: u32) -> u32 {
    (32 - n.leading_zeros()).max(1)
}

/// The rsqrt unit's datapath (`crate::units::rsqrt`) writing `rows`, formed in `stage`: the
/// normaliser (a shift of x by 0 ..= W places), the output shift of y by j (about W/2
/// values), and the Newton steps' operators: in setup ONE step's, which every step reuses
/// (each reads y from `rs_y`); per pixel ([`PIXEL`]) I stages', unrolled (one pixel per clock).
pub(super) fn rsqrt_unit(
    l: &mut List,
    u: Rsqrt,
    rows: RsqrtRows,
    f: &super::Formats,
    stage: &'static str,
) {
    let per_pixel = stage == PIXEL;
    let (prefix, ops) = if per_pixel {
        ("nyq", &PIXEL_RSQRT_OPS)
    } else {
        ("rsq", &RSQRT_OPS)
    };
    let key = |k: usize, step: Option<u32>| match step {
        Some(n) => format!("{prefix}{}{n}", &RSQRT_KEYS[k][3..]),
        None => format!("{prefix}{}", &RSQRT_KEYS[k][3..]),
    };
    let fx = f[rows.x];
    let w = fx.width();
    let m = Sized {
        width: w + 2,
        frac: w as i32 - 1,
    };
    let shift = Op::Shift {
        width: w + 1,
        stages: bits_for(w),
    };
    l.put(&key(0, None), stage, ops[0], m, shift, 1);
    // j = floor((p - F)/2) for p in 0 ..= W - 1
    let (j_lo, j_hi) = (
        (-fx.frac()).div_euclid(2),
        (w as i32 - 1 - fx.frac()).div_euclid(2),
    );
    let y = Sized::of(f[rows.y]);
    let out = Sized {
        width: y.width,
        frac: y.frac + j_hi,
    };
    let oshift = Op::Shift {
        width: y.width,
        stages: bits_for((j_hi - j_lo) as u32),
    };
    l.put(&key(1, None), stage, ops[1], out, oshift, 1);
    let datapaths = if per_pixel { u.iters } else { u.iters.min(1) };
    for n in 1..=datapaths {
        let step = per_pixel.then_some(n);
        l.mul(&key(2, step), stage, ops[2], y, y, 1);
        l.mul(&key(3, step), stage, ops[3], m, Sized::of(f[rows.y2]), 1);
        let t = l.add(
            &key(4, step),
            stage,
            ops[4],
            Sized::constant(3, 0),
            Sized::of(f[rows.xy2]),
            1,
        );
        l.mul(&key(5, step), stage, ops[5], t, y, 1);
    }
}

/// Every exact intermediate of the design point, its signed width and binary point, and the
/// operator that forms it. The RTL emitter sizes its wires by the same rules ([`Sized`]);
/// `spanshade config --widths` prints this table; the bits cost model counts its operators.
pub fn intermediates(cfg: &DatapathConfig) -> Vec<Intermediate> {
    if cfg.method != Method::Quadratic {
        return super::method_widths::intermediates(cfg);
    }
    let f = &cfg.formats;
    let mut l = List(Vec::new());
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
    l.r_dot_product(inp);
    l.add("se", "prep", "Nl + Np (S exact)", inp, inp, 3);
    if let Some(c) = cfg.h.coefficients() {
        let n = c.len() - 1;
        for j in 0..n {
            let acc = if j == 0 { coef } else { h };
            let what = if j == 0 { "c_n·r" } else { "h·r" };
            let m = l.mul(
                &format!("hm{j}"),
                "h",
                &format!("h step {}: {what}", j + 1),
                acc,
                r,
                1,
            );
            l.add(
                &format!("hs{j}"),
                "h",
                &format!("h step {}: {what} + c_{} (h exact)", j + 1, n - 1 - j),
                m,
                coef,
                1,
            );
        }
    }
    if let Some(u) = cfg.h.rsqrt() {
        let x = l.add(
            "rsqx",
            "h",
            "2 + 2r (the rsqrt unit's x exact)",
            Sized::constant(2, 0),
            r.scale_pow2(1),
            1,
        );
        let _ = x;
        rsqrt_unit(&mut l, u, RsqrtRows::SETUP, f, "h");
    }
    let k = l.add(
        "k2",
        "G",
        "2 - 4h",
        Sized::constant(2, 0),
        h.scale_pow2(2),
        1,
    );
    l.mul("ge", "G", "(2 - 4h)·S (G exact)", k, s, 3);
    let diff = l.add("pd", "PQ", "Np - Nl", inp, inp, 3);
    l.add("pe", "PQ", "(Np - Nl) - G (P exact)", diff, g, 3);
    let gdt = l.mul("gdt", "W0D", "G·dt", g, dt, 3);
    let a = l.add("w0a", "W0D", "G·dt + P", gdt, p, 3);
    l.mul("w0e", "W0D", "(G·dt + P)·dt (W0 exact)", a, dt, 3);
    let de = gdt.times(dt).scale_pow2(1);
    l.put(
        "de",
        "W0D",
        "2·(G·dt)·dt (D exact)",
        de,
        Op::Mul {
            a: gdt.width,
            b: dt.width,
        },
        3,
    );
    match cfg.iter {
        IterMethod::Fdiff => {
            let (n, w, d) = (
                Sized::of(f[RegId::N]),
                Sized::of(f[RegId::W]),
                Sized::of(f[RegId::D]),
            );
            l.add("nw", PIXEL, "N + W", n, w, 3);
            l.add("wd", PIXEL, "W + D", w, d, 3);
        }
        IterMethod::Horner => {
            let i = Sized {
                width: cfg.counter_bits() + 1,
                frac: 0,
            };
            let t = Sized::of(f[RegId::T]);
            l.mul("te", PIXEL, "i·dt (t exact)", i, dt, 1);
            let gt = l.mul("gt", PIXEL, "G·t", g, t, 3);
            l.add("ae", PIXEL, "G·t + P (A exact)", gt, p, 3);
            let at = l.mul("at", PIXEL, "A·t", Sized::of(f[RegId::A]), t, 3);
            l.add(
                "ne",
                PIXEL,
                "A·t + Q (N exact)",
                at,
                Sized::of(f[RegId::Q]),
                3,
            );
        }
    }
    l.0
}

/// A read-only memory of the datapath: `entries` words of `width` bits.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rom {
    pub name: &'static str,
    /// What it holds.
    pub what: &'static str,
    pub entries: u64,
    pub width: u32,
}

impl Rom {
    pub fn bits(&self) -> u64 {
        self.entries * self.width as u64
    }
}

/// Every ROM the RTL builds for the design point: a unit that adds a table (a seed ROM)
/// adds it here, and the bits cost model counts it.
pub fn roms(cfg: &DatapathConfig) -> Vec<Rom> {
    let mut v = vec![Rom {
        name: "dt",
        what: "{overflow, dt = 1/(len - 1)} for len 2 ..= max_len",
        entries: cfg.max_len.saturating_sub(1) as u64,
        width: cfg.formats[RegId::Dt].width() + 1,
    }];
    if cfg.method == Method::Recurrence {
        v.push(Rom {
            name: "atan",
            what: "the CORDIC's atan(2^-i), i = 0 .. n-1, and π/2",
            entries: crate::datapath::cordic_iters(cfg) as u64 + 1,
            width: cfg.formats[RegId::Cz].width(),
        });
    }
    if let (Method::Quadratic, Some(c)) = (cfg.method, cfg.h.coefficients()) {
        v.push(Rom {
            name: "coef",
            what: "the coefficients of h",
            entries: c.len() as u64,
            width: cfg.formats[RegId::Coef].width(),
        });
    }
    if let Some(u) = cfg.setup_rsqrt() {
        v.push(Rom {
            name: "rsqrt_seed",
            what: "{overflow, y0 = 2/(sqrt(a) + sqrt(b))} for the rsqrt unit's indices 2^(S-2) ..= 2^S - 1",
            entries: u.rom_words() as u64,
            width: cfg.formats[RegId::RsY0].width() + 1,
        });
    }
    if let Some(u) = cfg.pixel_rsqrt() {
        v.push(Rom {
            name: "ny_seed",
            what: "{overflow, y0 = 2/(sqrt(a) + sqrt(b))} for the per-pixel rsqrt unit's indices 2^(S-2) ..= 2^S - 1",
            entries: u.rom_words() as u64,
            width: cfg.formats[RegId::NyY0].width() + 1,
        });
    }
    v
}
