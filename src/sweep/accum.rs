//! Per-design-point error accumulators: fixed-size, mergeable, independent of the workload's
//! size.
//!
//! max, mean and rms are exact (the sums run in a fixed order: pixel by pixel inside a group of
//! [`GROUP`] spans, then group by group from the workload's first span, so they are the same at
//! any thread count and any chunk size). p99.9 comes from a log-bucketed histogram, [`Hist`]:
//! it is an upper bound on the exact nearest-rank p99.9, at most [`P999_REL_ERR`] above it.

use crate::metrics::PixelError;
use rtl_model::datapath::SpanOverflow;

/// Spans per group: the unit of the fixed summation order (and of parallel work).
pub const GROUP: usize = 32;

/// Sub-buckets per octave of the histogram, as a power of two.
const SUB_BITS: u32 = 7;
/// Smallest and largest octave the histogram resolves: errors in [2^LO, 2^HI).
const LO_EXP: i32 = -64;
const HI_EXP: i32 = 16;
/// The relative width of a bucket: the p99.9 error bound.
pub const P999_REL_ERR: f64 = 1.0 / (1u32 << SUB_BITS) as f64;
/// Buckets: one below 2^LO, `(HI - LO) · 2^SUB_BITS` resolved ones, one at or above 2^HI.
pub const BUCKETS: usize = ((HI_EXP - LO_EXP) as usize) << SUB_BITS as usize;

const SHIFT: u32 = 52 - SUB_BITS;

/// The f64 bit pattern of 2^e, shifted to a bucket key.
const fn key_of_pow2(e: i32) -> u64 {
    (((1023 + e) as u64) << 52) >> SHIFT
}
const KEY_LO: u64 = key_of_pow2(LO_EXP);
const KEY_HI: u64 = key_of_pow2(HI_EXP);

/// A histogram of non-negative errors on a logarithmic grid (2^7 buckets per octave), stored
/// densely over the range of buckets it has seen (at most [`BUCKETS`] + 2 counters).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Hist {
    /// Bucket index of `counts[0]` (0: below 2^LO; BUCKETS + 1: at or above 2^HI).
    lo: usize,
    counts: Vec<u64>,
}

impl Hist {
    /// The bucket of `v`: for a non-negative f64 the bit pattern is monotone, so the top bits
    /// of exponent and mantissa index a log grid directly.
    #[inline]
    fn bucket(v: f64) -> usize {
        if v.is_nan() {
            return BUCKETS + 1;
        }
        if v <= 0.0 {
            return 0;
        }
        let k = v.to_bits() >> SHIFT;
        if k >= KEY_HI {
            BUCKETS + 1
        } else if k < KEY_LO {
            0
        } else {
            (k - KEY_LO) as usize + 1
        }
    }

    /// The upper edge of bucket `b` (exclusive), `inf` for the top one.
    fn upper(b: usize) -> f64 {
        match b {
            0 => f64::from_bits(KEY_LO << SHIFT),
            b if b > BUCKETS => f64::INFINITY,
            b => f64::from_bits((KEY_LO + b as u64) << SHIFT),
        }
    }

    #[inline]
    pub fn add(&mut self, v: f64) {
        self.add_count(Self::bucket(v), 1);
    }

    #[inline]
    fn add_count(&mut self, b: usize, n: u64) {
        if self.counts.is_empty() {
            self.lo = b;
            self.counts.push(0);
        } else if b < self.lo {
            let grow = self.lo - b;
            self.counts.splice(0..0, std::iter::repeat_n(0, grow));
            self.lo = b;
        } else if b >= self.lo + self.counts.len() {
            self.counts.resize(b - self.lo + 1, 0);
        }
        self.counts[b - self.lo] += n;
    }

