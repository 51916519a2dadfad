//! The reciprocal square root unit: y ≈ 1/sqrt(x) by a seed ROM and Newton–Raphson steps.
//!
//! This is the hardware that the `exact` h method idealises. One implementation, instantiated
//! by role, each instance writing its own rows of the register table ([`RsqrtRows`]):
//! * **setup** ([`RsqrtRows::SETUP`], rows `rs_x`, `rs_y0`, `rs_y2`, `rs_xy2`, `rs_y`): an
//!   iterative unit, one Newton step per setup clock, reusing the same registers on every step
//!   (after the unit is done they hold the **last** step's values). It computes
//!   `h = 1/sqrt(2(1 + r))` for `--h rsqrt:S,I` and the recurrence's `1/sinψ = 1/sqrt(1 − r²)`
//!   (`--method recurrence --rsqrt S,I`).
//! * **per pixel** ([`RsqrtRows::PIXEL`], rows `ny_x`, `ny_y0`, `ny_y2`, `ny_xy2`, `ny_y`):
//!   nlerp's normalisation of `|L|²` (`--method nlerp --rsqrt S,I`), one pixel per clock:
//!   combinational, its I Newton steps unrolled into I stages of the same datapath (each with
//!   its own multipliers, all rounding into the same rows' formats), called once per pixel by
//!   [`RsqrtUnit::eval`]. Its rows are rounding points (wires), traced with the current pixel's
//!   values (the last stage's).
//!
//! # Parameters
//! `S` = `seed_bits` (2 ..= 12: the seed ROM is addressed by S bits) and `I` = `iters`
//! (0 ..= 4 Newton steps).
//!
//! # Algorithm (what an RTL implementation builds)
//! `q_X(e)` is the exact value `e` rounded into register X's format by the design's rounding
//! mode, then its overflow mode applied, an overflow counted against X (as everywhere in
//! [`crate::datapath`]).
//!
//! The steps below name the setup rows; the per-pixel instance is the same with `ny_` for `rs_`.
//!
//! 1. **Input**: `x = q_rs_x(x_in)`: the caller's exact value (for h: `2 + 2r`, exact from r by
//!    a shift and an add; for the recurrence: `sin2`; for nlerp: `|L|²`) rounded into `rs_x`. Let `X` be its raw word, `W` its width and `F` its
//!    fraction bits, so `x = X·2^-F`.
//! 2. **Domain**: the unit computes 1/sqrt(x) for `x > 0`, that is for every positive word of
//!    `rs_x` (from `2^-F` to the format's largest value). If `X <= 0` the result is +∞: the unit
//!    counts one `rs_x` overflow (once, even if the quantization in step 1 already overflowed),
//!    clears y0, y², x·y² and y to 0, and its output is +∞, which the destination register
//!    saturates to its largest value (under either overflow mode), counting an overflow there too.
//! 3. **Normalise** (no rounding; a leading-zero count and a left shift): let `p` be the bit
//!    position of X's leading one and `j = floor((p - F)/2)` (floor division), so that
//!    `m = x·4^-j` lies in `[1, 4)`. `m` is the word `M = X << (W - 1 - F - 2j)` (a shift of 0 to
//!    W bits) read as `u(W+1)f(W-1)`: W + 1 bits, 2 integer bits. Then `1/sqrt(x) = 2^-j/sqrt(m)`
//!    with `1/sqrt(m)` in `(1/2, 1]`.
//! 4. **Seed**: `index = floor(m·2^(S-2))` = the top S bits of M (`M >> (W + 1 - S)`, or M shifted
//!    left when `W + 1 < S`), in `[2^(S-2), 2^S)` since `m >= 1`: the ROM holds `3·2^(S-2)`
//!    words, for indices `2^(S-2) ..= 2^S - 1` (the two top address bits are never 00). Entry
//!    `i` covers `m` in `[a, b) = [i, i + 1)·2^(2-S)` and holds `y0 = 2/(sqrt(a) + sqrt(b))`,
//!    the constant of least maximum relative error on its interval, computed in IEEE-754 double
//!    precision (correctly rounded sqrt, add and divide) when the design is built and rounded into
//!    `rs_y0` by the design's rounding mode (overflow mode as everywhere). An entry that overflowed
//!    counts an `rs_y0` overflow whenever it is read. `rs_y0 = ROM[index]`, and on the same
//!    clock `rs_y = q_rs_y(rs_y0)` (no loss when `rs_y` has at least `rs_y0`'s fraction and
//!    integer bits, as under `--frac`).
//! 5. **Newton–Raphson**, `I` steps, each y ← y(3 − m·y²)/2 with y = `rs_y`:
//!    `rs_y2 = q_rs_y2(y·y)`; `rs_xy2 = q_rs_xy2(m·rs_y2)` (m exact, as in step 3);
//!    `rs_y = q_rs_y((3 − rs_xy2)·y / 2)` (3 − rs_xy2 is exact, /2 only moves the binary point).
//!    Every step uses the same three multipliers (one Newton datapath, iterated).
//! 6. **Output**: `rs_y·2^-j`, exact (the binary point moves by j; a shift in hardware), which
//!    the caller rounds into its own register: `h = q_h(rs_y·2^-j)`.
//!
//! Every product and sum above is exact (sized by [`crate::config::Sized`]'s rules and listed,
//! with the normaliser's and the output's shifters, by [`crate::config::intermediates`] and
//! `spanshade config --widths`); precision is lost only in the `q_` roundings.
//!
//! # Timing
//! In the setup stage: one clock for steps 1–4 (and 6 when I = 0), one clock per Newton step
//! (the last also writes the caller's register): `1 + I` clocks (of h, in place of a
//! polynomial's Horner steps; of isin in the recurrence). Per pixel: no clock of its own (the
//! pixel's N is formed from its L on the same clock).
//!
//! # Accuracy
//! The seed's relative error is at most `(sqrt(b) − sqrt(a))/(sqrt(b) + sqrt(a))` ≈
//! `(b − a)/4a` = `2^-S` on the first interval (less on the others), and a Newton step turns
//! a relative error ε into `1.5·ε² + 0.5·ε³` (plus the steps' roundings): with `S = 6` one
//! step reaches about 2^-11, two steps about 2^-21 (or the registers' own precision).
//!
//! ```
//! use rtl_model::config::{Formats, RegId};
//! use rtl_model::datapath::SpanOverflow;
//! use rtl_model::fixed_point::{Exact, OverflowMode, Rounding};
//! use rtl_model::units::{Rsqrt, RsqrtRegs, RsqrtUnit};
//! let formats = Formats::from_frac(20, None, None, 256).unwrap();
//! let unit = RsqrtUnit::new(Rsqrt { seed_bits: 6, iters: 2 }, &formats, Rounding::Nearest, OverflowMode::Sat);
//! let mut regs = RsqrtRegs::default();
//! let mut ovf = SpanOverflow::default();
//! // x = 3 (raw 3·2^0): 1/sqrt(3) = 0.57735...
//! let y = unit.eval(Exact::new(3, 0), &mut regs, &mut ovf, 1).unwrap();
//! assert!((y.to_f64() - 3f64.sqrt().recip()).abs() < 4e-6);
//! assert_eq!(ovf.total(), 0);
//! // x = 0 is outside the domain: counted against rs_x, the output is +inf (None)
//! assert!(unit.eval(Exact::new(0, 0), &mut regs, &mut ovf, 1).is_none());
//! assert_eq!(ovf.count(RegId::RsX), 1);
//! ```

