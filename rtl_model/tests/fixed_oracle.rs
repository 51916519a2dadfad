//! `fixed` is the oracle: for formats it can express, our run-time arithmetic gives the same raw
//! bits and the same overflow flag as its `overflowing_*` operations, the same bits as its
//! `saturating_*` ones, and the same as its float conversions. Where `fixed` has no matching mode,
//! the oracle is plain i128 arithmetic written here.

use proptest::prelude::*;
use rtl_model::fixed_point::{Exact, Format, Fx, OverflowMode, Rounding};

const CASES: u32 = 10_000;

macro_rules! oracle {
    ($modname:ident, $Fix:ty, $Int:ty, $signed:expr, $w:expr, $f:expr) => {
        mod $modname {
            use super::*;
            type Fix = $Fix;
            fn fmt() -> Format {
                Format::new($signed, $w, $f).unwrap()
            }
            fn ours(bits: $Int) -> Fx {
                Fx::from_raw(bits as i128, fmt()).unwrap()
            }
            /// Our wrap and sat results and both overflow flags against `fixed`'s
            /// `overflowing_*` (wrapped bits, overflowed) and `saturating_*`.
            fn check(exact: Option<Exact>, (wrapped, overflowed): (Fix, bool), saturating: Fix) {
                let e = exact.expect("exact intermediate fits");
                let (w, wo) = e.quantize(fmt(), Rounding::Trunc, OverflowMode::Wrap);
                let (s, so) = e.quantize(fmt(), Rounding::Trunc, OverflowMode::Sat);
                assert_eq!(w.raw(), wrapped.to_bits() as i128, "wrapping");
                assert_eq!(wo, overflowed, "overflow flag under wrap");
                assert_eq!(s.raw(), saturating.to_bits() as i128, "saturating");
                assert_eq!(so, overflowed, "overflow flag under sat");
            }
            proptest! {
                #![proptest_config(ProptestConfig::with_cases(CASES))]
                #[test]
                fn add(a in any::<$Int>(), b in any::<$Int>()) {
                    let (x, y) = (Fix::from_bits(a), Fix::from_bits(b));
                    check(ours(a).checked_add(ours(b)), x.overflowing_add(y), x.saturating_add(y));
                }
                #[test]
                fn sub(a in any::<$Int>(), b in any::<$Int>()) {
                    let (x, y) = (Fix::from_bits(a), Fix::from_bits(b));
                    check(ours(a).checked_sub(ours(b)), x.overflowing_sub(y), x.saturating_sub(y));
                }
                #[test]
                fn mul(a in any::<$Int>(), b in any::<$Int>()) {
                    let (x, y) = (Fix::from_bits(a), Fix::from_bits(b));
                    check(ours(a).checked_mul(ours(b)), x.overflowing_mul(y), x.saturating_mul(y));
                }
                #[test]
                fn neg(a in any::<$Int>()) {
                    let x = Fix::from_bits(a);
                    check(ours(a).checked_neg(), x.overflowing_neg(), x.saturating_neg());
                }
                #[test]
                fn from_f64(v in prop_oneof![
                    // mostly inside the range, some outside, some tiny, some anywhere
                    (-1.2f64..1.2).prop_map(|u| u * Fix::MAX.to_num::<f64>()),
                    any::<f64>().prop_filter("finite", |v| v.is_finite()),
                    (-1e-3f64..1e-3),
                ]) {
                    let (w, wo) = Fx::from_f64(v, fmt(), OverflowMode::Wrap).unwrap();
                    let (s, so) = Fx::from_f64(v, fmt(), OverflowMode::Sat).unwrap();
                    let (fw, fo) = Fix::overflowing_from_num(v);
                    prop_assert_eq!(w.raw(), fw.to_bits() as i128);
                    prop_assert_eq!(wo, fo);
                    prop_assert_eq!(s.raw(), Fix::saturating_from_num(v).to_bits() as i128);
                    prop_assert_eq!(so, fo);
                    prop_assert_eq!(so, Fix::checked_from_num(v).is_none());
                }
                #[test]
                fn to_f64(a in any::<$Int>()) {
                    let x = Fix::from_bits(a);
                    prop_assert_eq!(ours(a).to_f64(), x.to_num::<f64>());
                }
            }
        }
    };
}

use fixed::types::extra::*;
oracle!(i16f14, fixed::FixedI16<U14>, i16, true, 16, 14);
oracle!(i32f16, fixed::FixedI32<U16>, i32, true, 32, 16);
oracle!(i32f30, fixed::FixedI32<U30>, i32, true, 32, 30);
oracle!(i64f32, fixed::FixedI64<U32>, i64, true, 64, 32);
oracle!(i8f6, fixed::FixedI8<U6>, i8, true, 8, 6);
oracle!(i64f60, fixed::FixedI64<U60>, i64, true, 64, 60);
oracle!(u16f16, fixed::FixedU16<U16>, u16, false, 16, 16);
oracle!(u32f0, fixed::FixedU32<U0>, u32, false, 32, 0);
oracle!(u8f3, fixed::FixedU8<U3>, u8, false, 8, 3);

/// floor(n / 2^s) by plain i128 Euclidean division (no shifts).
fn floor_div_pow2(n: i128, s: u32) -> i128 {
    n.div_euclid(1i128 << s)
}

