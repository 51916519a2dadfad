//! The iteration stage: loading a span's coefficients and stepping one pixel. Shared by both
//! drivers.

use super::adder::{Adder, EVEN};
use super::{add, mul, Datapath, IterRegs, SetupRegs, SpanOverflow, Vec3Raw};
use crate::config::{Formats, IterMethod, Method, RegId};
use crate::fixed_point::{Exact, Rounding};

/// Which fdiff loop a design point runs, chosen when it is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum FdiffLoop {
    /// Both adders are accumulators ([`Adder::accumulate_shift`]: trunc or nearest rounding),
    /// with the shifts bringing W to N's grid and D to W's.
    Accumulate { kn: i32, kw: i32 },
    /// Both adders narrow, `even` rounding (narrow adders with trunc or nearest always
    /// accumulate, so this loop only ever sees `even`).
    NarrowEven,
    /// The general adders, in `i128`.
    Wide,
}

impl FdiffLoop {
    pub(super) fn plan(f: &Formats, add_nw: &Adder, add_wd: &Adder, rounding: Rounding) -> Self {
        match (
            add_nw.accumulate_shift(f[RegId::N]),
            add_wd.accumulate_shift(f[RegId::W]),
        ) {
            (Some(kn), Some(kw)) => FdiffLoop::Accumulate { kn, kw },
            _ if add_nw.is_narrow() && add_wd.is_narrow() => {
                debug_assert_eq!(rounding, Rounding::Even);
                FdiffLoop::NarrowEven
            }
            _ => FdiffLoop::Wide,
        }
    }
}

/// W to N's grid in the accumulating loop: a left shift, or a right shift rounded by trunc
/// (floor) or nearest (half up), as `Adder::on_dst_grid`.
const LEFT: u8 = 0;
const FLOOR: u8 = 1;
const HALF_UP: u8 = 2;

/// The fdiff loop's registers N, W, D in `i64` (the narrow loops' locals).
#[derive(Clone, Copy, Debug)]
pub(super) struct Lanes {
    pub n: [i64; 3],
    pub w: [i64; 3],
    pub d: [i64; 3],
}

impl Lanes {
    fn of(it: &IterRegs) -> Lanes {
        Lanes {
            n: it.n.map(|x| x as i64),
            w: it.w.map(|x| x as i64),
            d: it.d.map(|x| x as i64),
        }
    }
}

impl Datapath {
    /// Load the shadow bank into the iteration stage and compute pixel 0.
    #[inline]
    pub fn load(&self, s: &SetupRegs) -> IterRegs {
        let mut it = IterRegs {
            span: s.span,
            len: s.len,
            i: 0,
            g: s.g,
            p: s.p,
            q: s.q,
            dt: s.dt,
            w: s.w0,
            d: s.d,
            n: [0; 3],
            dl: s.dl,
            l: [0; 3],
            ny: Default::default(),
            ny_out: 0,
            cos: s.rec.cos,
            ra: [0; 3],
            rb: [0; 3],
            ovf: s.ovf,
        };
        let cycle = self.pixel_cycle(0);
        match self.config().method {
            Method::Quadratic => {}
            Method::Nlerp => {
                self.nlerp_load(&mut it, s, cycle);
                return it;
            }
            Method::Recurrence => {
                self.recurrence_load(&mut it, s, cycle);
                return it;
            }
        }
        match self.config().iter {
            IterMethod::Fdiff => {
                for c in 0..3 {
                    it.n[c] = self.q(RegId::N, self.ex(RegId::Q, it.q[c]), &mut it.ovf, cycle);
                }
            }
            IterMethod::Horner => self.horner_pixel(&mut it, cycle),
        }
        it
    }

    /// Step to the next pixel (the caller ensures `i + 1 < len`): one clock edge of the
    /// iteration stage.
    #[inline]
    pub fn advance(&self, it: &mut IterRegs) {
        self.advance_by(it, 1, |_| {});
    }

