//! An analytic worst-case bound on `err_vec` for a design point, for spans up to ψmax degrees
//! and Lmax pixels.
//!
//! # Derivation
//! Split the error of a pixel at the triangle inequality:
//! `|N_fixed - slerp| <= |N_fixed - N_float| + |N_float - slerp|`, where `N_float` is the float
//! algorithm (same h method and iteration, f64, from the same float inputs).
//!
//! **The float algorithm's own error** `|N_float - slerp|` depends only on ψ and t (both sides
//! rotate together); it is taken as its maximum over ψ ∈ [0, ψmax], t ∈ [0, 1] on a 181 × 1001
//! grid, plus 1% and 1e-9 for what the grid and f64 can miss ([`FloatEnvelope`]).
//!
//! **The quantization part** follows the datapath's order of operations (`rtl_model::datapath`)
//! with a per-component bound `e_X` on |register X − its float value|. A quantization into X adds
//! `ε_X` = X's LSB (`trunc`) or half of it (`nearest`, `even`), or nothing when X keeps every
//! fraction bit of the exact value. With |Nl|, |Np| components ≤ 1, Σ|Nl_c| ≤ √3, |r| ≤ 1:
//!
//! * `e_in = ε_in`; `e_r = 2√3·e_in + 3·e_in² + ε_r`; `e_S = 2·e_in + ε_S`;
//! * exact h: `e_h = |h'(r_lo)|·e_r + ε_h` with `h' = (2(1+r))^(-3/2)` at
//!   `r_lo = cos ψmax − e_r` (h is convex and decreasing); a polynomial, step by step:
//!   `e_acc' = |acc|·e_r + e_acc + e_acc·e_r + ε_coef + ε_h`, with `|acc|` bounded by the sum of
//!   the coefficients' magnitudes taken so far and `ε_coef` half a `coef` LSB;
//! * `e_G = Kmax·e_S + 2·4e_h + 4e_h·e_S + ε_G` (Kmax = max |2 − 4h| over the span angles);
//!   `e_P = 2e_in + e_G + ε_P`; `e_Q = e_in + ε_Q`; `e_dt = ε_dt`;
//! * for each length, δ = 1/(len − 1): `e_Gδ = Gmax·e_dt + e_G·δ + e_G·e_dt`,
//!   `e_W0 = (e_Gδ + e_P)(δ + e_dt) + (Gmax·δ + Pmax)·e_dt + ε_W`,
//!   `e_D = 2(e_Gδ(δ + e_dt) + Gmax·δ·e_dt) + ε_D`;
//! * `fdiff`, pixel k = len − 1 (the worst): `N_k = Q + Σ_{j<k} W_j` and `W_j = W0 + j·D`, each
//!   addition adding its own rounding, so
//!   `e_N = e_Q + ε_N(Q) + k·e_W0 + k(k−1)/2·(e_D + ε_W(W+D)) + k·ε_N(N+W)` — the k and
//!   k(k−1)/2 growth of SPEC §4;
//! * `horner`: `e_t = k·e_dt + ε_t`, `e_A = Gmax·e_t + e_G(1 + e_t) + e_P + ε_A`,
//!   `e_N = Amax·e_t + e_A(1 + e_t) + e_Q + ε_N`.
//!
//! The vector bound is `√3·max_len e_N` plus the float algorithm's error. It assumes no
//! overflow: every register's value bound (its float range from the envelope plus its error) is
//! checked against its format — W up to its last update, one step past the last pixel, where
//! W = δ·N'(1 + δ/2) — and where one may not fit, the bound is +∞ (an overflow voids the
//! linear analysis; the measured overflow count says what happened).
//!
//! An `rsqrt:S,I` h has no bound here (+∞): its Newton steps' roundings are not analysed.

use crate::reference::errors::errors_up_to;
use rtl_model::config::{DatapathConfig, HMethod, IterMethod, RegId, NREG};
use rtl_model::fit::lattice::coef_word_error;
use rtl_model::fixed_point::{Format, Rounding};

