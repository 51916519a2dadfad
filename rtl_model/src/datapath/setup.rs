//! The setup stage's steps: one function per clock, shared by both drivers.

use super::{add, mul, sub, Datapath, SetupRegs, SetupStep, SpanOverflow};
use crate::config::RegId;
use crate::fixed_point::{reciprocal_raw, Exact, Fx};

impl Datapath {
    /// Run setup step number `k` (0-based, at span cycle k + 1) on the setup registers.
    pub fn setup_step(&self, k: usize, s: &mut SetupRegs) {
        let cycle = k as u32 + 1;
        match self.schedule()[k] {
            SetupStep::Prep => self.prep(s, cycle),
            step @ (SetupStep::NlerpDt | SetupStep::NlerpDelta) => self.nlerp_setup(step, s, cycle),
            step @ (SetupStep::RecPrep
            | SetupStep::RecSin2
            | SetupStep::RecIsin(_)
            | SetupStep::RecSinp
            | SetupStep::Vector(_)
            | SetupStep::RecTheta
            | SetupStep::Rotate(_)
            | SetupStep::RecCosSin
            | SetupStep::RecK
            | SetupStep::RecN1) => self.recurrence_setup(step, s, cycle),
            SetupStep::H(j) => self.h_step(j, s, cycle),
            SetupStep::G => {
                let four_h = self.ex(RegId::H, s.h).scale_pow2(2);
                let k2 = sub(Exact::new(2, 0), four_h);
                for c in 0..3 {
                    let e = mul(k2, self.ex(RegId::S, s.s[c]));
                    s.g[c] = self.q(RegId::G, e, &mut s.ovf, cycle);
                }
            }
            SetupStep::PQ => {
                for c in 0..3 {
                    let diff = sub(self.ex(RegId::In, s.np[c]), self.ex(RegId::In, s.nl[c]));
                    let e = sub(diff, self.ex(RegId::G, s.g[c]));
                    s.p[c] = self.q(RegId::P, e, &mut s.ovf, cycle);
                    s.q[c] = self.q(RegId::Q, self.ex(RegId::In, s.nl[c]), &mut s.ovf, cycle);
                }
            }
            SetupStep::Diff => {
                let dt = self.ex(RegId::Dt, s.dt);
                for c in 0..3 {
                    let gdt = mul(self.ex(RegId::G, s.g[c]), dt);
                    let w0 = mul(add(gdt, self.ex(RegId::P, s.p[c])), dt);
                    s.w0[c] = self.q(RegId::W, w0, &mut s.ovf, cycle);
                    let d = mul(gdt, dt).scale_pow2(1);
                    s.d[c] = self.q(RegId::D, d, &mut s.ovf, cycle);
                }
            }
        }
    }

    fn prep(&self, s: &mut SetupRegs, cycle: u32) {
        self.dot_r(s, cycle);
        for c in 0..3 {
            let e = add(self.ex(RegId::In, s.nl[c]), self.ex(RegId::In, s.np[c]));
            s.s[c] = self.q(RegId::S, e, &mut s.ovf, cycle);
        }
        self.dt_rom_step(s, cycle);
    }

    /// r = q_r(Nl·Np), one rounding for the whole dot product.
    pub(super) fn dot_r(&self, s: &mut SetupRegs, cycle: u32) {
        let mut dot = Exact::new(0, 0);
        for c in 0..3 {
            let p = mul(self.ex(RegId::In, s.nl[c]), self.ex(RegId::In, s.np[c]));
            dot = add(dot, p);
        }
        s.r = self.q(RegId::R, dot, &mut s.ovf, cycle);
    }

    /// dt = ROM(len): 1/(len − 1) rounded into dt, 0 for len 1.
    pub(super) fn dt_rom_step(&self, s: &mut SetupRegs, cycle: u32) {
        s.dt = if s.len >= 2 {
            let (raw, o) = reciprocal_raw(
                (s.len - 1) as u64,
                self.format(RegId::Dt),
                self.config().rounding,
                self.config().overflow,
            );
            s.ovf.note(RegId::Dt, cycle, o);
            raw
        } else {
            0
        };
    }

