//! The float minimax polynomial of h = 1/sqrt(2(1 + r)) on [a, 1], by the Remez exchange.
//!
//! A linear Chebyshev system `φ_0 .. φ_(m-1)` approximates a target `F`; the error of the
//! coefficients `c` is `e(x) = Σ c_k φ_k(x) - F(x)`. Each iteration solves
//! `Σ c_k φ_k(x_i) - (-1)^i E = F(x_i)` on m + 1 reference points (the levelled error E), then
//! moves the reference to the local extrema of `e` (found on a dense Chebyshev-spaced grid,
//! refined by golden-section search), one per sign run, keeping m + 1 alternating ones
//! (multiple exchange). It stops when the largest |e| anywhere exceeds the smallest |e| on the
//! reference by less than [`REL_TOL`] of itself (plus [`ABS_TOL`], f64's noise floor in e):
//! the equioscillation of Chebyshev's theorem, which is what makes the result the minimax one.
//!
//! * Free fit of degree n: m = n + 1, `φ_k = T_k(t)` with t the interval mapped to [-1, 1]
//!   (a well-conditioned basis), `F = h`; n + 2 reference points.
//! * `exact_at_1` (p(1) = 1/2): p(r) = 1/2 + (r - 1)·q(r) with q of degree n - 1, so m = n,
//!   `φ_k = (r - 1)·T_k(t)`, `F = h - 1/2`; n + 1 reference points in [a, 1) (e(1) = 0).
//!
//! The result is converted to ascending powers of r (what the Horner unit evaluates) and its
//! error is measured again in that form.

/// The ideal h.
pub fn h_ideal(r: f64) -> f64 {
    1.0 / (2.0 * (1.0 + r)).sqrt()
}

/// Relative spread of |e| over the extrema accepted as equioscillation.
pub const REL_TOL: f64 = 1e-6;
/// Absolute spread always accepted: a few ulps of h (near 1), below which e is f64 noise.
pub const ABS_TOL: f64 = 1e-15;
const MAX_ITER: usize = 60;
/// Dense grid for locating the extrema (Chebyshev-spaced: the extrema crowd at the ends).
const GRID: usize = 4001;
const GOLDEN_STEPS: usize = 80;

/// One reference point of the final error curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremum {
    pub r: f64,
    /// p(r) - h(r), with the monomial coefficients.
    pub err: f64,
}

/// The float minimax fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Minimax {
    /// Ascending powers of r.
    pub coefficients: Vec<f64>,
    /// The final reference: n + 2 points (n + 1 with `exact_at_1`), alternating in sign.
    pub extrema: Vec<Extremum>,
    /// max |p - h| on [a, 1] (the dense grid and the refined extrema), monomial form.
    pub max_err: f64,
    /// max |e| - min |e| over the reference.
    pub spread: f64,
    pub iterations: usize,
    pub converged: bool,
}

struct Problem {
    a: f64,
    b: f64,
    m: usize,
    constrained: bool,
}

impl Problem {
    fn t(&self, x: f64) -> f64 {
        (2.0 * x - self.a - self.b) / (self.b - self.a)
    }

    fn basis(&self, x: f64, out: &mut [f64]) {
        let t = self.t(x);
        let w = if self.constrained { x - 1.0 } else { 1.0 };
        let (mut prev, mut cur) = (1.0, t);
        for (k, o) in out.iter_mut().enumerate() {
            *o = w * match k {
                0 => 1.0,
                1 => t,
                _ => {
                    let next = 2.0 * t * cur - prev;
                    prev = cur;
                    cur = next;
                    next
                }
            };
        }
    }

    fn target(&self, x: f64) -> f64 {
        h_ideal(x) - if self.constrained { 0.5 } else { 0.0 }
    }

    fn err(&self, c: &[f64], x: f64) -> f64 {
        let mut phi = vec![0.0; self.m];
        self.basis(x, &mut phi);
        phi.iter().zip(c).map(|(p, c)| p * c).sum::<f64>() - self.target(x)
    }