use crate::config::{Formats, RegId};
use crate::datapath::SpanOverflow;
use crate::fixed_point::{quantize_raw, Exact, Format, Fx, OverflowMode, Rounding};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::ops::RangeInclusive;
use std::str::FromStr;

/// Seed ROM address bits a unit may have.
pub const SEED_BITS_RANGE: RangeInclusive<u32> = 2..=12;
/// Newton–Raphson steps a unit may take.
pub const ITERS_RANGE: RangeInclusive<u32> = 0..=4;

/// The unit's parameters: a seed ROM addressed by `seed_bits` bits, then `iters` Newton steps.
/// Text form `S,I` (as in `--rsqrt 6,1` and TOML `rsqrt = "6,1"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Rsqrt {
    pub seed_bits: u32,
    pub iters: u32,
}

impl fmt::Display for Rsqrt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{},{}", self.seed_bits, self.iters)
    }
}

/// A text that is no `S,I` within the unit's ranges.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "`{0}`: the rsqrt unit takes S,I: seed bits S from {s0} to {s1}, Newton steps I from {i0} \
     to {i1} (e.g. 6,1)",
    s0 = SEED_BITS_RANGE.start(), s1 = SEED_BITS_RANGE.end(),
    i0 = ITERS_RANGE.start(), i1 = ITERS_RANGE.end()
)]
pub struct BadRsqrt(pub String);

