//! The per-pixel adders of the forward-difference loop, planned once per design point.
//!
//! `q_dst(a + b)` with `a`, `b` raw in their formats: the same operation as
//! `Exact::checked_add` then `Exact::quantize`, with the alignment shifts worked out in
//! advance. Where every aligned value fits 62 bits (all but extreme formats) the sum and its
//! rounding are done in `i64`, which is what makes the batch driver fast; a value outside the
//! destination range takes the general path, so wrap and saturation have one implementation.

use crate::fixed_point::{quantize_raw, Exact, Format, OverflowMode, Rounding};

/// Rounding modes as constants for [`Adder::add_narrow`].
pub const TRUNC: u8 = 0;
pub const NEAREST: u8 = 1;
pub const EVEN: u8 = 2;

pub const fn rounding_code(r: Rounding) -> u8 {
    match r {
        Rounding::Trunc => TRUNC,
        Rounding::Nearest => NEAREST,
        Rounding::Even => EVEN,
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Adder {
    /// Left shifts aligning a and b to the finer binary point `frac`.
    la: u32,
    lb: u32,
    frac: i32,
    /// frac - dst.frac(): > 0 drops bits (rounding), < 0 appends zeros.
    shift: i32,
    dst: Format,
    rounding: Rounding,
    overflow: OverflowMode,
    /// The i64 path is exact for every operand value.
    narrow: bool,
    min: i64,
    max: i64,
}

impl Adder {
    pub fn new(
        fa: Format,
        fb: Format,
        dst: Format,
        rounding: Rounding,
        overflow: OverflowMode,
    ) -> Adder {
        let frac = fa.frac().max(fb.frac());
        let la = (frac - fa.frac()) as u32;
        let lb = (frac - fb.frac()) as u32;
        let shift = frac - dst.frac();
        // magnitude bits of the aligned sum, then of the result before its range check
        let sum_bits = (fa.magnitude_bits() + la).max(fb.magnitude_bits() + lb) + 1;
        let out_bits = if shift < 0 {
            sum_bits as i64 - shift as i64
        } else {
            sum_bits as i64
        };
        let narrow = out_bits <= 62 && shift <= 62 && dst.width() <= 62;
        Adder {
            la,
            lb,
            frac,
            shift,
            dst,
            rounding,
            overflow,
            narrow,
            min: if narrow { dst.min_raw() as i64 } else { 0 },
            max: if narrow { dst.max_raw() as i64 } else { 0 },
        }
    }

    /// For an accumulator `a += b` (a already in the destination format, the rounding `trunc`
    /// or `nearest`, the i64 path): since a·2^k has no bits below the destination LSB,
    /// q(a·2^k + b) = a + q(b), so `b` can be brought to the destination once, `a` keeps
    /// adding it exactly, and only the range is left to check. Returns the left shift (b to
    /// the destination grid) or the rounding right shift, or `None` where that does not hold.
    pub fn accumulate_shift(&self, fa: Format) -> Option<i32> {
        let separable = self.narrow
            && fa == self.dst
            && self.la as i32 == self.shift.max(0)
            && matches!(self.rounding, Rounding::Trunc | Rounding::Nearest);
        separable.then_some(self.lb as i32 - self.shift)
    }

    /// `b` on the destination grid for [`Adder::accumulate_shift`] `k`: shifted left, or
    /// rounded right by this adder's rounding.
    #[inline(always)]
    pub fn on_dst_grid(&self, b: i64, k: i32) -> i64 {
        if k >= 0 {
            b << k as u32
        } else {
            let k = (-k) as u32;
            match self.rounding {
                Rounding::Trunc => b >> k,
                _ => (b >> k) + ((b >> (k - 1)) & 1),
            }
        }
    }

    /// The destination's range, for the accumulator loop's check.
    pub fn range(&self) -> (i64, i64) {
        (self.min, self.max)
    }

    /// Whether [`Adder::add_narrow`] may be used: every operand and result fits an `i64`.
    pub fn is_narrow(&self) -> bool {
        self.narrow
    }

    /// `q_dst(a + b)`; sets `overflowed` if it overflowed (and leaves it alone otherwise).
    #[inline(always)]
    pub fn add(&self, a: i128, b: i128, overflowed: &mut bool) -> i128 {
        if !self.narrow {
            return self.general(a, b, overflowed);
        }
        let q = match self.rounding {
            Rounding::Trunc => self.add_narrow::<TRUNC>(a as i64, b as i64, overflowed),
            Rounding::Nearest => self.add_narrow::<NEAREST>(a as i64, b as i64, overflowed),
            Rounding::Even => self.add_narrow::<EVEN>(a as i64, b as i64, overflowed),
        };
        q as i128
    }

    /// The rounded sum without its range check, and whether it is in range (branch-free: the
    /// pixel loop checks all six of a pixel's sums at once and takes [`Adder::add_narrow`] only
    /// for a pixel that overflows).
    #[inline(always)]
    pub fn sum_narrow<const R: u8>(&self, a: i64, b: i64) -> (i64, bool) {
        let s = (a << self.la) + (b << self.lb);
        let q = if self.shift > 0 {
            let k = self.shift as u32;
            let q = s >> k;
            match R {
                TRUNC => q,
                NEAREST => q + ((s >> (k - 1)) & 1),
                _ => {
                    let rem = s & ((1i64 << k) - 1);
                    let half = 1i64 << (k - 1);
                    q + ((rem > half) | ((rem == half) & (q & 1 == 1))) as i64
                }
            }
        } else {
            s << (-self.shift) as u32
        };
        (q, (q >= self.min) & (q <= self.max))
    }

    /// The i64 path, for a narrow adder whose rounding is `R` (one of [`TRUNC`], [`NEAREST`],
    /// [`EVEN`]; a constant, so that a loop over pixels carries no rounding dispatch).
    #[inline(always)]
    pub fn add_narrow<const R: u8>(&self, a: i64, b: i64, overflowed: &mut bool) -> i64 {
        debug_assert!(self.narrow && R == rounding_code(self.rounding));
        match self.sum_narrow::<R>(a, b) {
            (q, true) => q,
            _ => self.out_of_range((a << self.la) + (b << self.lb), overflowed) as i64,
        }
    }

    /// An exact aligned sum outside the range: wrap or saturate as everywhere else.
    #[cold]
    #[inline(never)]
    fn out_of_range(&self, s: i64, overflowed: &mut bool) -> i128 {
        let (q, o) = quantize_raw(s as i128, self.frac, self.dst, self.rounding, self.overflow);
        *overflowed |= o;
        q
    }

    /// Formats too wide for the i64 path.
    #[inline(never)]
    fn general(&self, a: i128, b: i128, overflowed: &mut bool) -> i128 {
        let e = Exact::new(a, self.frac - self.la as i32)
            .checked_add(Exact::new(b, self.frac - self.lb as i32))
            .expect(super::CHECKED);
        let (q, o) = quantize_raw(e.mant(), e.frac(), self.dst, self.rounding, self.overflow);
        *overflowed |= o;
        q
    }

    /// The same adder without the i64 path (for tests that compare the two).
    #[cfg(test)]
    pub fn wide(mut self) -> Adder {
        self.narrow = false;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn fmt() -> impl Strategy<Value = Format> {
        (any::<bool>(), 2u32..=40, -4i32..=44).prop_map(|(s, w, f)| Format::new(s, w, f).unwrap())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        /// The i64 path gives the bits of the general path, overflow flag included.
        #[test]
        fn narrow_path_equals_the_general_path(
            fa in fmt(), fb in fmt(), dst in fmt(),
            ra in any::<i64>(), rb in any::<i64>(),
            rnd in prop::sample::select(Rounding::ALL.to_vec()),
            ovf in prop::sample::select(OverflowMode::ALL.to_vec()),
        ) {
            let a = (ra as i128).rem_euclid(fa.max_raw() - fa.min_raw() + 1) + fa.min_raw();
            let b = (rb as i128).rem_euclid(fb.max_raw() - fb.min_raw() + 1) + fb.min_raw();
            let adder = Adder::new(fa, fb, dst, rnd, ovf);
            let general = Exact::new(a, fa.frac()).checked_add(Exact::new(b, fb.frac()))
                .map(|e| quantize_raw(e.mant(), e.frac(), dst, rnd, ovf));
            prop_assume!(general.is_some());
            let (mut o1, mut o2) = (false, false);
            let q1 = adder.add(a, b, &mut o1);
            let q2 = adder.wide().add(a, b, &mut o2);
            prop_assert_eq!((q1, o1), general.unwrap());
            prop_assert_eq!((q2, o2), general.unwrap());
        }
    }
}