/// The float algorithm's ranges and error over span angles up to ψmax.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloatEnvelope {
    /// Bound on |N_float − slerp|.
    pub err_vec: f64,
    /// Bound on |N_float| (1 + the length error).
    pub n_max: f64,
    /// max |2 − 4h| over the span angles.
    pub k_max: f64,
    /// Bound on every component of G (≤ |G| = |2 − 4h|·|Nl + Np|).
    pub g_max: f64,
    /// max |Np − Nl| = 2 sin(ψmax / 2).
    pub chord_max: f64,
}

impl FloatEnvelope {
    pub fn new(h: &HMethod, max_angle_deg: f64) -> FloatEnvelope {
        const MARGIN: f64 = 1.01;
        let e = errors_up_to(h, max_angle_deg, 181, 1001);
        let (mut k_max, mut g_max) = (0.0f64, 0.0f64);
        for i in 0..=720 {
            let psi = (max_angle_deg * i as f64 / 720.0).to_radians();
            let k = (2.0 - 4.0 * h.eval_f64(psi.cos())).abs();
            k_max = k_max.max(k);
            g_max = g_max.max(k * 2.0 * (psi / 2.0).cos());
        }
        FloatEnvelope {
            err_vec: e.vec * MARGIN + 1e-9,
            n_max: 1.0 + e.len * MARGIN + 1e-9,
            k_max: k_max * MARGIN,
            g_max: g_max * MARGIN,
            chord_max: 2.0 * (max_angle_deg.to_radians() / 2.0).sin(),
        }
    }
}

/// Frac of an f64 source: always rounds.
const FROM_F64: i32 = i32::MAX;

fn eps(dst: Format, src_frac: i32, rnd: Rounding) -> f64 {
    if src_frac != FROM_F64 && dst.frac() >= src_frac {
        return 0.0;
    }
    match rnd {
        Rounding::Trunc => dst.lsb(),
        Rounding::Nearest | Rounding::Even => dst.lsb() / 2.0,
    }
}

/// Whether every value of magnitude up to `bound` fits (`nonneg`: the value is never negative).
fn fits(f: Format, bound: f64, nonneg: bool) -> bool {
    bound.is_finite() && bound <= f.max_value() && (f.is_signed() || nonneg)
}

/// The value range of one register: every value it can hold has magnitude at most `max_abs`
/// (+∞ if unbounded), and is never negative when `nonneg`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub max_abs: f64,
    pub nonneg: bool,
}

impl Range {
    /// Whether every value in the range fits `f`.
    pub fn fits(&self, f: Format) -> bool {
        fits(f, self.max_abs, self.nonneg)
    }
}

/// Every register's value range for a design point's fraction bits and methods (the ranges
/// depend on the formats only through their fraction bits and the rounding), for spans up to
/// ψmax and Lmax pixels; `None` for a register the design point does not compute.
#[derive(Clone, Debug, PartialEq)]
pub struct Ranges(pub [Option<Range>; NREG]);

impl Ranges {
    fn note(&mut self, reg: RegId, bound: f64, nonneg: bool) {
        let slot = &mut self.0[reg.index()];
        let b = if bound.is_nan() { f64::INFINITY } else { bound };
        *slot = Some(match *slot {
            None => Range { max_abs: b, nonneg },
            Some(r) => Range {
                max_abs: r.max_abs.max(b),
                nonneg: r.nonneg && nonneg,
            },
        });
    }

    pub fn get(&self, reg: RegId) -> Option<Range> {
        self.0[reg.index()]
    }

    /// Whether every computed register's range fits its format.
    pub fn all_fit(&self, f: &rtl_model::config::Formats) -> bool {
        RegId::ALL
            .iter()
            .all(|&r| self.get(r).is_none_or(|range| range.fits(f[r])))
    }
}