/// n / 2^s to nearest, ties up or to even, by comparing twice the remainder with 2^s.
fn round_div_pow2(n: i128, s: u32, even: bool) -> i128 {
    let d = 1i128 << s;
    let q = n.div_euclid(d);
    let r = n.rem_euclid(d);
    match (2 * r).cmp(&d) {
        std::cmp::Ordering::Less => q,
        std::cmp::Ordering::Greater => q + 1,
        std::cmp::Ordering::Equal if even => q + (q % 2 != 0) as i128,
        std::cmp::Ordering::Equal => q + 1,
    }
}

/// `n · 2^-shift` rounded to an integer by plain arithmetic.
fn rescale(n: i128, shift: i32, rnd: Rounding) -> i128 {
    if shift <= 0 {
        return n * (1i128 << (-shift));
    }
    match rnd {
        Rounding::Trunc => floor_div_pow2(n, shift as u32),
        Rounding::Nearest => round_div_pow2(n, shift as u32, false),
        Rounding::Even => round_div_pow2(n, shift as u32, true),
    }
}

/// The in-range result of wrap or sat, by modular arithmetic on the range size.
fn fit(q: i128, f: Format, mode: OverflowMode) -> (i128, bool) {
    let (lo, hi) = (f.min_raw(), f.max_raw());
    if (lo..=hi).contains(&q) {
        return (q, false);
    }
    let v = match mode {
        OverflowMode::Sat => q.clamp(lo, hi),
        OverflowMode::Wrap => lo + (q - lo).rem_euclid(1i128 << f.width()),
    };
    (v, true)
}

/// Small enough that the plain-arithmetic oracle itself stays inside i128.
fn any_format() -> impl Strategy<Value = Format> {
    (any::<bool>(), 1u32..=24, -12i32..=36).prop_map(|(s, w, f)| Format::new(s, w, f).unwrap())
}

fn any_value(f: Format) -> impl Strategy<Value = Fx> {
    (f.min_raw()..=f.max_raw()).prop_map(move |r| Fx::from_raw(r, f).unwrap())
}

fn two_values() -> impl Strategy<Value = (Fx, Fx)> {
    (any_format(), any_format()).prop_flat_map(|(fa, fb)| (any_value(fa), any_value(fb)))
}

fn mode() -> impl Strategy<Value = (Rounding, OverflowMode)> {
    (
        prop::sample::select(Rounding::ALL.to_vec()),
        prop::sample::select(OverflowMode::ALL.to_vec()),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    /// Every rounding and overflow mode, any two formats (negative F and F > W among them):
    /// the product quantized into a third format equals plain i128 arithmetic.
    #[test]
    fn mul_any_formats_matches_plain_i128((a, b) in two_values(), dst in any_format(), (rnd, ovf) in mode()) {
        let src_frac = a.format().frac() + b.format().frac();
        let q = rescale(a.raw() * b.raw(), src_frac - dst.frac(), rnd);
        let (got, got_o) = a.checked_mul(b).unwrap().quantize(dst, rnd, ovf);
        prop_assert_eq!((got.raw(), got_o), fit(q, dst, ovf));
    }

    #[test]
    fn add_sub_any_formats_match_plain_i128(
        (a, b) in two_values(), dst in any_format(), (rnd, ovf) in mode(), subtract in any::<bool>(),
    ) {
        let f = a.format().frac().max(b.format().frac());
        let x = a.raw() * (1i128 << (f - a.format().frac()));
        let y = b.raw() * (1i128 << (f - b.format().frac()));
        let q = rescale(if subtract { x - y } else { x + y }, f - dst.frac(), rnd);
        let e = if subtract { a.checked_sub(b) } else { a.checked_add(b) };
        let (got, got_o) = e.unwrap().quantize(dst, rnd, ovf);
        prop_assert_eq!((got.raw(), got_o), fit(q, dst, ovf));
    }

    /// -(a) · 2^n into any format.
    #[test]
    fn negate_and_shift_match_plain_i128(
        a in any_format().prop_flat_map(any_value), dst in any_format(), n in -8i32..=8, (rnd, ovf) in mode(),
    ) {
        let q = rescale(-a.raw(), a.format().frac() - n - dst.frac(), rnd);
        let (got, got_o) = a.checked_neg().unwrap().scale_pow2(n).quantize(dst, rnd, ovf);
        prop_assert_eq!((got.raw(), got_o), fit(q, dst, ovf));
    }

    /// f64 into any format, including negative F: nearest-even, by exact rational arithmetic on
    /// the f64's integer mantissa and exponent.
    #[test]
    fn from_f64_any_format_is_nearest_even(m in -(1i64 << 40)..(1i64 << 40), e in -60i32..=10, dst in any_format(), ovf in prop::sample::select(OverflowMode::ALL.to_vec())) {
        let v = m as f64 * 2f64.powi(e); // exact: |m| < 2^53
        let q = rescale(m as i128, -e - dst.frac(), Rounding::Even);
        let (got, got_o) = Fx::from_f64(v, dst, ovf).unwrap();
        prop_assert_eq!((got.raw(), got_o), fit(q, dst, ovf));
    }
}