    fn h_step(&self, j: usize, s: &mut SetupRegs, cycle: u32) {
        if let Some(unit) = self.rsqrt_unit() {
            if j == 0 {
                // x = 2(1 + r) = 2 + 2r: exact (an add and a shift)
                let x = add(Exact::new(2, 0), self.ex(RegId::R, s.r).scale_pow2(1));
                unit.seed(x, &mut s.rs, &mut s.ovf, cycle);
            } else {
                unit.newton(&mut s.rs, &mut s.ovf, cycle);
            }
            if j == unit.spec().iters as usize {
                s.h = match unit.output(&s.rs) {
                    Some(y) => self.q(RegId::H, y, &mut s.ovf, cycle),
                    None => {
                        // +inf: the largest h under either overflow mode, counted
                        s.ovf.record(RegId::H, cycle);
                        self.format(RegId::H).max_raw()
                    }
                };
            }
            return;
        }
        let (coef, coef_overflows) = self.coefficients();
        if coef.is_empty() {
            s.h = self.exact_h(s, cycle);
            return;
        }
        let n = coef.len() - 1;
        if j == 0 {
            for _ in 0..coef_overflows {
                s.ovf.record(RegId::Coef, cycle);
            }
        }
        let acc = if j == 0 {
            self.ex(RegId::Coef, coef[n])
        } else {
            self.ex(RegId::H, s.h)
        };
        s.h = self.horner_step(acc, s.r, coef[n - 1 - j], &mut s.ovf, cycle);
    }

    /// One Horner step of h: `q_h(acc·r + c)`.
    fn horner_step(
        &self,
        acc: Exact,
        r: i128,
        c: i128,
        ovf: &mut SpanOverflow,
        cycle: u32,
    ) -> i128 {
        let e = add(mul(acc, self.ex(RegId::R, r)), self.ex(RegId::Coef, c));
        self.q(RegId::H, e, ovf, cycle)
    }

    /// h of the r word `r` by this design's h steps, with the coefficient words `coef`
    /// (ascending powers, raw in `coef`, at least two) in place of its own: the setup stage's
    /// h for that r, and whether a step overflowed h. The fit of h ([`crate::fit`]) searches
    /// coefficient words with it, so that what it reports is what the datapath computes.
    pub fn horner_h(&self, coef: &[i128], r: i128) -> (i128, bool) {
        let n = coef.len() - 1;
        let mut ovf = SpanOverflow::default();
        let mut h = 0;
        for j in 0..n {
            let acc = if j == 0 {
                self.ex(RegId::Coef, coef[n])
            } else {
                self.ex(RegId::H, h)
            };
            h = self.horner_step(acc, r, coef[n - 1 - j], &mut ovf, 1);
        }
        (h, ovf.total() > 0)
    }

    /// The ideal h of r's exact value, in f64 (correctly rounded sqrt and divide), then rounded.
    pub(super) fn exact_h(&self, s: &mut SetupRegs, cycle: u32) -> i128 {
        self.exact_h_of(s.r, &mut s.ovf, cycle)
    }

    /// [`exact_h`](Self::exact_h) of a raw r (shared with the `i64` setup paths).
    pub(super) fn exact_h_of(&self, r: i128, ovf: &mut SpanOverflow, cycle: u32) -> i128 {
        let fmt = self.format(RegId::H);
        let r = self.ex(RegId::R, r).to_f64();
        let ideal = 1.0 / (2.0 * (1.0 + r)).sqrt();
        match Fx::from_f64_rounded(ideal, fmt, self.config().rounding, self.config().overflow) {
            Ok((x, o)) if ideal > 0.0 => {
                ovf.note(RegId::H, cycle, o);
                x.raw()
            }
            _ => {
                ovf.record(RegId::H, cycle);
                fmt.max_raw()
            }
        }
    }
}
