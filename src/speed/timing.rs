//! A short built-in timing of the kernels (f32, spans of 32 pixels), for `spanshade paper`.
//! Indicative only: criterion (`cargo bench --bench paper`) is the reference.

use super::kernels::{midpoint_poly, midpoint_sqrt, span_fdiff, span_horner, span_nlerp, SpanPair};
use crate::workload::{random_pair, Prng, SpanF64};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Speed-ups measured here: baseline time over method time.
#[derive(Clone, Copy, Debug)]
pub struct Ratios {
    /// exact 1/sqrt midpoint over the polynomial-h midpoint
    pub midpoint: f64,
    /// lerp-then-normalise span over the Horner quadratic span
    pub quadratic: f64,
    /// lerp-then-normalise span over the forward-difference span
    pub fdiff: f64,
}

/// Best-of-several time per call of `f`, over about `budget`.
fn time(budget: Duration, mut f: impl FnMut()) -> f64 {
    let mut best = f64::INFINITY;
    let start = Instant::now();
    while start.elapsed() < budget {
        let t = Instant::now();
        for _ in 0..20 {
            f();
        }
        best = best.min(t.elapsed().as_secs_f64() / 20.0);
    }
    best
}

pub fn indicative_ratios(budget_each: Duration) -> Ratios {
    let mut rng = Prng::seed_from_u64(7);
    let spans: Vec<SpanF64> = (0..256)
        .map(|i| {
            let (nl, np) = random_pair(&mut rng, (i % 90) as f64);
            SpanF64 { nl, np, len: 32 }
        })
        .collect();
    let pairs: Vec<SpanPair<f32>> = spans
        .iter()
        .map(|s| SpanPair::from_f64(s.nl, s.np))
        .collect();
    let mut mid = vec![[0.0f32; 3]; pairs.len()];
    let mut px = vec![[0.0f32; 3]; 32];
    let t_sqrt = time(budget_each, || {
        midpoint_sqrt(black_box(&pairs), black_box(&mut mid))
    });
    let t_poly = time(budget_each, || {
        midpoint_poly(black_box(&pairs), black_box(&mut mid))
    });
    let span_time = |k: fn(&SpanPair<f32>, usize, &mut [[f32; 3]]), px: &mut Vec<[f32; 3]>| {
        time(budget_each, || {
            for p in &pairs {
                k(black_box(p), 32, black_box(px));
            }
        })
    };
    let t_nlerp = span_time(span_nlerp::<f32>, &mut px);
    let t_horner = span_time(span_horner::<f32>, &mut px);
    let t_fdiff = span_time(span_fdiff::<f32>, &mut px);
    Ratios {
        midpoint: t_sqrt / t_poly,
        quadratic: t_nlerp / t_horner,
        fdiff: t_nlerp / t_fdiff,
    }
}