impl FromStr for Rsqrt {
    type Err = BadRsqrt;
    fn from_str(s: &str) -> Result<Rsqrt, BadRsqrt> {
        let bad = || BadRsqrt(s.to_string());
        let (a, b) = s.split_once(',').ok_or_else(bad)?;
        let seed_bits: u32 = a.trim().parse().map_err(|_| bad())?;
        let iters: u32 = b.trim().parse().map_err(|_| bad())?;
        if !SEED_BITS_RANGE.contains(&seed_bits) || !ITERS_RANGE.contains(&iters) {
            return Err(bad());
        }
        Ok(Rsqrt { seed_bits, iters })
    }
}

impl TryFrom<String> for Rsqrt {
    type Error = BadRsqrt;
    fn try_from(s: String) -> Result<Rsqrt, BadRsqrt> {
        s.parse()
    }
}

impl From<Rsqrt> for String {
    fn from(r: Rsqrt) -> String {
        r.to_string()
    }
}

impl Rsqrt {
    /// The first ROM index the unit addresses, `2^(S-2)` (m >= 1).
    pub fn first_index(self) -> u32 {
        1 << (self.seed_bits - 2)
    }

    /// Words in the seed ROM: `3·2^(S-2)` (indices `2^(S-2) ..= 2^S - 1`).
    pub fn rom_words(self) -> u32 {
        3 << (self.seed_bits - 2)
    }

    /// The ideal (unrounded) ROM entry of `index`: `2/(sqrt(a) + sqrt(b))` on its interval
    /// `[a, b)` of m, in f64.
    pub fn seed_ideal(self, index: u32) -> f64 {
        let scale = crate::fixed_point::pow2(2 - self.seed_bits as i32);
        let a = index as f64 * scale;
        let b = (index + 1) as f64 * scale;
        2.0 / (a.sqrt() + b.sqrt())
    }

    /// The float algorithm: the same normalisation, ideal seed and Newton steps in f64, with no
    /// register rounding (the method's error floor). `+∞` for `x <= 0`.
    pub fn eval_f64(self, x: f64) -> f64 {
        if x.is_nan() || x <= 0.0 {
            return f64::INFINITY;
        }
        if x.is_infinite() {
            return 0.0;
        }
        // x = mant·2^e with mant in [1, 2), from the bits (x·2^64 lifts a subnormal)
        let e = match ((x.to_bits() >> 52) & 0x7ff) as i32 {
            0 => (((x * 64f64.exp2()).to_bits() >> 52) & 0x7ff) as i32 - 1023 - 64,
            b => b - 1023,
        };
        let j = e.div_euclid(2);
        let m = x * (-2.0 * j as f64).exp2();
        let index = (m * (self.seed_bits as f64 - 2.0).exp2()).floor() as u32;
        let index = index.clamp(self.first_index(), (1 << self.seed_bits) - 1);
        let mut y = self.seed_ideal(index);
        for _ in 0..self.iters {
            y = y * (3.0 - m * y * y) / 2.0;
        }
        y * (-(j as f64)).exp2()
    }
}

/// The unit's registers (one set, reused by every Newton step: they hold the last step's
/// values). Raw words in the formats of `rs_x`, `rs_y0`, `rs_y2`, `rs_xy2`, `rs_y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct RsqrtRegs {
    pub x: i128,
    pub y0: i128,
    pub y2: i128,
    pub xy2: i128,
    pub y: i128,
}

/// x normalised (step 3 of the algorithm).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Normalised {
    /// m = x·4^-j in [1, 4), exact, as the word `u(W+1)f(W-1)`.
    pub m: Exact,
    pub j: i32,
    /// The seed ROM address, `floor(m·2^(S-2))`.
    pub index: u32,
}