/// Every register's value range (see [`Ranges`]).
pub fn value_ranges(
    cfg: &DatapathConfig,
    env: &FloatEnvelope,
    max_angle_deg: f64,
    max_len: u32,
) -> Ranges {
    analyse(cfg, env, max_angle_deg, max_len).0
}

/// The bound on `err_vec` (+∞ where a register may overflow).
pub fn bound_err_vec(
    cfg: &DatapathConfig,
    env: &FloatEnvelope,
    max_angle_deg: f64,
    max_len: u32,
) -> f64 {
    if cfg.method != rtl_model::config::Method::Quadratic || cfg.h.rsqrt().is_some() {
        // The analysis follows the quadratic's operations; the other methods and the rsqrt
        // unit's roundings are not analysed (yet): no bound rather than a wrong one.
        return f64::INFINITY;
    }
    let (ranges, worst) = analyse(cfg, env, max_angle_deg, max_len);
    if !worst.is_finite() || !ranges.all_fit(&cfg.formats) {
        return f64::INFINITY;
    }
    3f64.sqrt() * worst + env.err_vec
}

/// The value range of every register and the worst per-component error of N (+∞ where the
/// analysis breaks down: r may reach −1 under the exact h).
fn analyse(
    cfg: &DatapathConfig,
    env: &FloatEnvelope,
    max_angle_deg: f64,
    max_len: u32,
) -> (Ranges, f64) {
    let f = &cfg.formats;
    let rnd = cfg.rounding;
    let mut need = Ranges([None; NREG]);
    let e_in = eps(f[RegId::In], FROM_F64, Rounding::Even);
    need.note(RegId::In, 1.0 + e_in, false);
    let e_r = 2.0 * 3f64.sqrt() * e_in
        + 3.0 * e_in * e_in
        + eps(f[RegId::R], 2 * f[RegId::In].frac(), rnd);
    need.note(RegId::R, 1.0 + e_r, false);
    let e_s = 2.0 * e_in + eps(f[RegId::S], f[RegId::In].frac(), rnd);
    need.note(RegId::S, 2.0 + e_s, false);

    let e_h = match cfg.h.coefficients() {
        None => {
            let r_lo = max_angle_deg.to_radians().cos() - e_r;
            if r_lo <= -1.0 {
                need.note(RegId::H, f64::INFINITY, true);
                return (need, f64::INFINITY);
            }
            let slope = (2.0 * (1.0 + r_lo)).powf(-1.5);
            let e = slope * e_r + eps(f[RegId::H], FROM_F64, rnd) + 1e-15;
            need.note(RegId::H, (2.0 * (1.0 + r_lo)).powf(-0.5) + e, true);
            e
        }
        Some(c) => {
            // half an LSB for rounded words; a fitted h's lattice words may sit further
            let e_c = match cfg.h {
                HMethod::Fitted(_) => coef_word_error(cfg).unwrap_or(f64::INFINITY),
                _ => eps(f[RegId::Coef], FROM_F64, Rounding::Even),
            };
            let c_max = c.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
            need.note(RegId::Coef, c_max + e_c, false);
            let n = c.len() - 1;
            let (mut acc, mut e_acc, mut fr_acc) = (c[n].abs(), e_c, f[RegId::Coef].frac());
            for j in 0..n {
                let src = (fr_acc + f[RegId::R].frac()).max(f[RegId::Coef].frac());
                let e = acc * e_r + e_acc + e_acc * e_r + e_c + eps(f[RegId::H], src, rnd);
                acc += c[n - 1 - j].abs();
                need.note(RegId::H, acc + e, false);
                e_acc = e;
                fr_acc = f[RegId::H].frac();
            }
            e_acc
        }
    };

    let e_k = 4.0 * e_h;
    let src_g = (f[RegId::H].frac() - 2).max(0) + f[RegId::S].frac();
    let e_g = env.k_max * e_s + 2.0 * e_k + e_k * e_s + eps(f[RegId::G], src_g, rnd);
    need.note(RegId::G, env.g_max + e_g, false);
    let p_max = env.chord_max + env.g_max;
    let e_p = 2.0 * e_in
        + e_g
        + eps(
            f[RegId::P],
            f[RegId::In].frac().max(f[RegId::G].frac()),
            rnd,
        );
    need.note(RegId::P, p_max + e_p, false);
    let e_q = e_in + eps(f[RegId::Q], f[RegId::In].frac(), rnd);
    need.note(RegId::Q, 1.0 + e_q, false);
    let e_dt = eps(f[RegId::Dt], FROM_F64, rnd);
    if max_len >= 2 {
        need.note(RegId::Dt, 1.0 + e_dt, true);
    }

    let mut worst = e_q + eps(f[RegId::N], f[RegId::Q].frac(), rnd); // a span of one pixel
    for len in 2..=max_len.max(2) {
        let delta = 1.0 / (len - 1) as f64;
        let k = (len - 1) as f64;
        let e_gd = env.g_max * e_dt + e_g * delta + e_g * e_dt;
        let src_w = (f[RegId::G].frac() + f[RegId::Dt].frac()).max(f[RegId::P].frac())
            + f[RegId::Dt].frac();
        let e_w0 = (e_gd + e_p) * (delta + e_dt)
            + (env.g_max * delta + p_max) * e_dt
            + eps(f[RegId::W], src_w, rnd);
        let src_d = f[RegId::G].frac() + 2 * f[RegId::Dt].frac() - 1;
        let e_d =
            2.0 * (e_gd * (delta + e_dt) + env.g_max * delta * e_dt) + eps(f[RegId::D], src_d, rnd);
        // W0 and D are computed under either iteration method, so either may overflow.
        need.note(RegId::W, (env.chord_max + env.g_max) * delta + e_w0, false);
        need.note(RegId::D, 2.0 * env.g_max * delta * delta + e_d, false);
        let e_n = match cfg.iter {
            IterMethod::Fdiff => {
                let e_wd = eps(f[RegId::W], f[RegId::W].frac().max(f[RegId::D].frac()), rnd);
                let e_nw = eps(f[RegId::N], f[RegId::N].frac().max(f[RegId::W].frac()), rnd);
                let e_n = e_q
                    + eps(f[RegId::N], f[RegId::Q].frac(), rnd)
                    + k * e_w0
                    + k * (k - 1.0) / 2.0 * (e_d + e_wd)
                    + k * e_nw;
                // W_j = δ·N'((j + ½)δ) with N'(t) = (Np − Nl) + G(2t − 1), and the loop's last
                // update (j = len − 1, after the last pixel) reaches t = 1 + δ/2.
                let w_max =
                    (env.chord_max + env.g_max * (1.0 + delta)) * delta + e_w0 + k * (e_d + e_wd);
                need.note(RegId::W, w_max, false);
                e_n
            }
            IterMethod::Horner => {
                let e_t = k * e_dt + eps(f[RegId::T], f[RegId::Dt].frac(), rnd);
                need.note(RegId::T, 1.0 + e_t, true);
                let e_a = env.g_max * e_t
                    + e_g * (1.0 + e_t)
                    + e_p
                    + eps(
                        f[RegId::A],
                        (f[RegId::G].frac() + f[RegId::T].frac()).max(f[RegId::P].frac()),
                        rnd,
                    );
                let a_max = env.g_max + p_max;
                need.note(RegId::A, a_max + e_a, false);
                a_max * e_t
                    + e_a * (1.0 + e_t)
                    + e_q
                    + eps(
                        f[RegId::N],
                        (f[RegId::A].frac() + f[RegId::T].frac()).max(f[RegId::Q].frac()),
                        rnd,
                    )
            }
        };
        need.note(RegId::N, env.n_max + e_n, false);
        worst = worst.max(e_n);
    }
    (need, worst)
}
