//! A value: a raw integer with its format.

use super::{quantize_raw, Exact, Format, OverflowMode, Rounding};

/// A fixed-point value: `raw · 2^-F` in the format `fmt`. The raw integer is always in range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Fx {
    raw: i128,
    fmt: Format,
}

/// Why an `f64` could not be converted.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum FromF64Error {
    #[error("{0} is not a finite number")]
    NotFinite(f64),
}

impl Fx {
    /// The value with raw integer `raw`, or `None` if `raw` is outside the format.
    pub fn from_raw(raw: i128, fmt: Format) -> Option<Fx> {
        (fmt.min_raw()..=fmt.max_raw())
            .contains(&raw)
            .then_some(Fx { raw, fmt })
    }
    pub(crate) fn from_raw_unchecked(raw: i128, fmt: Format) -> Fx {
        debug_assert!(raw >= fmt.min_raw() && raw <= fmt.max_raw());
        Fx { raw, fmt }
    }

    /// The nearest value of `fmt` to `v` (ties to even), with the overflow mode applied to a value
    /// outside the range; the flag says whether it overflowed.
    ///
    /// ```
    /// use rtl_model::fixed_point::{Format, Fx, OverflowMode};
    /// let f = Format::signed(8, 2);
    /// assert_eq!(Fx::from_f64(0.375, f, OverflowMode::Sat).unwrap().0.raw(), 2); // 1.5 -> 2
    /// assert_eq!(Fx::from_f64(0.625, f, OverflowMode::Sat).unwrap().0.raw(), 2); // 2.5 -> 2
    /// assert_eq!(Fx::from_f64(100.0, f, OverflowMode::Sat).unwrap(), (Fx::from_raw(127, f).unwrap(), true));
    /// assert!(Fx::from_f64(f64::NAN, f, OverflowMode::Sat).is_err());
    /// ```
    pub fn from_f64(
        v: f64,
        fmt: Format,
        overflow: OverflowMode,
    ) -> Result<(Fx, bool), FromF64Error> {
        Self::from_f64_rounded(v, fmt, Rounding::Even, overflow)
    }

    /// As [`Fx::from_f64`], but rounding the (exact) `f64` value by `rounding`.
    pub fn from_f64_rounded(
        v: f64,
        fmt: Format,
        rounding: Rounding,
        overflow: OverflowMode,
    ) -> Result<(Fx, bool), FromF64Error> {
        let (mant, frac) = decompose(v)?;
        let (raw, o) = quantize_raw(mant, frac, fmt, rounding, overflow);
        Ok((Fx { raw, fmt }, o))
    }

    pub fn raw(self) -> i128 {
        self.raw
    }
    pub fn format(self) -> Format {
        self.fmt
    }
    /// The exact value as an intermediate.
    pub fn exact(self) -> Exact {
        Exact::new(self.raw, self.fmt.frac())
    }
    /// The value as an `f64`: exact when the raw integer has at most 53 significant bits.
    pub fn to_f64(self) -> f64 {
        self.exact().to_f64()
    }
    /// The `W`-bit two's-complement pattern.
    pub fn bits(self) -> u128 {
        self.fmt.bit_pattern(self.raw)
    }

    /// The exact sum, or `None` if it needs more than 128 bits.
    pub fn checked_add(self, rhs: Fx) -> Option<Exact> {
        self.exact().checked_add(rhs.exact())
    }
    /// The exact difference, or `None` if it needs more than 128 bits.
    pub fn checked_sub(self, rhs: Fx) -> Option<Exact> {
        self.exact().checked_sub(rhs.exact())
    }
    /// The exact product, or `None` if it needs more than 128 bits.
    pub fn checked_mul(self, rhs: Fx) -> Option<Exact> {
        self.exact().checked_mul(rhs.exact())
    }
    /// The exact negation, or `None` if it needs more than 128 bits.
    pub fn checked_neg(self) -> Option<Exact> {
        self.exact().checked_neg()
    }
    /// The exact value times `2^n` (a constant shift: only the binary point moves).
    pub fn scale_pow2(self, n: i32) -> Exact {
        self.exact().scale_pow2(n)
    }
}

/// An `f64` as `mant · 2^-frac`, exactly.
fn decompose(v: f64) -> Result<(i128, i32), FromF64Error> {
    if !v.is_finite() {
        return Err(FromF64Error::NotFinite(v));
    }
    if v == 0.0 {
        return Ok((0, 0));
    }
    let bits = v.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac_bits = (bits & ((1u64 << 52) - 1)) as i128;
    let (m, e) = if exp == 0 {
        (frac_bits, -1074)
    } else {
        (frac_bits | (1i128 << 52), exp - 1075)
    };
    let m = if v < 0.0 { -m } else { m };
    Ok((m, -e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decompose_is_exact_for_normals_and_subnormals() {
        for v in [1.0, -0.7072, 3.0e300, -5e-324, 1e-310, 123456.789] {
            let (m, f) = decompose(v).unwrap();
            assert_eq!(Exact::new(m, f).to_f64(), v);
        }
    }

    #[test]
    fn to_f64_is_exact_for_a_53_bit_raw_and_extreme_fracs() {
        let f = Format::signed(54, 127);
        let x = Fx::from_raw((1i128 << 52) + 1, f).unwrap();
        assert_eq!(x.to_f64(), ((1u64 << 52) + 1) as f64 * pow2_127());
        let g = Format::signed(8, -64);
        assert_eq!(Fx::from_raw(-3, g).unwrap().to_f64(), -3.0 * 2f64.powi(64));
    }

    fn pow2_127() -> f64 {
        super::super::pow2(-127)
    }
}
