//! The one place where precision is lost: rounding an exact value into a destination format,
//! then applying the overflow mode. Everything else in the crate calls these.

use super::{Format, OverflowMode, Rounding};

/// `2^e` as an `f64`, built from its bit pattern (exact; `e` in -1022 ..= 1023).
pub fn pow2(e: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&e));
    f64::from_bits(((1023 + e) as u64) << 52)
}

/// Quantize the exact value `mant · 2^-src_frac` into `dst`: round by `rounding`, then handle a
/// value outside the range by `overflow`. Returns the raw integer and whether it overflowed.
///
/// ```
/// use rtl_model::fixed_point::{quantize_raw, Format, OverflowMode::*, Rounding::*};
/// let f = Format::signed(8, 0);
/// // 2.5 (5 at one fraction bit) in s8f0:
/// assert_eq!(quantize_raw(5, 1, f, Trunc, Sat), (2, false));
/// assert_eq!(quantize_raw(5, 1, f, Nearest, Sat), (3, false));
/// assert_eq!(quantize_raw(5, 1, f, Even, Sat), (2, false));
/// assert_eq!(quantize_raw(-5, 1, f, Nearest, Sat), (-2, false)); // ties toward +inf
/// assert_eq!(quantize_raw(200, 0, f, Trunc, Wrap), (-56, true));
/// assert_eq!(quantize_raw(200, 0, f, Trunc, Sat), (127, true));
/// ```
#[inline]
pub fn quantize_raw(
    mant: i128,
    src_frac: i32,
    dst: Format,
    rounding: Rounding,
    overflow: OverflowMode,
) -> (i128, bool) {
    let shift = src_frac - dst.frac();
    let q = if shift <= 0 {
        let s = (-shift) as u32;
        let shifted = if s >= 128 {
            if mant == 0 {
                Some(0)
            } else {
                None
            }
        } else {
            let r = mant.wrapping_shl(s);
            (r >> s == mant).then_some(r)
        };
        match shifted {
            Some(v) => v,
            // Beyond 2^127: certainly outside any format of at most 64 bits.
            None => {
                let wrapped = if s >= 128 { 0 } else { mant.wrapping_shl(s) };
                return overflowed(wrapped, mant < 0, dst, overflow);
            }
        }
    } else {
        round_shift(mant, shift as u32, rounding)
    };
    if q < dst.min_raw() || q > dst.max_raw() {
        overflowed(q, q < 0, dst, overflow)
    } else {
        (q, false)
    }
}

/// `mant / 2^s` rounded to an integer by `rounding`, for `s >= 1`.
#[inline]
fn round_shift(mant: i128, s: u32, rounding: Rounding) -> i128 {
    if s >= 128 {
        // |mant| < 2^127 <= 2^(s-1): below half an LSB except for a negative value, whose floor
        // is -1 and whose distance to 0 is at most half; both nearest modes give 0 (see tests).
        return match rounding {
            Rounding::Trunc => -((mant < 0) as i128),
            Rounding::Nearest | Rounding::Even => 0,
        };
    }
    let q = mant >> s;
    if rounding == Rounding::Trunc {
        return q;
    }
    let rem = (mant as u128) & ((1u128 << s) - 1);
    let half = 1u128 << (s - 1);
    let up = match rounding {
        Rounding::Nearest => rem >= half,
        Rounding::Even => rem > half || (rem == half && q & 1 == 1),
        Rounding::Trunc => false,
    };
    q + up as i128
}

/// The result of an overflow: the low bits (wrap) or the nearest end of the range (sat).
#[inline]
fn overflowed(value: i128, negative: bool, dst: Format, overflow: OverflowMode) -> (i128, bool) {
    let raw = match overflow {
        OverflowMode::Wrap => dst.from_bit_pattern(value as u128),
        OverflowMode::Sat if negative => dst.min_raw(),
        OverflowMode::Sat => dst.max_raw(),
    };
    (raw, true)
}