    /// Counts added (commutative: the order of merges does not matter).
    pub fn merge(&mut self, other: &Hist) {
        if other.counts.is_empty() {
            return;
        }
        // make room for the whole range once, then add
        self.add_count(other.lo, 0);
        self.add_count(other.lo + other.counts.len() - 1, 0);
        let off = other.lo - self.lo;
        for (i, &c) in other.counts.iter().enumerate() {
            self.counts[off + i] += c;
        }
    }

    pub fn total(&self) -> u64 {
        self.counts.iter().sum()
    }

    /// An upper bound on the value at 0-based `rank` in sorted order: the upper edge of its
    /// bucket, clamped to `max` (the exact maximum, which bounds every value).
    pub fn value_at_rank(&self, rank: u64, max: f64) -> f64 {
        let mut seen = 0u64;
        for (i, &c) in self.counts.iter().enumerate() {
            seen += c;
            if seen > rank {
                return Self::upper(self.lo + i).min(max);
            }
        }
        max
    }
}

/// The error statistics of one design point over a workload.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    pub max_err_vec: f64,
    pub mean_err_vec: f64,
    pub rms_err_vec: f64,
    /// Nearest-rank p99.9 from [`Hist`]: within [`P999_REL_ERR`] above the exact value.
    pub p999_err_vec: f64,
    pub max_err_ang_deg: f64,
    pub max_err_len: f64,
    pub pixels: u64,
    pub overflow: SpanOverflow,
    /// Pixels whose N is the zero vector (no direction: counted, not folded into an error).
    pub zero_n_pixels: u64,
}

impl Stats {
    pub fn max_err_lsb8(&self) -> f64 {
        255.0 * self.max_err_vec
    }
}

/// Running sums, maxima, histogram and overflow counts: of one group of spans (`Group`, whose
/// pixels' buckets are listed, not counted, since a group has few pixels and its buckets may
/// spread widely), or of every group so far (`Total`, a [`Hist`]).
#[derive(Clone, Debug, Default)]
pub struct Accum<H = Hist> {
    sum: f64,
    sumsq: f64,
    max_vec: f64,
    max_ang: f64,
    max_len: f64,
    pixels: u64,
    pub overflow: SpanOverflow,
    /// Pixels whose N is the zero vector.
    pub zero_n: u64,
    hist: H,
}

/// A group's accumulator: its pixels' buckets, in pixel order.
pub type GroupAccum = Accum<Vec<u32>>;

/// Where an accumulator puts a pixel's error bucket.
pub trait Buckets: Default {
    fn put(&mut self, bucket: usize);
}

impl Buckets for Hist {
    #[inline]
    fn put(&mut self, b: usize) {
        self.add_count(b, 1);
    }
}

impl Buckets for Vec<u32> {
    #[inline]
    fn put(&mut self, b: usize) {
        self.push(b as u32);
    }
}

impl<H: Buckets> Accum<H> {
    #[inline]
    pub fn add(&mut self, e: PixelError) {
        self.sum += e.vec;
        self.sumsq += e.vec * e.vec;
        self.max_vec = self.max_vec.max(e.vec);
        self.max_ang = self.max_ang.max(e.ang_deg);
        self.max_len = self.max_len.max(e.len);
        self.pixels += 1;
        self.hist.put(Hist::bucket(e.vec));
    }
}

impl Accum {
    /// Add the next group's accumulator: callers merge groups in workload order, which fixes
    /// the order of the floating-point sums.
    pub fn merge_group(&mut self, g: &GroupAccum) {
        self.merge_sums(g);
        for &b in &g.hist {
            self.hist.add_count(b as usize, 1);
        }
    }

    /// Add another total (of the following spans).
    pub fn merge(&mut self, g: &Accum) {
        self.merge_sums(g);
        self.hist.merge(&g.hist);
    }

    fn merge_sums<H>(&mut self, g: &Accum<H>) {
        self.sum += g.sum;
        self.sumsq += g.sumsq;
        self.max_vec = self.max_vec.max(g.max_vec);
        self.max_ang = self.max_ang.max(g.max_ang);
        self.max_len = self.max_len.max(g.max_len);
        self.pixels += g.pixels;
        self.overflow.merge(&g.overflow);
        self.zero_n += g.zero_n;
    }

