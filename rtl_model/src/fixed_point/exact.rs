//! The exact intermediate: an `i128` mantissa with its own binary point.

use super::{quantize_raw, Format, Fx, OverflowMode, Rounding};

/// An exact value `mant · 2^-frac`, the result of an operation before it is quantized.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Exact {
    mant: i128,
    frac: i32,
}

/// `m << s` if it fits in an `i128`.
#[inline]
fn checked_shl(m: i128, s: u32) -> Option<i128> {
    if s >= 128 {
        return (m == 0).then_some(0);
    }
    let r = m.wrapping_shl(s);
    (r >> s == m).then_some(r)
}

impl Exact {
    pub const fn new(mant: i128, frac: i32) -> Self {
        Exact { mant, frac }
    }
    pub const fn mant(self) -> i128 {
        self.mant
    }
    pub const fn frac(self) -> i32 {
        self.frac
    }

    /// Both operands at the larger fraction count, if the shift fits.
    #[inline]
    fn aligned(self, rhs: Exact) -> Option<(i128, i128, i32)> {
        let f = self.frac.max(rhs.frac);
        let a = checked_shl(self.mant, (f - self.frac) as u32)?;
        let b = checked_shl(rhs.mant, (f - rhs.frac) as u32)?;
        Some((a, b, f))
    }

    #[inline]
    pub fn checked_add(self, rhs: Exact) -> Option<Exact> {
        let (a, b, f) = self.aligned(rhs)?;
        Some(Exact::new(a.checked_add(b)?, f))
    }
    #[inline]
    pub fn checked_sub(self, rhs: Exact) -> Option<Exact> {
        let (a, b, f) = self.aligned(rhs)?;
        Some(Exact::new(a.checked_sub(b)?, f))
    }
    #[inline]
    pub fn checked_neg(self) -> Option<Exact> {
        Some(Exact::new(self.mant.checked_neg()?, self.frac))
    }
    #[inline]
    pub fn checked_mul(self, rhs: Exact) -> Option<Exact> {
        Some(Exact::new(
            self.mant.checked_mul(rhs.mant)?,
            self.frac.checked_add(rhs.frac)?,
        ))
    }
    /// Multiply by `2^n`, `n` of either sign: a constant shift, where only the binary point
    /// moves and no bit is lost.
    pub fn scale_pow2(self, n: i32) -> Exact {
        Exact::new(self.mant, self.frac - n)
    }

    /// Round into `dst` and apply the overflow mode; the flag says whether it overflowed.
    #[inline]
    pub fn quantize(self, dst: Format, rounding: Rounding, overflow: OverflowMode) -> (Fx, bool) {
        let (raw, o) = quantize_raw(self.mant, self.frac, dst, rounding, overflow);
        (Fx::from_raw_unchecked(raw, dst), o)
    }
    /// Round into `dst`, keeping the low bits on overflow.
    pub fn wrapping(self, dst: Format, rounding: Rounding) -> Fx {
        self.quantize(dst, rounding, OverflowMode::Wrap).0
    }
    /// Round into `dst`, clamping to its range on overflow.
    pub fn saturating(self, dst: Format, rounding: Rounding) -> Fx {
        self.quantize(dst, rounding, OverflowMode::Sat).0
    }
    /// Round into `dst`, or `None` on overflow.
    pub fn checked(self, dst: Format, rounding: Rounding) -> Option<Fx> {
        let (v, o) = self.quantize(dst, rounding, OverflowMode::Sat);
        (!o).then_some(v)
    }

    /// The value as an `f64`, rounded to nearest-even where it has more than 53 significant bits.
    pub fn to_f64(self) -> f64 {
        // Split the scaling so that neither factor leaves the normal range.
        let mut v = self.mant as f64;
        let mut e = -self.frac;
        while e > 1000 {
            v *= super::pow2(1000);
            e -= 1000;
        }
        while e < -1000 {
            v *= super::pow2(-1000);
            e += 1000;
        }
        v * super::pow2(e)
    }
}
