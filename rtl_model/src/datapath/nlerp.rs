//! nlerp, the conventional Phong hardware: the end normals interpolated linearly by an adder
//! per component, then normalised per pixel by a reciprocal square root.
//!
//! # Setup (2 clocks)
//! 1. `dt = ROM(len)` (the quadratic's reciprocal ROM).
//! 2. `Dl = q_Dl((Np − Nl)·dt)` (the exact difference times dt, one rounding).
//!
//! # Iteration (one pixel per clock)
//! Pixel 0 loads `L = q_L(Nl)`; pixel i + 1 is `L = q_L(L + Dl)`. Every pixel then normalises
//! L by the per-pixel rsqrt unit ([`crate::units::rsqrt`] with rows `ny_*`, `S,I` from
//! `--rsqrt`), as wires with their own rounding:
//! 1. `ny_x = q_ny_x(L.x² + L.y² + L.z²)` (the unit's input: one rounding for the sum);
//! 2. the unit: normalise ny_x to m in [1, 4) by an even shift (2j), `ny_y0 = ROM[top S bits of
//!    m]`, `ny_y = q(ny_y0)`, then I unrolled Newton stages, each `ny_y2 = q(y·y)`,
//!    `ny_xy2 = q(m·ny_y2)`, `ny_y = q((3 − ny_xy2)·y/2)`;
//! 3. `ny = q_ny(ny_y·2^-j)` (≈ 1/|L|), and `N = q_N(L·ny)` per component.
//!
//! `ny_x <= 0` (L = 0: antiparallel normals at the middle, or |L|² below ny_x's LSB) has no
//! normal: the unit counts an `ny_x` overflow, `ny` takes its largest value with an `ny`
//! overflow, and N = q_N(L·ny) (0 for L = 0). Values of ny_x beyond its range saturate or wrap
//! and are counted, as everywhere.
//!
//! The setup latency is 2 clocks. The per-pixel unit is modelled as combinational: pixel i's N
//! is formed from its L on the same clock (hardware would pipeline it, a fixed delay of every
//! pixel that changes no bit).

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

    /// The per-pixel unit on |L|² (into `ny_*`), ny = q_ny(its output); N = q_N(L·ny).
    fn nlerp_normalise(&self, it: &mut IterRegs, cycle: u32) {
        let mut m = Exact::new(0, 0);
        for c in 0..3 {
            let l = self.ex(RegId::Lerp, it.l[c]);
            m = add(m, mul(l, l));
        }
        let unit = self
            .pixel_rsqrt_unit()
            .expect("an nlerp design point has its per-pixel rsqrt unit");
        it.ny_out = match unit.eval(m, &mut it.ny, &mut it.ovf, cycle) {
            Some(y) => self.q(RegId::Ny, y, &mut it.ovf, cycle),
            None => {
                // +inf: the largest ny under either overflow mode, counted
                it.ovf.record(RegId::Ny, cycle);
                self.format(RegId::Ny).max_raw()
            }
        };
        let ny = self.ex(RegId::Ny, it.ny_out);
        for c in 0..3 {
            let e = mul(self.ex(RegId::Lerp, it.l[c]), ny);
            it.n[c] = self.q(RegId::N, e, &mut it.ovf, cycle);
        }
    }
}
