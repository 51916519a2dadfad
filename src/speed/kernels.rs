//! The kernels, generic over f32 and f64. Each writes its results to `out` so that the work
//! cannot be optimised away.

use std::ops::{Add, Mul, Sub};

/// The float types the kernels run in.
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + PartialOrd + Default
{
    fn of(v: f64) -> Self;
    fn sqrt(self) -> Self;
    fn recip(self) -> Self;
}

impl Real for f32 {
    fn of(v: f64) -> Self {
        v as f32
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn recip(self) -> Self {
        1.0 / self
    }
}

impl Real for f64 {
    fn of(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn recip(self) -> Self {
        1.0 / self
    }
}

pub type V<T> = [T; 3];

/// A span's end normals.
#[derive(Clone, Copy, Debug)]
pub struct SpanPair<T> {
    pub nl: V<T>,
    pub np: V<T>,
}

impl<T: Real> SpanPair<T> {
    pub fn from_f64(nl: [f64; 3], np: [f64; 3]) -> Self {
        SpanPair {
            nl: nl.map(T::of),
            np: np.map(T::of),
        }
    }
}

#[inline(always)]
fn dot<T: Real>(a: V<T>, b: V<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The midpoint h·(Nl + Np) with h = 1/sqrt(2(1 + r)): a square root and a divide.
#[inline(never)]
pub fn midpoint_sqrt<T: Real>(pairs: &[SpanPair<T>], out: &mut [V<T>]) {
    let two = T::of(2.0);
    for (p, o) in pairs.iter().zip(out.iter_mut()) {
        let r = dot(p.nl, p.np);
        let h = (two * (T::of(1.0) + r)).sqrt().recip();
        *o = [0, 1, 2].map(|c| h * (p.nl[c] + p.np[c]));
    }
}

/// The midpoint with h = 0.103r² − 0.306r + 0.705 (the paper's cheb2), by Horner.
#[inline(never)]
pub fn midpoint_poly<T: Real>(pairs: &[SpanPair<T>], out: &mut [V<T>]) {
    let (c0, c1, c2) = (T::of(0.705), T::of(-0.306), T::of(0.103));
    for (p, o) in pairs.iter().zip(out.iter_mut()) {
        let r = dot(p.nl, p.np);
        let h = (c2 * r + c1) * r + c0;
        *o = [0, 1, 2].map(|c| h * (p.nl[c] + p.np[c]));
    }
}

/// Every pixel by lerp then normalise (a square root and a divide per pixel): the baseline.
#[inline(never)]
pub fn span_nlerp<T: Real>(p: &SpanPair<T>, len: usize, out: &mut [V<T>]) {
    let dt = T::of(1.0 / (len.max(2) - 1) as f64);
    let d = [0, 1, 2].map(|c| p.np[c] - p.nl[c]);
    let mut t = T::default();
    for o in out[..len].iter_mut() {
        let n = [0, 1, 2].map(|c| p.nl[c] + t * d[c]);
        let k = dot(n, n).sqrt().recip();
        *o = n.map(|x| x * k);
        t = t + dt;
    }
}

/// The span's G, P, Q with the cheb2 h.
#[inline(always)]
fn coefficients<T: Real>(p: &SpanPair<T>) -> (V<T>, V<T>, V<T>) {
    let (c0, c1, c2) = (T::of(0.705), T::of(-0.306), T::of(0.103));
    let r = dot(p.nl, p.np);
    let h = (c2 * r + c1) * r + c0;
    let k = T::of(2.0) * (T::of(1.0) - T::of(2.0) * h);
    let g = [0, 1, 2].map(|c| k * (p.nl[c] + p.np[c]));
    let pp = [0, 1, 2].map(|c| (p.np[c] - p.nl[c]) - g[c]);
    (g, pp, p.nl)
}

/// Setup, then every pixel by Horner: ((G·t) + P)·t + Q.
#[inline(never)]
pub fn span_horner<T: Real>(p: &SpanPair<T>, len: usize, out: &mut [V<T>]) {
    let (g, pp, q) = coefficients(p);
    let dt = T::of(1.0 / (len.max(2) - 1) as f64);
    let mut t = T::default();
    for o in out[..len].iter_mut() {
        *o = [0, 1, 2].map(|c| (g[c] * t + pp[c]) * t + q[c]);
        t = t + dt;
    }
}

/// Setup, then every pixel by forward differences: N += W; W += D.
#[inline(never)]
pub fn span_fdiff<T: Real>(p: &SpanPair<T>, len: usize, out: &mut [V<T>]) {
    let (g, pp, q) = coefficients(p);
    let dt = T::of(1.0 / (len.max(2) - 1) as f64);
    let dt2 = dt * dt;
    let mut n = q;
    let mut w = [0, 1, 2].map(|c| g[c] * dt2 + pp[c] * dt);
    let d = g.map(|x| T::of(2.0) * x * dt2);
    for o in out[..len].iter_mut() {
        *o = n;
        for c in 0..3 {
            n[c] = n[c] + w[c];
            w[c] = w[c] + d[c];
        }
    }
}
