//! The iteration stage: loading a span's coefficients and stepping one pixel. Shared by both
//! drivers.

use super::{add, mul, Datapath, IterRegs, SetupRegs};
use crate::config::{IterMethod, RegId};
use crate::fixed_point::Exact;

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
            ovf: s.ovf,
        };
        let cycle = self.pixel_cycle(0);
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

    /// Step to the next pixel (the caller ensures `i + 1 < len`).
    #[inline]
    pub fn advance(&self, it: &mut IterRegs) {
        it.i += 1;
        let cycle = self.pixel_cycle(it.i);
        match self.config().iter {
            IterMethod::Fdiff => {
                for c in 0..3 {
                    let n = add(self.ex(RegId::N, it.n[c]), self.ex(RegId::W, it.w[c]));
                    let w = add(self.ex(RegId::W, it.w[c]), self.ex(RegId::D, it.d[c]));
                    it.n[c] = self.q(RegId::N, n, &mut it.ovf, cycle);
                    it.w[c] = self.q(RegId::W, w, &mut it.ovf, cycle);
                }
            }
            IterMethod::Horner => self.horner_pixel(it, cycle),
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