/// Which rows of the register table an instance of the unit writes (its formats, and where its
/// overflows are counted): one implementation, instantiated by role.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RsqrtRows {
    pub x: RegId,
    pub y0: RegId,
    pub y2: RegId,
    pub xy2: RegId,
    pub y: RegId,
}

impl RsqrtRows {
    /// The setup stage's iterative unit (`rs_*`): h of `--h rsqrt:S,I`, the recurrence's 1/sinψ.
    pub const SETUP: RsqrtRows = RsqrtRows {
        x: RegId::RsX,
        y0: RegId::RsY0,
        y2: RegId::RsY2,
        xy2: RegId::RsXy2,
        y: RegId::RsY,
    };
    /// nlerp's per-pixel unit (`ny_*`): combinational, its Newton steps unrolled.
    pub const PIXEL: RsqrtRows = RsqrtRows {
        x: RegId::NyX,
        y0: RegId::NyY0,
        y2: RegId::NyY2,
        xy2: RegId::NyXy2,
        y: RegId::NyY,
    };
}

/// A unit built for a design point: its parameters, its rows, their formats and modes, and its
/// seed ROM (rounded into the `y0` row).
#[derive(Clone, Debug, PartialEq)]
pub struct RsqrtUnit {
    spec: Rsqrt,
    rows: RsqrtRows,
    x: Format,
    y0: Format,
    y2: Format,
    xy2: Format,
    y: Format,
    rounding: Rounding,
    overflow: OverflowMode,
    /// Raw entries in `rs_y0` and whether each overflowed, for indices `first_index()..`.
    rom: Vec<(i128, bool)>,
}

impl RsqrtUnit {
    /// The setup stage's unit (rows `rs_*`) of a design point. `spec.seed_bits` must be in
    /// [`SEED_BITS_RANGE`] and `spec.iters` in [`ITERS_RANGE`] (the parsers enforce both).
    pub fn new(
        spec: Rsqrt,
        formats: &Formats,
        rounding: Rounding,
        overflow: OverflowMode,
    ) -> RsqrtUnit {
        RsqrtUnit::with_rows(spec, RsqrtRows::SETUP, formats, rounding, overflow)
    }

    /// The unit writing `rows` (e.g. [`RsqrtRows::PIXEL`] for nlerp's per-pixel instance).
    pub fn with_rows(
        spec: Rsqrt,
        rows: RsqrtRows,
        formats: &Formats,
        rounding: Rounding,
        overflow: OverflowMode,
    ) -> RsqrtUnit {
        assert!(SEED_BITS_RANGE.contains(&spec.seed_bits) && ITERS_RANGE.contains(&spec.iters));
        let y0 = formats[rows.y0];
        let rom = (spec.first_index()..1 << spec.seed_bits)
            .map(|i| {
                let (v, o) = Fx::from_f64_rounded(spec.seed_ideal(i), y0, rounding, overflow)
                    .expect("a seed is finite");
                (v.raw(), o)
            })
            .collect();
        RsqrtUnit {
            spec,
            rows,
            x: formats[rows.x],
            y0,
            y2: formats[rows.y2],
            xy2: formats[rows.xy2],
            y: formats[rows.y],
            rounding,
            overflow,
            rom,
        }
    }

    pub fn spec(&self) -> Rsqrt {
        self.spec
    }

    /// The rows it writes.
    pub fn rows(&self) -> RsqrtRows {
        self.rows
    }

    /// The seed ROM: raw words in `rs_y0` for indices `first_index() ..= 2^S - 1`, and whether
    /// each overflowed when it was rounded.
    pub fn rom(&self) -> &[(i128, bool)] {
        &self.rom
    }

    #[inline]
    fn q(&self, reg: RegId, fmt: Format, e: Exact, ovf: &mut SpanOverflow, cycle: u32) -> i128 {
        let (raw, o) = quantize_raw(e.mant(), e.frac(), fmt, self.rounding, self.overflow);
        ovf.note(reg, cycle, o);
        raw
    }