    pub fn finish(&self) -> Stats {
        let n = self.pixels;
        if n == 0 {
            return Stats::default();
        }
        // p99.9 by nearest rank: the smallest error with at least 99.9% of pixels at or below it.
        let rank = ((0.999 * n as f64).ceil() as u64).clamp(1, n) - 1;
        Stats {
            max_err_vec: self.max_vec,
            mean_err_vec: self.sum / n as f64,
            rms_err_vec: (self.sumsq / n as f64).sqrt(),
            p999_err_vec: self.hist.value_at_rank(rank, self.max_vec),
            max_err_ang_deg: self.max_ang,
            max_err_len: self.max_len,
            pixels: n,
            overflow: self.overflow,
            zero_n_pixels: self.zero_n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn exact_p999(v: &mut [f64]) -> f64 {
        let n = v.len();
        let rank = ((0.999 * n as f64).ceil() as usize).clamp(1, n) - 1;
        v.sort_by(f64::total_cmp);
        v[rank]
    }

    fn px(vec: f64) -> PixelError {
        PixelError {
            vec,
            ang_deg: 0.0,
            len: 0.0,
        }
    }

    #[test]
    fn p999_bounds_the_nearest_rank_from_above() {
        let mut a = Accum::default();
        for i in 1..=2000 {
            a.add(px(i as f64));
        }
        let s = a.finish();
        // exact: 1998; the bucket [1984, 2000) holds it, its edge is the maximum 2000
        assert!(s.p999_err_vec >= 1998.0 && s.p999_err_vec <= 1998.0 * (1.0 + P999_REL_ERR));
        assert_eq!(s.max_err_vec, 2000.0);
        assert_eq!(s.mean_err_vec, 1000.5);
    }

    #[test]
    fn buckets_are_monotone_and_edges_bound_them() {
        let mut prev = 0;
        for k in 0..4000 {
            let v = 1e-22 * 1.013f64.powi(k);
            let b = Hist::bucket(v);
            assert!(b >= prev);
            prev = b;
            assert!(v < Hist::upper(b), "{v} {b}");
            if b > 0 && b <= BUCKETS {
                assert!(Hist::upper(b - 1) <= v);
            }
        }
        assert_eq!(Hist::bucket(0.0), 0);
        assert_eq!(Hist::bucket(1e300), BUCKETS + 1);
        assert_eq!(Hist::bucket(f64::NAN), BUCKETS + 1);
    }

    proptest! {
        #[test]
        fn sketch_is_within_its_bound_and_merges_in_any_order(
            v in prop::collection::vec(1e-9f64..4.0, 1..3000),
            split in 0usize..3000,
        ) {
            let mut whole = Accum::default();
            for &x in &v { whole.add(px(x)); }
            let cut = split.min(v.len());
            let (mut a, mut b) = (Accum::default(), Accum::default());
            for &x in &v[..cut] { a.add(px(x)); }
            for &x in &v[cut..] { b.add(px(x)); }
            let mut ba = b.clone();
            ba.merge(&a);
            let mut ab = a.clone();
            ab.merge(&b);
            let mut g = GroupAccum::default();
            for &x in &v { g.add(px(x)); }
            let mut grouped = Accum::default();
            grouped.merge_group(&g);
            prop_assert_eq!(&ab.hist, &whole.hist);
            prop_assert_eq!(&ba.hist, &whole.hist);
            prop_assert_eq!(&grouped.hist, &whole.hist);
            let got = whole.finish().p999_err_vec;
            let want = exact_p999(&mut v.clone());
            prop_assert!(got >= want && got <= want * (1.0 + P999_REL_ERR), "{} vs {}", got, want);
        }
    }
}
