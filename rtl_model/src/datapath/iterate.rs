//! The iteration stage: loading a span's coefficients and stepping one pixel. Shared by both
//! drivers.

use super::adder::EVEN;
use super::{add, mul, Datapath, IterRegs, SetupRegs, Vec3Raw};
use crate::config::{IterMethod, Method, RegId};
use crate::fixed_point::{Exact, Rounding};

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
            // Narrow adders with trunc or nearest rounding are always accumulators, so the
            // loop below them only ever sees `even`.
            IterMethod::Fdiff if self.fdiff_accumulates() => self.fdiff_accumulate(it, steps, emit),
            IterMethod::Fdiff if self.add_nw.is_narrow() && self.add_wd.is_narrow() => {
                debug_assert_eq!(self.config().rounding, Rounding::Even);
                self.fdiff_narrow_even(it, steps, emit)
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
                    self.note_fdiff_overflows(it, on, ow);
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

    /// The fdiff loop with N, W, D in `i64` locals (every adder narrow) for `even` rounding,
    /// whose ties depend on the sum's parity and so do not split into accumulations: the same
    /// additions as the general loop above, bit for bit (tested).
    #[inline]
    fn fdiff_narrow_even(&self, it: &mut IterRegs, steps: u32, mut emit: impl FnMut(&Vec3Raw)) {
        let (add_nw, add_wd) = (self.add_nw, self.add_wd);
        let mut n = it.n.map(|x| x as i64);
        let mut w = it.w.map(|x| x as i64);
        let d = it.d.map(|x| x as i64);
        for _ in 0..steps {
            it.i += 1;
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
                self.note_fdiff_overflows(it, on, ow);
            }
            n = n1;
            w = w1;
            emit(&n.map(|x| x as i128));
        }
        it.n = n.map(|x| x as i128);
        it.w = w.map(|x| x as i128);
    }

    /// Whether both adders are accumulators in the sense of `Adder::accumulate_shift`.
    fn fdiff_accumulates(&self) -> bool {
        let f = &self.config().formats;
        self.add_nw.accumulate_shift(f[RegId::N]).is_some()
            && self.add_wd.accumulate_shift(f[RegId::W]).is_some()
    }

    /// The fdiff loop as two accumulations, for trunc and nearest rounding: D is brought to
    /// W's grid once per call (q(W + D) = W + q(D) when W has no bits below its own LSB), W to
    /// N's grid per pixel, and a pixel whose sums leave a range is redone by the adders
    /// (wrap or saturate, and count). Bit for bit the loops above (tested).
    #[inline]
    fn fdiff_accumulate(&self, it: &mut IterRegs, steps: u32, mut emit: impl FnMut(&Vec3Raw)) {
        let f = &self.config().formats;
        let (add_nw, add_wd) = (self.add_nw, self.add_wd);
        let kn = add_nw.accumulate_shift(f[RegId::N]).expect("checked");
        let kw = add_wd.accumulate_shift(f[RegId::W]).expect("checked");
        let ((nmin, nmax), (wmin, wmax)) = (add_nw.range(), add_wd.range());
        let mut n = it.n.map(|x| x as i64);
        let mut w = it.w.map(|x| x as i64);
        let d = it.d.map(|x| x as i64);
        let dq = d.map(|x| add_wd.on_dst_grid(x, kw));
        for _ in 0..steps {
            it.i += 1;
            let mut fits = true;
            let mut wn = [0i64; 3];
            for c in 0..3 {
                // in place; the deltas let a pixel that overflows be redone from the old values
                wn[c] = add_nw.on_dst_grid(w[c], kn);
                n[c] += wn[c];
                w[c] += dq[c];
                fits &= (n[c] >= nmin) & (n[c] <= nmax) & (w[c] >= wmin) & (w[c] <= wmax);
            }
            if !fits {
                let (mut on, mut ow) = ([false; 3], [false; 3]);
                for c in 0..3 {
                    let (n0, w0) = (n[c] - wn[c], w[c] - dq[c]);
                    n[c] = add_nw.add(n0 as i128, w0 as i128, &mut on[c]) as i64;
                    w[c] = add_wd.add(w0 as i128, d[c] as i128, &mut ow[c]) as i64;
                }
                self.note_fdiff_overflows(it, on, ow);
            }
            emit(&n.map(|x| x as i128));
        }
        it.n = n.map(|x| x as i128);
        it.w = w.map(|x| x as i128);
    }

    #[inline]
    fn note_fdiff_overflows(&self, it: &mut IterRegs, on: [bool; 3], ow: [bool; 3]) {
        let cycle = self.pixel_cycle(it.i);
        for c in 0..3 {
            it.ovf.note(RegId::N, cycle, on[c]);
            it.ovf.note(RegId::W, cycle, ow[c]);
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