    /// Step 3: `x` (a raw word of `rs_x`) normalised, or `None` outside the domain (`x <= 0`).
    pub fn normalise(&self, x: i128) -> Option<Normalised> {
        if x <= 0 {
            return None;
        }
        let w = self.x.width() as i32;
        let f = self.x.frac();
        let p = 127 - x.leading_zeros() as i32;
        let j = (p - f).div_euclid(2);
        let shift = w - 1 - f - 2 * j;
        debug_assert!((0..=w).contains(&shift));
        let m = x << shift;
        let s = self.spec.seed_bits as i32;
        let down = w + 1 - s;
        let index = if down >= 0 { m >> down } else { m << -down } as u32;
        Some(Normalised {
            m: Exact::new(m, w - 1),
            j,
            index,
        })
    }

    /// The first clock: x into `rs_x`, normalised, the seed read into `rs_y0` and copied into
    /// `rs_y` (where every Newton step reads y).
    pub fn seed(&self, x: Exact, r: &mut RsqrtRegs, ovf: &mut SpanOverflow, cycle: u32) {
        let (raw, o) = quantize_raw(x.mant(), x.frac(), self.x, self.rounding, self.overflow);
        r.x = raw;
        ovf.note(self.rows.x, cycle, o || raw <= 0);
        let Some(n) = self.normalise(raw) else {
            *r = RsqrtRegs {
                x: raw,
                ..RsqrtRegs::default()
            };
            return;
        };
        let (y0, rom_o) = self.rom[(n.index - self.spec.first_index()) as usize];
        ovf.note(self.rows.y0, cycle, rom_o);
        r.y0 = y0;
        r.y = self.q(
            self.rows.y,
            self.y,
            Exact::new(y0, self.y0.frac()),
            ovf,
            cycle,
        );
    }

    /// One Newton step: y ← y(3 − m·y²)/2, from and into `rs_y`.
    pub fn newton(&self, r: &mut RsqrtRegs, ovf: &mut SpanOverflow, cycle: u32) {
        let Some(n) = self.normalise(r.x) else {
            return;
        };
        let y = Exact::new(r.y, self.y.frac());
        let yy = y.checked_mul(y).expect(CHECKED);
        r.y2 = self.q(self.rows.y2, self.y2, yy, ovf, cycle);
        let xy2 =
            n.m.checked_mul(Exact::new(r.y2, self.y2.frac()))
                .expect(CHECKED);
        r.xy2 = self.q(self.rows.xy2, self.xy2, xy2, ovf, cycle);
        let t = Exact::new(3, 0)
            .checked_sub(Exact::new(r.xy2, self.xy2.frac()))
            .expect(CHECKED);
        let ny = t.checked_mul(y).expect(CHECKED).scale_pow2(-1);
        r.y = self.q(self.rows.y, self.y, ny, ovf, cycle);
    }

    /// Step 6: the result `rs_y·2^-j`, exact; `None` (+∞) outside the domain.
    pub fn output(&self, r: &RsqrtRegs) -> Option<Exact> {
        let n = self.normalise(r.x)?;
        Some(Exact::new(r.y, self.y.frac() + n.j))
    }

    /// The whole unit in one call (every overflow at `cycle`): for a per-pixel use, where the
    /// I Newton steps are unrolled stages of one clock's logic (each with its own multipliers,
    /// all rounding into the same rows' formats; `r` ends with the last stage's values).
    pub fn eval(
        &self,
        x: Exact,
        r: &mut RsqrtRegs,
        ovf: &mut SpanOverflow,
        cycle: u32,
    ) -> Option<Exact> {
        self.seed(x, r, ovf, cycle);
        for _ in 0..self.spec.iters {
            self.newton(r, ovf, cycle);
        }
        self.output(r)
    }
}

const CHECKED: &str = "rsqrt intermediate exceeds 128 bits despite the design-point width check";

#[cfg(test)]
mod tests {
    use super::*;
    use OverflowMode::*;
    use Rounding::*;

    fn unit(frac: u32, seed_bits: u32, iters: u32) -> RsqrtUnit {
        let f = Formats::from_frac(frac, None, None, 256).unwrap();
        RsqrtUnit::new(Rsqrt { seed_bits, iters }, &f, Nearest, Sat)
    }

    fn eval_raw(u: &RsqrtUnit, x: Exact) -> (Option<Exact>, SpanOverflow) {
        let mut r = RsqrtRegs::default();
        let mut o = SpanOverflow::default();
        (u.eval(x, &mut r, &mut o, 1), o)
    }