    /// Coefficients and the levelled error on the reference `xs` (m + 1 points).
    fn solve(&self, xs: &[f64]) -> Option<(Vec<f64>, f64)> {
        let n = self.m + 1;
        let mut a = vec![vec![0.0; n + 1]; n];
        for (i, &x) in xs.iter().enumerate() {
            self.basis(x, &mut a[i][..self.m]);
            a[i][self.m] = if i % 2 == 0 { -1.0 } else { 1.0 };
            a[i][n] = self.target(x);
        }
        let sol = gauss(a)?;
        Some((sol[..self.m].to_vec(), sol[self.m]))
    }

    /// The point of largest `s·e` in [lo, hi] (golden-section; e is unimodal there).
    fn refine(&self, c: &[f64], lo: f64, hi: f64, s: f64) -> f64 {
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let f = |x: f64| s * self.err(c, x);
        let (a, b) = (lo, hi);
        let (mut lo, mut hi) = (lo, hi);
        let mut x1 = hi - g * (hi - lo);
        let mut x2 = lo + g * (hi - lo);
        let (mut f1, mut f2) = (f(x1), f(x2));
        for _ in 0..GOLDEN_STEPS {
            if f1 < f2 {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + g * (hi - lo);
                f2 = f(x2);
            } else {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - g * (hi - lo);
                f1 = f(x1);
            }
        }
        // the maximum may sit on an end of the bracket (an end of the interval): then the
        // end itself, not a point within rounding of it
        [a, b, (lo + hi) / 2.0]
            .into_iter()
            .fold((f64::NEG_INFINITY, lo), |(bf, bx), x| {
                let v = f(x);
                if v > bf {
                    (v, x)
                } else {
                    (bf, bx)
                }
            })
            .1
    }

    /// The local extrema of e, one per sign run of the grid, refined; in increasing r.
    fn extrema(&self, c: &[f64], grid: &[f64]) -> Vec<Extremum> {
        let e: Vec<f64> = grid.iter().map(|&x| self.err(c, x)).collect();
        let mut runs: Vec<(usize, f64)> = Vec::new(); // (argmax index, sign)
        for (j, &v) in e.iter().enumerate() {
            if v == 0.0 {
                continue;
            }
            let s = v.signum();
            match runs.last_mut() {
                Some((best, rs)) if *rs == s => {
                    if v.abs() > e[*best].abs() {
                        *best = j;
                    }
                }
                _ => runs.push((j, s)),
            }
        }
        runs.into_iter()
            .map(|(j, s)| {
                let lo = grid[j.saturating_sub(1)];
                let hi = grid[(j + 1).min(grid.len() - 1)];
                let x = self.refine(c, lo, hi, s);
                let x = if s * self.err(c, x) >= s * e[j] {
                    x
                } else {
                    grid[j]
                };
                Extremum {
                    r: x,
                    err: self.err(c, x),
                }
            })
            .collect()
    }
}

/// Keep `k` alternating extrema: drop the smallest (with a neighbour when it is interior, so
/// that signs still alternate) until `k` remain.
fn select(mut ext: Vec<Extremum>, k: usize) -> Vec<Extremum> {
    while ext.len() > k {
        let last = ext.len() - 1;
        if ext.len() == k + 1 {
            let drop = if ext[0].err.abs() < ext[last].err.abs() {
                0
            } else {
                last
            };
            ext.remove(drop);
            continue;
        }
        let i = (0..ext.len())
            .min_by(|&a, &b| ext[a].err.abs().total_cmp(&ext[b].err.abs()))
            .expect("non-empty");
        if i == 0 || i == last {
            ext.remove(i);
        } else {
            let j = if ext[i - 1].err.abs() < ext[i + 1].err.abs() {
                i - 1
            } else {
                i + 1
            };
            ext.remove(i.max(j));
            ext.remove(i.min(j));
        }
    }
    ext
}

