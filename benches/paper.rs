//! The paper's speed claims side by side, in f32 and f64: (a) the midpoint vector by an exact
//! 1/sqrt against the polynomial h; (b) every pixel of a span (8, 32, 128 pixels) by lerp then
//! normalise (sqrt and divide; and, in f32, the CPU's fast rsqrt) against the quadratic by
//! Horner against forward differences, each including its per-span setup.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use spanshade::speed::{
    midpoint_poly, midpoint_sqrt, span_fdiff, span_horner, span_nlerp, span_nlerp_rsqrt, Real,
    SpanPair,
};
use spanshade::workload::{random_pair, Prng};
use std::hint::black_box;

const PAIRS: usize = 256;

fn pairs<T: Real>() -> Vec<SpanPair<T>> {
    let mut rng = Prng::seed_from_u64(7);
    (0..PAIRS)
        .map(|i| {
            let (nl, np) = random_pair(&mut rng, (i % 90) as f64);
            SpanPair::from_f64(nl, np)
        })
        .collect()
}

fn midpoint<T: Real>(c: &mut Criterion, ty: &str) {
    let p = pairs::<T>();
    let mut out = vec![[T::default(); 3]; PAIRS];
    let mut g = c.benchmark_group(format!("paper_midpoint_{ty}"));
    g.throughput(Throughput::Elements(PAIRS as u64));
    g.bench_function("sqrt", |b| {
        b.iter(|| midpoint_sqrt(black_box(&p), black_box(&mut out)))
    });
    g.bench_function("poly_h", |b| {
        b.iter(|| midpoint_poly(black_box(&p), black_box(&mut out)))
    });
    g.finish();
}

type Kernel<T> = fn(&SpanPair<T>, usize, &mut [[T; 3]]);

fn spans<T: Real>(c: &mut Criterion, ty: &str, extra: &[(&str, Kernel<T>)]) {
    let p = pairs::<T>();
    let mut kernels: Vec<(&str, Kernel<T>)> = vec![
        ("nlerp", span_nlerp::<T>),
        ("horner", span_horner::<T>),
        ("fdiff", span_fdiff::<T>),
    ];
    kernels.extend_from_slice(extra);
    for len in [8usize, 32, 128] {
        let mut out = vec![[T::default(); 3]; len];
        let mut g = c.benchmark_group(format!("paper_span_{ty}"));
        g.throughput(Throughput::Elements((PAIRS * len) as u64));
        for (name, k) in &kernels {
            g.bench_function(BenchmarkId::new(*name, len), |b| {
                b.iter(|| {
                    for s in &p {
                        k(black_box(s), len, black_box(&mut out));
                    }
                })
            });
        }
        g.finish();
    }
}

fn paper(c: &mut Criterion) {
    midpoint::<f32>(c, "f32");
    midpoint::<f64>(c, "f64");
    spans::<f32>(c, "f32", &[("nlerp_rsqrt", span_nlerp_rsqrt)]);
    spans::<f64>(c, "f64", &[]);
}

criterion_group!(benches, paper);
criterion_main!(benches);
