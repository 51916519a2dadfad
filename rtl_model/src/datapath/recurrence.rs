//! Slerp by the Chebyshev recurrence (Barrera, Hast, Bengtsson 2004): with θ = ψ/(len − 1),
//! N(k+1) = 2c·N(k) − N(k−1), c = cos θ, from N(0) = Nl and N(1) = c·Nl + sin θ·U, U the unit
//! vector of Np − r·Nl. Exact slerp up to rounding, one multiply per component per pixel.
//!
//! # Setup (9 + 2n + I clocks, n = CORDIC iterations, I = the rsqrt unit's Newton steps)
//! c and sin θ are computed as hardware would: ψ = atan2(sinψ, r) by a vectoring CORDIC,
//! θ = ψ·dt with the dt ROM, and (cos θ, sin θ) by a rotation CORDIC, each iteration one clock
//! with x, y, z rounded into `cx`, `cy`, `cz`. `n = frac(cz) + 1` (at most 120), so that the
//! last angle step, atan(2^-(n-1)), is below cz's LSB. The arctangent ROM holds atan(2^-i)
//! (evaluated in f64) rounded to nearest-even into cz, with π/2 for the quadrant step; the
//! rotation starts from 1/K_n = Π 1/sqrt(1 + 2^-2i), rounded to nearest-even into cx (cy when
//! pre-rotated). A ROM constant that overflows its format counts against that register in
//! every span, at the step that reads it.
//! 1. **prep**: `r = q_r(Nl·Np)` (one rounding), `dt = ROM(len)`.
//! 2. **sin2**: `sin2 = q_sin2(1 − r·r)`; `V = q_V(Np − r·Nl)` per component.
//! 3. **isin** (1 + I clocks): `isin = q_isin(1/sqrt(sin2))` by the setup stage's rsqrt unit
//!    ([`crate::units::rsqrt`], rows `rs_*`, `S,I` from `--rsqrt`), as for `rsqrt:S,I` h:
//!    clock 0 rounds `rs_x = q_rs_x(sin2)`, normalises it and reads the seed ROM; clocks
//!    1 ..= I are its Newton steps; clock I also writes `isin = q_isin(rs_y·2^-j)`.
//!    Where `sin2 <= 0` (parallel normals, or a rounded r beyond ±1: a zero detect on sin2's
//!    word) the unit's input is gated off: every `rs_*` register is cleared to 0, no overflow is
//!    counted, and `isin = 0` (no second direction is needed, since sin θ = 0 there too).
//!    Where sin2 > 0 but `rs_x` rounds to 0 (an `rs_x` narrower than sin2), the unit's result is
//!    +∞: it counts an `rs_x` overflow, and isin takes its largest value with an `isin`
//!    overflow.
//! 4. **sinp**: `sinp = q_sinp(sin2·isin)` (= sinψ). The vectoring CORDIC starts at
//!    `(x, y, z) = (q_cx(r), q_cy(sinp), 0)`, or, for r < 0 (ψ > 90°), pre-rotated by −90°:
//!    `(q_cx(sinp), q_cy(−r), π/2)`.
//! 5. **vector i** (i = 0 .. n−1): with d = +1 if y >= 0 else −1:
//!    `x = q_cx(x + d·y·2^-i)`, `y = q_cy(y − d·x·2^-i)`, `z = q_cz(z + d·atan_i)` (all from
//!    the values before the clock). z ends at ψ.
//! 6. **th**: `th = q_th(z·dt)` (θ; 0 for len 1). The rotation CORDIC starts at
//!    `(x, y, z) = (1/K, 0, q_cz(th))`, or where that z exceeds π/2, at `(0, 1/K, z − π/2)`.
//! 7. **rotate i** (i = 0 .. n−1): with d = +1 if z >= 0 else −1:
//!    `x = q_cx(x − d·y·2^-i)`, `y = q_cy(y + d·x·2^-i)`, `z = q_cz(z − d·atan_i)`.
//! 8. **cossin**: `cos = q_cos(x)`, `sin = q_sin(y)`.
//! 9. **k**: `k = q_k(sin·isin)` (sin θ / sin ψ: bounded where 1/sinψ is not, and V = sinψ·U,
//!    so k·V is sin θ·U without the error of a large 1/sinψ times a small noisy V).
//! 10. **N1**: `N1 = q_N1(cos·Nl + k·V)` per component (one rounding for the sum).
//!
//! # Iteration (one pixel per clock)
//! The state is two vectors in Rn's format: `ra` (pixel k) and `rb` (pixel k + 1). Loading
//! sets `ra = q_Rn(Nl)`, `rb = q_Rn(N1)`, c = cos; pixel k's output is `N = q_N(ra)`. Each
//! clock, `ra = rb` and, if pixel k + 2 exists, `rb = q_Rn(2c·rb − ra)` (the exact 2c·rb − ra,
//! one rounding; the last pixel's clock does not compute past the span).
//!
//! # Error growth and guard bits
//! A rounding error e in the state reaches pixel K as e·sin((K − k)θ)/sin θ, up to (K − k)·e,
//! so the state's errors add up to about K²/2 LSBs: Rn and N1 get `--guard-d` bits (twice W's,
//! 2·ceil(log2(max_len − 1))). An error δ in c changes pixel k by about k(k − 1)·δ, so cos,
//! and the CORDIC's x and y it comes from, get `--guard-d` bits too; θ and the angle z get
//! `--guard-w` (an angle error grows with k once).