/// Gaussian elimination with partial pivoting on an augmented n × (n + 1) matrix.
fn gauss(mut a: Vec<Vec<f64>>) -> Option<Vec<f64>> {
    let n = a.len();
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, piv);
        let (top, rest) = a.split_at_mut(col + 1);
        let pivot = &top[col];
        for row in rest.iter_mut() {
            let f = row[col] / pivot[col];
            for (x, &p) in row[col..].iter_mut().zip(&pivot[col..]) {
                *x -= f * p;
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| a[i][k] * x[k]).sum();
        x[i] = (a[i][n] - s) / a[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// `p(x)·q(x)` for ascending coefficient vectors.
fn poly_mul(p: &[f64], q: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; p.len() + q.len() - 1];
    for (i, a) in p.iter().enumerate() {
        for (j, b) in q.iter().enumerate() {
            out[i + j] += a * b;
        }
    }
    out
}

/// Horner in f64, ascending coefficients.
pub fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck)
}

impl Problem {
    /// The fit's coefficients in ascending powers of r.
    fn monomial(&self, c: &[f64]) -> Vec<f64> {
        // Chebyshev series in t -> powers of t
        let mut tk_prev = vec![1.0];
        let mut tk = vec![0.0, 1.0];
        let mut in_t = vec![0.0; self.m];
        for (k, &ck) in c.iter().enumerate() {
            let tkk: &[f64] = match k {
                0 => &tk_prev,
                1 => &tk,
                _ => {
                    let mut next = vec![0.0; k + 1];
                    for (i, v) in tk.iter().enumerate() {
                        next[i + 1] += 2.0 * v;
                    }
                    for (i, v) in tk_prev.iter().enumerate() {
                        next[i] -= v;
                    }
                    tk_prev = std::mem::replace(&mut tk, next);
                    &tk
                }
            };
            for (i, v) in tkk.iter().enumerate() {
                in_t[i] += ck * v;
            }
        }
        // t = alpha·r + beta, substituted by Horner on polynomials
        let alpha = 2.0 / (self.b - self.a);
        let beta = -(self.a + self.b) / (self.b - self.a);
        let mut q = vec![*in_t.last().expect("m >= 1")];
        for &pj in in_t.iter().rev().skip(1) {
            q = poly_mul(&q, &[beta, alpha]);
            q[0] += pj;
        }
        if self.constrained {
            q = poly_mul(&q, &[-1.0, 1.0]);
            q[0] += 0.5;
        }
        q
    }
}

