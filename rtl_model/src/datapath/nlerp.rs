//! nlerp, the conventional Phong hardware: the end normals interpolated linearly by an adder
//! per component, then normalised per pixel by a reciprocal square root.
//!
//! # Setup (2 clocks)
//! 1. `dt = ROM(len)` (the quadratic's reciprocal ROM).
//! 2. `Dl = q_Dl((Np − Nl)·dt)` (the exact difference times dt, one rounding).
//!
//! # Iteration (one pixel per clock)
//! Pixel 0 loads `L = q_L(Nl)`; pixel i + 1 is `L = q_L(L + Dl)`. Every pixel then forms, as
//! wires with their own rounding, `m = q_m(L.x² + L.y² + L.z²)` (one rounding for the sum),
//! `ny = rsqrt(m)` and `N = q_N(L·ny)` per component. `m <= 0` (L = 0: antiparallel normals at
//! the middle) has no normal: `ny` takes its largest value and the overflow is counted.
//! The setup latency is 2 clocks; the per-pixel normalisation is modelled as combinational
//! (hardware would pipeline it, a fixed delay of every pixel that changes no bit).

use super::{add, mul, Datapath, IterRegs, SetupRegs, SetupStep, Vec3Raw};
use crate::config::RegId;
use crate::fixed_point::Exact;

pub(super) fn schedule() -> Vec<SetupStep> {
    vec![SetupStep::NlerpDt, SetupStep::NlerpDelta]
}

impl Datapath {
    pub(super) fn nlerp_setup(&self, step: SetupStep, s: &mut SetupRegs, cycle: u32) {
        match step {
            SetupStep::NlerpDt => self.dt_rom_step(s, cycle),
            _ => {
                let dt = self.ex(RegId::Dt, s.dt);
                for c in 0..3 {
                    let diff = super::sub(self.ex(RegId::In, s.np[c]), self.ex(RegId::In, s.nl[c]));
                    s.dl[c] = self.q(RegId::Dl, mul(diff, dt), &mut s.ovf, cycle);
                }
            }
        }
    }

    pub(super) fn nlerp_load(&self, it: &mut IterRegs, s: &SetupRegs, cycle: u32) {
        for c in 0..3 {
            it.l[c] = self.q(RegId::Lerp, self.ex(RegId::In, s.nl[c]), &mut it.ovf, cycle);
        }
        self.nlerp_normalise(it, cycle);
    }

    pub(super) fn nlerp_advance(
        &self,
        it: &mut IterRegs,
        steps: u32,
        mut emit: impl FnMut(&Vec3Raw),
    ) {
        for _ in 0..steps {
            it.i += 1;
            let cycle = self.pixel_cycle(it.i);
            for c in 0..3 {
                let e = add(self.ex(RegId::Lerp, it.l[c]), self.ex(RegId::Dl, it.dl[c]));
                it.l[c] = self.q(RegId::Lerp, e, &mut it.ovf, cycle);
            }
            self.nlerp_normalise(it, cycle);
            emit(&it.n);
        }
    }

    /// m = q_m(|L|²); ny = rsqrt(m); N = q_N(L·ny).
    fn nlerp_normalise(&self, it: &mut IterRegs, cycle: u32) {
        let mut m = Exact::new(0, 0);
        for c in 0..3 {
            let l = self.ex(RegId::Lerp, it.l[c]);
            m = add(m, mul(l, l));
        }
        let m = self.ex(RegId::Mag2, self.q(RegId::Mag2, m, &mut it.ovf, cycle));
        let ny = match self.rsqrt(RegId::Ny, m, &mut it.ovf, cycle) {
            Some(y) => y,
            None => {
                it.ovf.record(RegId::Ny, cycle);
                self.format(RegId::Ny).max_raw()
            }
        };
        let ny = self.ex(RegId::Ny, ny);
        for c in 0..3 {
            let e = mul(self.ex(RegId::Lerp, it.l[c]), ny);
            it.n[c] = self.q(RegId::N, e, &mut it.ovf, cycle);
        }
    }
}