use super::{add, mul, sub, Datapath, IterRegs, SetupRegs, SetupStep, Vec3Raw};
use crate::config::{DatapathConfig, Method, RegId};
use crate::fixed_point::{Exact, Fx, OverflowMode};
use crate::units::RsqrtRegs;

/// The most CORDIC iterations (keeps the setup's step counter in 8 bits).
pub const MAX_CORDIC_ITERS: u32 = 120;

/// The CORDIC's constants, raw in their registers' formats, with their overflow flags: what
/// the datapath reads and what the RTL emitter writes into its ROM (one source, so the two
/// cannot round a constant differently).
#[derive(Clone, Debug, Default)]
pub struct Cordic {
    pub iters: u32,
    /// atan(2^-i), raw in cz.
    pub atan: Vec<i128>,
    pub half_pi: i128,
    /// 1/K_n raw in cx and in cy.
    pub inv_gain_x: i128,
    pub inv_gain_y: i128,
    /// A ROM constant overflowed cz / cx / cy.
    pub ovf_z: bool,
    pub ovf_x: bool,
    pub ovf_y: bool,
}

/// CORDIC iterations of a design point (0 for other methods).
pub fn cordic_iters(cfg: &DatapathConfig) -> u32 {
    if cfg.method != Method::Recurrence {
        return 0;
    }
    (cfg.formats[RegId::Cz].frac() + 1).clamp(1, MAX_CORDIC_ITERS as i32) as u32
}

impl Cordic {
    pub fn new(cfg: &DatapathConfig) -> Cordic {
        let n = cordic_iters(cfg);
        if n == 0 {
            return Cordic::default();
        }
        let f = &cfg.formats;
        // ROM constants: nearest-even, the design's overflow mode (as the h coefficients)
        let rom = |v: f64, reg: RegId, o: OverflowMode| {
            let (x, ovf) = Fx::from_f64(v, f[reg], o).expect("finite constant");
            (x.raw(), ovf)
        };
        let mut ovf_z = false;
        let atan = (0..n)
            .map(|i| {
                let (raw, o) = rom((2f64).powi(-(i as i32)).atan(), RegId::Cz, cfg.overflow);
                ovf_z |= o;
                raw
            })
            .collect();
        let (half_pi, o) = rom(std::f64::consts::FRAC_PI_2, RegId::Cz, cfg.overflow);
        ovf_z |= o;
        let gain: f64 = (0..n)
            .map(|i| (1.0 + (2f64).powi(-2 * i as i32)).sqrt())
            .product();
        let (inv_gain_x, ovf_x) = rom(1.0 / gain, RegId::Cx, cfg.overflow);
        let (inv_gain_y, ovf_y) = rom(1.0 / gain, RegId::Cy, cfg.overflow);
        Cordic {
            iters: n,
            atan,
            half_pi,
            inv_gain_x,
            inv_gain_y,
            ovf_z,
            ovf_x,
            ovf_y,
        }
    }
}

pub(super) fn schedule(cfg: &DatapathConfig) -> Vec<SetupStep> {
    let n = cordic_iters(cfg);
    let iters = cfg.setup_rsqrt().map_or(0, |u| u.iters);
    let mut v = vec![SetupStep::RecPrep, SetupStep::RecSin2];
    v.extend((0..=iters).map(SetupStep::RecIsin));
    v.push(SetupStep::RecSinp);
    v.extend((0..n).map(SetupStep::Vector));
    v.push(SetupStep::RecTheta);
    v.extend((0..n).map(SetupStep::Rotate));
    v.extend([SetupStep::RecCosSin, SetupStep::RecK, SetupStep::RecN1]);
    v
}