/// `1/d` quantized into `dst` (the reciprocal ROM of the datapath), rounded exactly from the
/// rational value by `rounding`. `d` must be at least 1.
///
/// ```
/// use rtl_model::fixed_point::{reciprocal_raw, Format, OverflowMode::*, Rounding::*};
/// let f = Format::unsigned(16, 16);
/// assert_eq!(reciprocal_raw(3, f, Trunc, Sat), (21845, false)); // 65536/3 = 21845.33
/// assert_eq!(reciprocal_raw(3, f, Nearest, Sat), (21845, false));
/// assert_eq!(reciprocal_raw(1, f, Nearest, Sat), (65535, true)); // 1.0 does not fit u16f16
/// ```
pub fn reciprocal_raw(
    d: u64,
    dst: Format,
    rounding: Rounding,
    overflow: OverflowMode,
) -> (i128, bool) {
    assert!(d >= 1, "reciprocal of zero");
    let f = dst.frac();
    let (num, den) = if f >= 0 {
        (1u128 << f, d as u128)
    } else {
        (1u128, (d as u128) << (-f) as u32)
    };
    let q = num / den;
    let rem = num % den;
    let up = match rounding {
        Rounding::Trunc => false,
        Rounding::Nearest => rem >= den - rem,
        Rounding::Even => rem > den - rem || (rem == den - rem && q & 1 == 1),
    };
    let q = q + up as u128;
    if q > dst.max_raw() as u128 {
        overflowed(q as i128, false, dst, overflow)
    } else {
        (q as i128, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use OverflowMode::*;
    use Rounding::*;

    #[test]
    fn shifts_of_128_or_more_round_like_the_small_ones() {
        let f = Format::signed(8, 0);
        assert_eq!(quantize_raw(i128::MIN, 128, f, Nearest, Sat), (0, false));
        assert_eq!(quantize_raw(i128::MIN, 128, f, Even, Sat), (0, false));
        assert_eq!(quantize_raw(i128::MIN, 128, f, Trunc, Sat), (-1, false));
        assert_eq!(quantize_raw(i128::MIN, 127, f, Nearest, Sat), (-1, false));
        assert_eq!(quantize_raw(i128::MAX, 200, f, Trunc, Sat), (0, false));
        assert_eq!(quantize_raw(-1, 190, f, Trunc, Sat), (-1, false));
    }

    #[test]
    fn huge_left_shifts_overflow_and_wrap_to_low_bits() {
        let f = Format::signed(8, 0);
        assert_eq!(quantize_raw(1, -130, f, Trunc, Wrap), (0, true));
        assert_eq!(quantize_raw(3, -127, f, Trunc, Sat), (127, true));
        assert_eq!(quantize_raw(-3, -127, f, Trunc, Sat), (-128, true));
        assert_eq!(quantize_raw(0, -150, f, Trunc, Sat), (0, false));
        // 0x81 << 100 keeps low 8 bits 0 under wrap
        assert_eq!(quantize_raw(0x81, -100, f, Trunc, Wrap), (0, true));
    }

    #[test]
    fn reciprocal_matches_integer_rounding() {
        let f = Format::unsigned(20, 12);
        for d in 1..300u64 {
            let exact = 4096.0 / d as f64;
            let (t, _) = reciprocal_raw(d, f, Trunc, Sat);
            let (n, _) = reciprocal_raw(d, f, Nearest, Sat);
            assert_eq!(t, exact.floor() as i128);
            assert_eq!(n, (exact + 0.5).floor() as i128);
        }
        assert_eq!(
            reciprocal_raw(8, Format::unsigned(4, -1), Nearest, Sat),
            (0, false)
        );
        assert_eq!(
            reciprocal_raw(4, Format::unsigned(4, 1), Even, Sat),
            (0, false)
        ); // 0.5 tie
        assert_eq!(
            reciprocal_raw(4, Format::unsigned(4, 1), Nearest, Sat),
            (1, false)
        );
    }
}