    /// Step `steps` pixels (the caller ensures `i + steps < len`), handing each new N to
    /// `emit`. The cycle driver steps one edge at a time, the batch driver a whole span; both
    /// run this code. The loop keeps the registers in locals and accounts overflows only when
    /// one happens.
    #[inline]
    pub fn advance_by(&self, it: &mut IterRegs, steps: u32, mut emit: impl FnMut(&Vec3Raw)) {
        match self.config().method {
            Method::Quadratic => {}
            Method::Nlerp => return self.nlerp_advance(it, steps, emit),
            Method::Recurrence => return self.recurrence_advance(it, steps, emit),
        }
        match self.config().iter {
            IterMethod::Fdiff if self.fdiff != FdiffLoop::Wide => {
                let mut l = Lanes::of(it);
                self.fdiff_lanes(&mut l, &mut it.i, &mut it.ovf, steps, emit);
                it.n = l.n.map(|x| x as i128);
                it.w = l.w.map(|x| x as i128);
            }
            IterMethod::Fdiff => {
                for _ in 0..steps {
                    it.i += 1;
                    let (mut on, mut ow) = ([false; 3], [false; 3]);
                    for c in 0..3 {
                        // N takes this pixel's W; W then moves on by D (same edge).
                        it.n[c] = self.add_nw.add(it.n[c], it.w[c], &mut on[c]);
                        it.w[c] = self.add_wd.add(it.w[c], it.d[c], &mut ow[c]);
                    }
                    self.note_fdiff_overflows(&mut it.ovf, it.i, on, ow);
                    emit(&it.n);
                }
            }
            IterMethod::Horner => {
                for _ in 0..steps {
                    it.i += 1;
                    let cycle = self.pixel_cycle(it.i);
                    self.horner_pixel(it, cycle);
                    emit(&it.n);
                }
            }
        }
    }

    /// The fdiff loop in `i64` lanes (every adder narrow), as [`FdiffLoop`] planned it.
    #[inline(always)]
    pub(super) fn fdiff_lanes(
        &self,
        l: &mut Lanes,
        i: &mut u32,
        ovf: &mut SpanOverflow,
        steps: u32,
        emit: impl FnMut(&Vec3Raw),
    ) {
        match self.fdiff {
            FdiffLoop::Accumulate { kn, kw } => {
                self.fdiff_accumulate((kn, kw), l, i, ovf, steps, emit)
            }
            FdiffLoop::NarrowEven => self.fdiff_narrow_even(l, i, ovf, steps, emit),
            FdiffLoop::Wide => unreachable!("the wide loop has no i64 lanes"),
        }
    }

    /// The fdiff loop with N, W, D in `i64` locals (every adder narrow) for `even` rounding,
    /// whose ties depend on the sum's parity and so do not split into accumulations: the same
    /// additions as the general loop above, bit for bit (tested).
    #[inline(always)]
    fn fdiff_narrow_even(
        &self,
        l: &mut Lanes,
        i: &mut u32,
        ovf: &mut SpanOverflow,
        steps: u32,
        mut emit: impl FnMut(&Vec3Raw),
    ) {
        let (add_nw, add_wd) = (self.add_nw, self.add_wd);
        let (mut n, mut w, d) = (l.n, l.w, l.d);
        for _ in 0..steps {
            *i += 1;
            let (mut n1, mut w1) = ([0i64; 3], [0i64; 3]);
            let mut fits = true;
            for c in 0..3 {
                let (nq, nok) = add_nw.sum_narrow::<EVEN>(n[c], w[c]);
                let (wq, wok) = add_wd.sum_narrow::<EVEN>(w[c], d[c]);
                n1[c] = nq;
                w1[c] = wq;
                fits &= nok & wok;
            }
            if !fits {
                // the rare pixel that overflows: wrap or saturate, and count, one by one
                let (mut on, mut ow) = ([false; 3], [false; 3]);
                for c in 0..3 {
                    n1[c] = add_nw.add_narrow::<EVEN>(n[c], w[c], &mut on[c]);
                    w1[c] = add_wd.add_narrow::<EVEN>(w[c], d[c], &mut ow[c]);
                }
                self.note_fdiff_overflows(ovf, *i, on, ow);
            }
            n = n1;
            w = w1;
            emit(&n.map(|x| x as i128));
        }
        l.n = n;
        l.w = w;
    }