impl Datapath {
    pub(super) fn recurrence_setup(&self, step: SetupStep, s: &mut SetupRegs, cycle: u32) {
        let cd = &self.cordic;
        match step {
            SetupStep::RecPrep => {
                self.dot_r(s, cycle);
                self.dt_rom_step(s, cycle);
            }
            SetupStep::RecSin2 => {
                let r = self.ex(RegId::R, s.r);
                let e = sub(Exact::new(1, 0), mul(r, r));
                s.rec.sin2 = self.q(RegId::Sin2, e, &mut s.ovf, cycle);
                for c in 0..3 {
                    let e = sub(
                        self.ex(RegId::In, s.np[c]),
                        mul(r, self.ex(RegId::In, s.nl[c])),
                    );
                    s.rec.v[c] = self.q(RegId::VecV, e, &mut s.ovf, cycle);
                }
            }
            SetupStep::RecIsin(j) => {
                let unit = self
                    .rsqrt_unit()
                    .expect("a recurrence design point has the setup rsqrt unit");
                let gated = s.rec.sin2 <= 0;
                if j == 0 {
                    if gated {
                        s.rs = RsqrtRegs::default();
                    } else {
                        unit.seed(
                            self.ex(RegId::Sin2, s.rec.sin2),
                            &mut s.rs,
                            &mut s.ovf,
                            cycle,
                        );
                    }
                } else if !gated {
                    unit.newton(&mut s.rs, &mut s.ovf, cycle);
                }
                if j == unit.spec().iters {
                    s.rec.isin = match (gated, unit.output(&s.rs)) {
                        (true, _) => 0,
                        (false, Some(y)) => self.q(RegId::Isin, y, &mut s.ovf, cycle),
                        (false, None) => {
                            // +inf: the largest isin under either overflow mode, counted
                            s.ovf.record(RegId::Isin, cycle);
                            self.format(RegId::Isin).max_raw()
                        }
                    };
                }
            }
            SetupStep::RecSinp => {
                let e = mul(
                    self.ex(RegId::Sin2, s.rec.sin2),
                    self.ex(RegId::Isin, s.rec.isin),
                );
                s.rec.sinp = self.q(RegId::Sinp, e, &mut s.ovf, cycle);
                let (r, sp) = (self.ex(RegId::R, s.r), self.ex(RegId::Sinp, s.rec.sinp));
                if s.r >= 0 {
                    s.rec.cx = self.q(RegId::Cx, r, &mut s.ovf, cycle);
                    s.rec.cy = self.q(RegId::Cy, sp, &mut s.ovf, cycle);
                    s.rec.cz = 0;
                } else {
                    s.rec.cx = self.q(RegId::Cx, sp, &mut s.ovf, cycle);
                    let neg_r = sub(Exact::new(0, 0), r);
                    s.rec.cy = self.q(RegId::Cy, neg_r, &mut s.ovf, cycle);
                    s.ovf.note(RegId::Cz, cycle, cd.ovf_z);
                    s.rec.cz = cd.half_pi;
                }
            }
            SetupStep::Vector(i) => {
                // rotate (x, y) towards the x axis, accumulating the angle
                let d = if s.rec.cy >= 0 { 1 } else { -1 };
                self.cordic_step(i, d, -d, s, cycle);
            }
            SetupStep::RecTheta => {
                let e = mul(self.ex(RegId::Cz, s.rec.cz), self.ex(RegId::Dt, s.dt));
                s.rec.th = self.q(RegId::Th, e, &mut s.ovf, cycle);
                let z = self.q(RegId::Cz, self.ex(RegId::Th, s.rec.th), &mut s.ovf, cycle);
                s.ovf.note(RegId::Cz, cycle, cd.ovf_z);
                if z > cd.half_pi {
                    s.ovf.note(RegId::Cy, cycle, cd.ovf_y);
                    let e = sub(self.ex(RegId::Cz, z), self.ex(RegId::Cz, cd.half_pi));
                    s.rec.cz = self.q(RegId::Cz, e, &mut s.ovf, cycle);
                    s.rec.cx = 0;
                    s.rec.cy = cd.inv_gain_y;
                } else {
                    s.ovf.note(RegId::Cx, cycle, cd.ovf_x);
                    s.rec.cz = z;
                    s.rec.cx = cd.inv_gain_x;
                    s.rec.cy = 0;
                }
            }
            SetupStep::Rotate(i) => {
                // rotate (x, y) by the remaining angle's sign, driving z to 0
                let d = if s.rec.cz >= 0 { 1 } else { -1 };
                self.cordic_step(i, -d, d, s, cycle);
            }
            SetupStep::RecCosSin => {
                s.rec.cos = self.q(RegId::Cos, self.ex(RegId::Cx, s.rec.cx), &mut s.ovf, cycle);
                s.rec.sin = self.q(RegId::Sin, self.ex(RegId::Cy, s.rec.cy), &mut s.ovf, cycle);
            }
            SetupStep::RecK => {
                let e = mul(
                    self.ex(RegId::Sin, s.rec.sin),
                    self.ex(RegId::Isin, s.rec.isin),
                );
                s.rec.k = self.q(RegId::Ratio, e, &mut s.ovf, cycle);
            }
            SetupStep::RecN1 => {
                let (cos, k) = (
                    self.ex(RegId::Cos, s.rec.cos),
                    self.ex(RegId::Ratio, s.rec.k),
                );
                for c in 0..3 {
                    let e = add(
                        mul(cos, self.ex(RegId::In, s.nl[c])),
                        mul(k, self.ex(RegId::VecV, s.rec.v[c])),
                    );
                    s.rec.n1[c] = self.q(RegId::N1, e, &mut s.ovf, cycle);
                }
            }
            _ => unreachable!("not a recurrence step"),
        }
    }