/// The minimax polynomial of degree `degree` (>= 1) of h on [a, 1] (a in (-1, 1)).
pub fn minimax(degree: usize, a: f64, exact_at_1: bool) -> Option<Minimax> {
    let p = Problem {
        a,
        b: 1.0,
        m: if exact_at_1 { degree } else { degree + 1 },
        constrained: exact_at_1,
    };
    let k = p.m + 1;
    let (mid, half) = ((p.a + p.b) / 2.0, (p.b - p.a) / 2.0);
    let grid: Vec<f64> = (0..GRID)
        .map(|j| mid - half * (std::f64::consts::PI * j as f64 / (GRID - 1) as f64).cos())
        .collect();
    // Chebyshev extrema as the first reference (without r = 1 when e(1) = 0 is forced).
    let denom = if exact_at_1 {
        k as f64 - 0.5
    } else {
        (k - 1) as f64
    };
    let mut xs: Vec<f64> = (0..k)
        .map(|i| mid - half * (std::f64::consts::PI * i as f64 / denom).cos())
        .collect();
    let mut c = Vec::new();
    let mut converged = false;
    let mut iterations = 0;
    let mut spread = f64::INFINITY;
    let mut reference = Vec::new();
    for it in 1..=MAX_ITER {
        iterations = it;
        let (ci, _e) = p.solve(&xs)?;
        c = ci;
        let ext = p.extrema(&c, &grid);
        if ext.len() < k {
            // fewer alternations than unknowns: keep the last solution, not converged
            reference = xs
                .iter()
                .map(|&r| Extremum {
                    r,
                    err: p.err(&c, r),
                })
                .collect();
            break;
        }
        let e_max = ext.iter().map(|e| e.err.abs()).fold(0.0, f64::max);
        let sel = select(ext, k);
        let e_min = sel
            .iter()
            .map(|e| e.err.abs())
            .fold(f64::INFINITY, f64::min);
        spread = e_max - e_min;
        xs = sel.iter().map(|e| e.r).collect();
        reference = sel;
        if spread <= REL_TOL * e_max + ABS_TOL {
            converged = true;
            break;
        }
    }
    let coefficients = p.monomial(&c);
    let err = |x: f64| horner(&coefficients, x) - h_ideal(x);
    let extrema: Vec<Extremum> = reference
        .iter()
        .map(|e| Extremum {
            r: e.r,
            err: err(e.r),
        })
        .collect();
    let max_err = grid
        .iter()
        .chain(extrema.iter().map(|e| &e.r))
        .map(|&x| err(x).abs())
        .fold(0.0, f64::max);
    let e_abs: Vec<f64> = extrema.iter().map(|e| e.err.abs()).collect();
    let ref_spread = e_abs.iter().cloned().fold(0.0, f64::max)
        - e_abs.iter().cloned().fold(f64::INFINITY, f64::min);
    Some(Minimax {
        coefficients,
        extrema,
        max_err,
        spread: if converged { ref_spread } else { spread },
        iterations,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn alternates(m: &Minimax) -> bool {
        m.extrema
            .windows(2)
            .all(|w| w[0].err.signum() == -w[1].err.signum())
    }

    #[test]
    fn degree_two_on_zero_one_equioscillates_at_four_points() {
        let m = minimax(2, 0.0, false).unwrap();
        assert!(m.converged);
        assert_eq!(m.coefficients.len(), 3);
        assert_eq!(m.extrema.len(), 4);
        assert!(alternates(&m));
        // the ends of the interval are extrema of a free fit
        assert!(m.extrema[0].r.abs() < 1e-9 && (m.extrema[3].r - 1.0).abs() < 1e-9);
        let e = m.extrema[0].err.abs();
        assert!(m
            .extrema
            .iter()
            .all(|x| (x.err.abs() - e).abs() < 1e-9 * e + 1e-15));
        // the minimax error is the largest anywhere
        assert!((m.max_err - e).abs() < 1e-6 * e);
        // the paper's cheb2 claim (0.002) is beaten by the minimax fit
        assert!(m.max_err < 0.002, "{}", m.max_err);
    }

    #[test]
    fn exact_at_one_pins_the_end_and_levels_the_rest() {
        for n in 1..=8 {
            let m = minimax(n, 0.0, true).unwrap();
            assert!(m.converged, "degree {n}");
            assert_eq!(m.extrema.len(), n + 1, "degree {n}");
            assert!(alternates(&m));
            assert!((horner(&m.coefficients, 1.0) - 0.5).abs() < 1e-14);
        }
    }

    #[test]
    fn every_degree_converges_on_wide_and_narrow_intervals() {
        // (at 10 deg, degree 8, the power form's f64 Horner loses 1e-12 to cancellation:
        // its coefficients reach 1e4; the fit is at f64's floor well before that)
        for deg in [30.0f64, 60.0, 90.0, 120.0, 150.0, 179.0] {
            let a = deg.to_radians().cos();
            let mut last = f64::INFINITY;
            for n in 1..=8 {
                let m = minimax(n, a, false).unwrap();
                assert!(m.converged, "degree {n} at {deg}: spread {}", m.spread);
                assert_eq!(m.extrema.len(), n + 2);
                // below ~1e-13 the error curve is f64 noise (30 deg, degree >= 7)
                if m.max_err > 1e-13 {
                    assert!(alternates(&m), "degree {n} at {deg}");
                }
                // a higher degree never fits worse (until f64 noise)
                assert!(m.max_err <= last * (1.0 + 1e-6) + 1e-14, "{n} at {deg}");
                last = m.max_err;
            }
        }
    }
}