    /// Relative error of the unit against f64 over x in [1/8, 4) on a grid of raw words.
    fn max_rel_err(u: &RsqrtUnit, xfrac: i32) -> f64 {
        let mut worst = 0f64;
        for raw in (1i128 << (xfrac - 3))..(4i128 << xfrac) {
            if raw % 7 != 0 {
                continue;
            }
            let x = Exact::new(raw, xfrac);
            let (y, o) = eval_raw(u, x);
            assert_eq!(o.total(), 0, "x raw {raw}");
            let want = 1.0 / x.to_f64().sqrt();
            worst = worst.max((y.unwrap().to_f64() - want).abs() / want);
        }
        worst
    }

    #[test]
    fn wide_formats_match_f64_and_error_shrinks_quadratically_per_step() {
        // 40 fraction bits: the roundings are far below the algorithm's own error
        let errs: Vec<f64> = (0..=3).map(|i| max_rel_err(&unit(40, 4, i), 14)).collect();
        // the seed of S = 4: about 2^-4 on the first interval
        assert!(errs[0] < 0.06 && errs[0] > 0.05, "{errs:?}");
        for k in 1..errs.len() {
            let e = errs[k - 1];
            let bound = 1.5 * e * e + 0.5 * e * e * e + 1e-11;
            assert!(errs[k] <= bound, "step {k}: {errs:?}");
        }
        assert!(errs[3] < 2e-9, "{errs:?}");
        // the f64 algorithm is the unit without rounding
        let u = unit(40, 4, 2);
        for x in [0.2, 0.9, 1.0, 1.7, 2.0, 3.99] {
            let (y, _) = eval_raw(&u, Exact::new((x * 16384f64).round() as i128, 14));
            let xf = (x * 16384f64).round() / 16384.0;
            let fl = u.spec().eval_f64(xf);
            assert!((y.unwrap().to_f64() - fl).abs() < 1e-10, "{x}");
        }
    }

    #[test]
    fn more_seed_bits_give_a_better_seed() {
        let e4 = max_rel_err(&unit(40, 4, 0), 14);
        let e8 = max_rel_err(&unit(40, 8, 0), 14);
        assert!(e8 < e4 / 10.0, "{e4} {e8}");
    }

    #[test]
    fn normalisation_is_exact_and_indexes_the_top_bits() {
        let u = unit(14, 6, 1); // rs_x u17f14
                                // x = 1: p = 14, j = 0, m = 1 -> index 2^(6-2) = 16
        let n = u.normalise(1 << 14).unwrap();
        assert_eq!((n.j, n.index, n.m.to_f64()), (0, 16, 1.0));
        // x = 4 (the largest h input): j = 1, m = 1
        let n = u.normalise(4 << 14).unwrap();
        assert_eq!((n.j, n.index, n.m.to_f64()), (1, 16, 1.0));
        // x = 3.999..: m just below 4, index 63
        let n = u.normalise((4 << 14) - 1).unwrap();
        assert_eq!((n.j, n.index), (0, 63));
        // the smallest word, 2^-14: j = -7, m = 1
        let n = u.normalise(1).unwrap();
        assert_eq!((n.j, n.m.to_f64()), (-7, 1.0));
        // 2^-13: j = -7, m = 2
        let n = u.normalise(2).unwrap();
        assert_eq!((n.j, n.m.to_f64(), n.index), (-7, 2.0, 32));
        assert!(u.normalise(0).is_none() && u.normalise(-5).is_none());
        for raw in 1..(1 << 17) {
            let n = u.normalise(raw).unwrap();
            let m = n.m.to_f64();
            assert!((1.0..4.0).contains(&m), "{raw}");
            assert_eq!(m * 4f64.powi(n.j), raw as f64 / 16384.0);
            assert_eq!(n.index, (m * 16.0).floor() as u32);
        }
    }

    #[test]
    fn the_rom_holds_rounded_minimax_seeds() {
        let u = unit(14, 6, 1);
        assert_eq!(u.rom().len(), 48);
        let f = Format::unsigned(15, 14);
        for (k, &(raw, o)) in u.rom().iter().enumerate() {
            let i = k as u32 + 16;
            let ideal = u.spec().seed_ideal(i);
            assert!(!o);
            assert_eq!(raw, (ideal * 16384.0).round() as i128, "{i}");
            // within its interval [a, b): 1/sqrt(b) < y0 < 1/sqrt(a)
            let (a, b) = (i as f64 / 16.0, (i + 1) as f64 / 16.0);
            assert!(ideal < 1.0 / a.sqrt() && ideal > 1.0 / b.sqrt());
            assert_eq!(f.frac(), 14);
        }
    }