    /// One CORDIC iteration, from the values before the clock: x' = q_cx(x + sx·y·2^-i),
    /// y' = q_cy(y + sy·x·2^-i), z' = q_cz(z + sx·atan_i). Vectoring passes (sx, sy) = (d, −d),
    /// rotation (−d, d).
    fn cordic_step(&self, i: u32, sx: i128, sy: i128, s: &mut SetupRegs, cycle: u32) {
        let k = -(i as i32);
        let x = self.ex(RegId::Cx, s.rec.cx);
        let y = self.ex(RegId::Cy, s.rec.cy);
        let z = self.ex(RegId::Cz, s.rec.cz);
        let ys = mul(Exact::new(sx, 0), y.scale_pow2(k));
        let xs = mul(Exact::new(sy, 0), x.scale_pow2(k));
        let a = mul(
            Exact::new(sx, 0),
            self.ex(RegId::Cz, self.cordic.atan[i as usize]),
        );
        s.ovf.note(RegId::Cz, cycle, self.cordic.ovf_z);
        s.rec.cx = self.q(RegId::Cx, add(x, ys), &mut s.ovf, cycle);
        s.rec.cy = self.q(RegId::Cy, add(y, xs), &mut s.ovf, cycle);
        s.rec.cz = self.q(RegId::Cz, add(z, a), &mut s.ovf, cycle);
    }

    pub(super) fn recurrence_load(&self, it: &mut IterRegs, s: &SetupRegs, cycle: u32) {
        for c in 0..3 {
            it.ra[c] = self.q(RegId::Rn, self.ex(RegId::In, s.nl[c]), &mut it.ovf, cycle);
            it.rb[c] = self.q(
                RegId::Rn,
                self.ex(RegId::N1, s.rec.n1[c]),
                &mut it.ovf,
                cycle,
            );
            it.n[c] = self.q(RegId::N, self.ex(RegId::Rn, it.ra[c]), &mut it.ovf, cycle);
        }
    }

    pub(super) fn recurrence_advance(
        &self,
        it: &mut IterRegs,
        steps: u32,
        mut emit: impl FnMut(&Vec3Raw),
    ) {
        let two_c = self.ex(RegId::Cos, it.cos).scale_pow2(1);
        for _ in 0..steps {
            it.i += 1;
            let cycle = self.pixel_cycle(it.i);
            let more = it.i + 1 < it.len;
            for c in 0..3 {
                let (a, b) = (it.ra[c], it.rb[c]);
                it.ra[c] = b;
                if more {
                    let e = sub(mul(two_c, self.ex(RegId::Rn, b)), self.ex(RegId::Rn, a));
                    it.rb[c] = self.q(RegId::Rn, e, &mut it.ovf, cycle);
                }
                it.n[c] = self.q(RegId::N, self.ex(RegId::Rn, b), &mut it.ovf, cycle);
            }
            emit(&it.n);
        }
    }
}