    /// The fdiff loop as two accumulations, for trunc and nearest rounding: D is brought to
    /// W's grid once per call (q(W + D) = W + q(D) when W has no bits below its own LSB), W to
    /// N's grid per pixel, and a pixel whose sums leave a range is redone by the adders
    /// (wrap or saturate, and count). Bit for bit the loops above (tested).
    #[inline(always)]
    fn fdiff_accumulate(
        &self,
        (kn, kw): (i32, i32),
        l: &mut Lanes,
        i: &mut u32,
        ovf: &mut SpanOverflow,
        steps: u32,
        emit: impl FnMut(&Vec3Raw),
    ) {
        // W to N's grid is the loop's one shift: its direction and rounding as constants
        match (kn >= 0, self.rounding) {
            (true, _) => self.accumulate::<LEFT>(kn, kw, l, i, ovf, steps, emit),
            (false, Rounding::Trunc) => self.accumulate::<FLOOR>(kn, kw, l, i, ovf, steps, emit),
            (false, _) => self.accumulate::<HALF_UP>(kn, kw, l, i, ovf, steps, emit),
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn accumulate<const K: u8>(
        &self,
        kn: i32,
        kw: i32,
        l: &mut Lanes,
        i: &mut u32,
        ovf: &mut SpanOverflow,
        steps: u32,
        mut emit: impl FnMut(&Vec3Raw),
    ) {
        let (add_nw, add_wd) = (self.add_nw, self.add_wd);
        let ((nmin, nmax), (wmin, wmax)) = (add_nw.range(), add_wd.range());
        // x in [min, max] as one unsigned comparison
        let (nspan, wspan) = ((nmax - nmin) as u64, (wmax - wmin) as u64);
        let k = kn.unsigned_abs();
        let to_n = |x: i64| match K {
            LEFT => x << k,
            FLOOR => x >> k,
            _ => (x >> k) + ((x >> (k - 1)) & 1),
        };
        let (mut n, mut w, d) = (l.n, l.w, l.d);
        let dq = d.map(|x| add_wd.on_dst_grid(x, kw));
        let mut at = *i;
        if (0..3).all(|c| self.stays_in_range::<K>(k, n[c], w[c], dq[c], steps)) {
            // no pixel of this span can overflow: the sums alone
            for _ in 0..steps {
                for c in 0..3 {
                    n[c] += to_n(w[c]);
                    w[c] += dq[c];
                }
                emit(&n.map(|x| x as i128));
            }
            *i += steps;
            l.n = n;
            l.w = w;
            return;
        }
        for _ in 0..steps {
            at += 1;
            let wn = [to_n(w[0]), to_n(w[1]), to_n(w[2])];
            let mut out = false;
            for c in 0..3 {
                // in place; the deltas let a pixel that overflows be redone from the old values
                n[c] += wn[c];
                w[c] += dq[c];
                out |= (n[c].wrapping_sub(nmin) as u64 > nspan)
                    | (w[c].wrapping_sub(wmin) as u64 > wspan);
            }
            if out {
                let (mut on, mut ow) = ([false; 3], [false; 3]);
                for c in 0..3 {
                    let (n0, w0) = (n[c] - wn[c], w[c] - dq[c]);
                    n[c] = add_nw.add(n0 as i128, w0 as i128, &mut on[c]) as i64;
                    w[c] = add_wd.add(w0 as i128, d[c] as i128, &mut ow[c]) as i64;
                }
                self.note_fdiff_overflows(ovf, at, on, ow);
            }
            emit(&n.map(|x| x as i128));
        }
        *i = at;
        l.n = n;
        l.w = w;
    }

    /// Whether every N and W of the next `steps` pixels of the accumulating loop stays in its
    /// format's range, decided before the loop (one component, a cheap sufficient test). W
    /// moves linearly from `w` (in range: a register) to `w + steps·dq`, so it stays in range
    /// if its last value does, and every `|w_j|` is at most the larger end. N moves by
    /// `to_n(w_j)` per pixel, at most that bound on N's grid (plus 1 for a rounded right
    /// shift), so it stays within `steps` such moves of `n`. `false` where unsure: the loop
    /// then checks each pixel.
    #[inline(always)]
    fn stays_in_range<const K: u8>(&self, k: u32, n: i64, w: i64, dq: i64, steps: u32) -> bool {
        let ((nmin, nmax), (wmin, wmax)) = (self.add_nw.range(), self.add_wd.range());
        let wl = w as i128 + steps as i128 * dq as i128;
        if wl < wmin as i128 || wl > wmax as i128 {
            return false;
        }
        let m = (w as i128).abs().max(wl.abs());
        let step = match K {
            LEFT if k <= 40 => m << k,
            LEFT => return false,
            _ => (m >> k) + 1,
        };
        let reach = step.saturating_mul(steps as i128);
        n as i128 - reach >= nmin as i128 && n as i128 + reach <= nmax as i128
    }

    /// A pixel's overflows (the rare case: out of the loops' way).
    #[cold]
    #[inline(never)]
    fn note_fdiff_overflows(&self, ovf: &mut SpanOverflow, i: u32, on: [bool; 3], ow: [bool; 3]) {
        let cycle = self.pixel_cycle(i);
        for c in 0..3 {
            ovf.note(RegId::N, cycle, on[c]);
            ovf.note(RegId::W, cycle, ow[c]);
        }
    }

    /// t = q_t(i·dt); A = q_A(G·t + P); N = q_N(A·t + Q).
    #[inline]
    fn horner_pixel(&self, it: &mut IterRegs, cycle: u32) {
        let t_exact = mul(Exact::new(it.i as i128, 0), self.ex(RegId::Dt, it.dt));
        let t = self.ex(RegId::T, self.q(RegId::T, t_exact, &mut it.ovf, cycle));
        for c in 0..3 {
            let a = add(
                mul(self.ex(RegId::G, it.g[c]), t),
                self.ex(RegId::P, it.p[c]),
            );
            let a = self.ex(RegId::A, self.q(RegId::A, a, &mut it.ovf, cycle));
            let n = add(mul(a, t), self.ex(RegId::Q, it.q[c]));
            it.n[c] = self.q(RegId::N, n, &mut it.ovf, cycle);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{FdiffLoop, FLOOR, HALF_UP, LEFT};
    use crate::config::{DatapathConfig, RegId};
    use crate::fixed_point::{Format, Rounding};
    use crate::Datapath;
    use proptest::prelude::*;

    /// `x` reduced into `lo ..= hi`.
    fn into(x: i64, lo: i64, hi: i64) -> i64 {
        lo + (x as i128).rem_euclid((hi - lo) as i128 + 1) as i64
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(5000))]

        /// Where the test before the loop says a span stays in range, no pixel of it leaves
        /// the range (N and W near their edges, W and D of any size, both shift directions).
        #[test]
        fn the_span_range_test_is_sound(
            frac in 4u32..=24,
            nearest in any::<bool>(),
            (dn, dw, fw) in (-4i32..=2, -4i32..=2, -3i32..=3),
            raw in prop::collection::vec(any::<i64>(), 3),
            (wscale, dscale) in (0u32..40, 0u32..60),
            steps in 1u32..300,
            edge in any::<bool>(),
        ) {
            let mut cfg = DatapathConfig::from_frac(frac, None, None, 256).unwrap();
            cfg.rounding = if nearest { Rounding::Nearest } else { Rounding::Trunc };
            let f = cfg.formats;
            let n = f[RegId::N];
            let w = f[RegId::W];
            cfg.formats.set(RegId::N, Format::signed((n.width() as i32 + dn) as u32, n.frac()));
            cfg.formats.set(RegId::W, Format::signed((w.width() as i32 + dw) as u32, w.frac() + fw));
            let dp = Datapath::new(cfg).unwrap();
            let FdiffLoop::Accumulate { kn, kw } = dp.fdiff else {
                panic!("trunc and nearest accumulate")
            };
            let ((nmin, nmax), (wmin, wmax)) = (dp.add_nw.range(), dp.add_wd.range());
            let dfmt = dp.format(RegId::D);
            let k = kn.unsigned_abs();
            let (n0, w0, d) = if edge {
                // N a few moves from an edge, W of a few N LSBs, D tiny: where the rounded
                // terms decide
                let room = into(raw[0], 0, 2 * steps as i64);
                let n0 = if raw[0] & 1 == 0 { nmax - room } else { nmin + room };
                let lsb = if kn >= 0 { 1 } else { 1i64 << k };
                (n0, into(raw[1], -3 * lsb, 3 * lsb), into(raw[2], -2, 2))
            } else {
                let n0 = into(raw[0], nmin, nmax);
                let w0 = into(raw[1], wmin >> wscale.min(62), wmax >> wscale.min(62));
                let (dmin, dmax) = (dfmt.min_raw() as i64, dfmt.max_raw() as i64);
                (n0, w0, into(raw[2], dmin >> dscale, dmax >> dscale))
            };
            let dq = dp.add_wd.on_dst_grid(d, kw);
            let (ok, to_n): (bool, &dyn Fn(i64) -> i64) = match (kn >= 0, dp.rounding) {
                (true, _) => (dp.stays_in_range::<LEFT>(k, n0, w0, dq, steps), &|x| x << k),
                (false, Rounding::Trunc) => (dp.stays_in_range::<FLOOR>(k, n0, w0, dq, steps), &|x| x >> k),
                _ => (dp.stays_in_range::<HALF_UP>(k, n0, w0, dq, steps), &|x| (x >> k) + ((x >> (k - 1)) & 1)),
            };
            if ok {
                let (mut n, mut w) = (n0 as i128, w0 as i128);
                for _ in 0..steps {
                    n += to_n(w as i64) as i128;
                    w += dq as i128;
                    prop_assert!((nmin as i128..=nmax as i128).contains(&n), "N {n} leaves {nmin}..={nmax}");
                    prop_assert!((wmin as i128..=wmax as i128).contains(&w), "W {w} leaves {wmin}..={wmax}");
                }
            }
        }
    }
}