    #[test]
    fn outside_the_domain_and_at_the_range_edges_overflow_is_counted() {
        let u = unit(14, 6, 2);
        // x <= 0: one rs_x overflow, +inf out
        for x in [Exact::new(0, 0), Exact::new(-3, 2)] {
            let (y, o) = eval_raw(&u, x);
            assert!(y.is_none());
            assert_eq!((o.count(RegId::RsX), o.total()), (1, 1));
        }
        // below the LSB of rs_x: rounds to 0, counted once
        let (y, o) = eval_raw(&u, Exact::new(1, 20));
        assert!(y.is_none());
        assert_eq!(o.count(RegId::RsX), 1);
        // above rs_x's range (u17f14 < 8): saturates and is counted, the result is 1/sqrt(8)
        let (y, o) = eval_raw(&u, Exact::new(9, 0));
        assert_eq!(o.count(RegId::RsX), 1);
        assert!((y.unwrap().to_f64() - 8f64.sqrt().recip()).abs() < 1e-3);
        // the smallest positive x: a large result, exact in y·2^-j (no overflow in the unit)
        let (y, o) = eval_raw(&u, Exact::new(1, 14));
        assert_eq!(o.total(), 0);
        assert!((y.unwrap().to_f64() - 128.0).abs() < 0.01);
        // a y2 format too narrow for y² counts rs_y2 overflows on every step
        let mut f = Formats::from_frac(14, None, None, 256).unwrap();
        f.set(RegId::RsY2, Format::unsigned(8, 9)); // [0, 0.5)
        let narrow = RsqrtUnit::new(
            Rsqrt {
                seed_bits: 6,
                iters: 2,
            },
            &f,
            Trunc,
            Wrap,
        );
        let (_, o) = eval_raw(&narrow, Exact::new(1 << 14, 14)); // y ≈ 1: y² ≈ 1
        assert_eq!(o.count(RegId::RsY2), 2);
        assert_eq!(o.first_cycle(RegId::RsY2), Some(1));
        // a seed format that cannot hold the seeds: the ROM entries overflow, counted when read
        let mut f = Formats::from_frac(14, None, None, 256).unwrap();
        f.set(RegId::RsY0, Format::unsigned(6, 7)); // [0, 0.5)
        let bad = RsqrtUnit::new(
            Rsqrt {
                seed_bits: 6,
                iters: 1,
            },
            &f,
            Nearest,
            Sat,
        );
        assert!(bad.rom().iter().all(|e| e.1));
        let (_, o) = eval_raw(&bad, Exact::new(3, 0));
        assert_eq!(o.count(RegId::RsY0), 1);
    }

    #[test]
    fn the_registers_hold_the_last_steps_values_bit_for_bit() {
        // x = 2: m = 2 (u18f16 from u17f14... check by hand with raw arithmetic)
        let u = unit(14, 4, 1); // rs_x u17f14, y0/y/y2 u15f14, xy2 u16f14
        let mut r = RsqrtRegs::default();
        let mut o = SpanOverflow::default();
        let y = u.eval(Exact::new(2, 0), &mut r, &mut o, 3).unwrap();
        assert_eq!(r.x, 2 << 14);
        // index = floor(2·4) = 8; seed = 2/(sqrt(2) + sqrt(2.25)) rounded into f14
        let seed = (2.0 / (2f64.sqrt() + 1.5) * 16384.0).round() as i128;
        assert_eq!(r.y0, seed);
        let y2 = (seed * seed + (1 << 13)) >> 14; // nearest, ties up
        assert_eq!(r.y2, y2);
        let xy2 = 2 * y2; // m = 2 exactly: no rounding
        assert_eq!(r.xy2, xy2);
        let ny = ((3 << 14) - xy2) * seed; // at 28 fraction bits, then /2: 29
        assert_eq!(r.y, (ny + (1 << 14)) >> 15);
        assert_eq!(y, Exact::new(r.y, 14));
        assert_eq!(o.total(), 0);
    }
}
