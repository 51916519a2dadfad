//! The project's pseudo-random numbers, pinned: every workload, golden set and timing input is
//! drawn here, so that upgrading a crate cannot change a workload.
//!
//! The algorithm, all of it fixed by this file and by a standard cipher:
//! * the stream is ChaCha with 8 rounds (`chacha20::ChaCha8Rng`, whose output the cipher
//!   defines), keyed from a `u64` seed by PCG32 as `rand_core`'s `seed_from_u64` does (four-byte
//!   PCG32 outputs fill the 32-byte key); `next_u64` is two 32-bit words, low word first;
//! * a float in `[lo, hi]` or `[lo, hi)` and an integer in `[lo, hi]` are mapped from that stream
//!   by the algorithms written out below (they are those of `rand` 0.8, which drew the committed
//!   golden sets, traces and snapshots; writing them here keeps those bits through any `rand`
//!   release).
//!
//! `tests::first_outputs_are_pinned` pins the first outputs; if it fails, the stream changed and
//! every seeded workload with it.

use chacha20::rand_core::{Rng, SeedableRng};
use chacha20::ChaCha8Rng;

/// A seeded, deterministic source of workload numbers.
#[derive(Debug)]
pub struct Prng(ChaCha8Rng);

/// 52 random mantissa bits under the exponent of 1.0: a float in [1, 2).
fn one_to_two(bits: u64) -> f64 {
    f64::from_bits((bits >> 12) | (1023u64 << 52))
}

impl Prng {
    pub fn seed_from_u64(seed: u64) -> Prng {
        Prng(ChaCha8Rng::seed_from_u64(seed))
    }

    pub fn next_u32(&mut self) -> u32 {
        self.0.next_u32()
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in `[lo, hi]`: `lo + u·scale` with u in [0, 1 − 2⁻⁵²], `scale` the largest
    /// float with `lo + (1 − 2⁻⁵²)·scale ≤ hi`, starting from `(hi − lo)/(1 − 2⁻⁵²)`.
    pub fn f64_inclusive(&mut self, lo: f64, hi: f64) -> f64 {
        assert!(
            lo <= hi && lo.is_finite() && hi.is_finite(),
            "f64_inclusive({lo}, {hi})"
        );
        let max_rand = one_to_two(u64::MAX) - 1.0;
        let mut scale = (hi - lo) / max_rand;
        while scale * max_rand + lo > hi {
            scale = f64::from_bits(scale.to_bits() - 1);
        }
        (one_to_two(self.next_u64()) - 1.0) * scale + lo
    }

    /// Uniform in `[lo, hi)`: `lo + u·(hi − lo)` with u in [0, 1), redrawn if rounding reaches hi.
    pub fn f64_below(&mut self, lo: f64, hi: f64) -> f64 {
        assert!(
            lo < hi && lo.is_finite() && hi.is_finite(),
            "f64_below({lo}, {hi})"
        );
        let scale = hi - lo;
        loop {
            let v = (one_to_two(self.next_u64()) - 1.0) * scale + lo;
            if v < hi {
                return v;
            }
        }
    }

    /// Uniform in `[lo, hi]` by widening multiply with rejection: for a 32-bit draw v, the
    /// result is `lo + (v·range >> 32)`, accepted when the low word `v·range mod 2³²` is at most
    /// `(range << leading_zeros(range)) − 1` (a whole range of all 2³² draws, as a zone).
    pub fn u32_inclusive(&mut self, lo: u32, hi: u32) -> u32 {
        assert!(lo <= hi, "u32_inclusive({lo}, {hi})");
        let range = hi.wrapping_sub(lo).wrapping_add(1);
        if range == 0 {
            return self.next_u32();
        }
        let zone = (range << range.leading_zeros()).wrapping_sub(1);
        loop {
            let m = u64::from(self.next_u32()) * u64::from(range);
            if (m as u32) <= zone {
                return lo.wrapping_add((m >> 32) as u32);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PINNED_U64: [u64; 4] = [
        0x67094cea8ca40db1,
        0x149406d8fc0e8e6b,
        0x98b82b0336070665,
        0x3825a7dc63080d42,
    ];
    const PINNED_U32: [u32; 4] = [0xd51bcbe5, 0x489ff253, 0xe9e22058, 0xb5ea8d36];
    const PINNED_F64_INCL: [u64; 3] = [0x4028262e06f8f672, 0x40034ac66b6c4d99, 0x4031e5950a6054d3];
    const PINNED_U32_INCL: [u32; 3] = [100, 57, 214];
    const PINNED_F64_BELOW: [u64; 3] = [0x4016f620ec7cab6a, 0x4008efa036efc651, 0x4011d864f8872c15];

    /// Recorded from the generator that drew the committed golden sets and traces (`rand` 0.8.8
    /// with `rand_chacha` 0.3): these exact bits, or every seeded workload has changed.
    #[test]
    fn first_outputs_are_pinned() {
        let mut r = Prng::seed_from_u64(1);
        let words: Vec<u64> = (0..4).map(|_| r.next_u64()).collect();
        assert_eq!(words, PINNED_U64);
        let small: Vec<u32> = (0..4).map(|_| r.next_u32()).collect();
        assert_eq!(small, PINNED_U32);
        let mut r = Prng::seed_from_u64(1);
        let f: Vec<u64> = (0..3)
            .map(|_| r.f64_inclusive(0.0, 30.0).to_bits())
            .collect();
        assert_eq!(f, PINNED_F64_INCL);
        let i: Vec<u32> = (0..3).map(|_| r.u32_inclusive(2, 256)).collect();
        assert_eq!(i, PINNED_U32_INCL);
        let b: Vec<u64> = (0..3)
            .map(|_| r.f64_below(0.0, std::f64::consts::TAU).to_bits())
            .collect();
        assert_eq!(b, PINNED_F64_BELOW);
    }

    #[test]
    fn ranges_hold_their_ends() {
        let mut r = Prng::seed_from_u64(9);
        for _ in 0..10_000 {
            let x = r.f64_inclusive(-1.0, 1.0);
            assert!((-1.0..=1.0).contains(&x));
            let y = r.f64_below(0.0, 1.0);
            assert!((0.0..1.0).contains(&y));
            let n = r.u32_inclusive(2, 5);
            assert!((2..=5).contains(&n));
        }
        assert_eq!(r.u32_inclusive(7, 7), 7);
        assert_eq!(r.f64_inclusive(3.0, 3.0), 3.0);
    }
}
