//! The simulator's own speed: the batch driver against a hand-written plain-integer forward
//! difference loop over the same spans (the practical limit), and the cycle driver with and
//! without the VCD observer.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rtl_model::config::RegId;
use rtl_model::datapath::{NoObserver, Simulator, SpanInput};
use rtl_model::{Datapath, DatapathConfig};
use spanshade::trace::vcd_observer::VcdObserver;
use spanshade::workload::{RandomWorkload, SpanF64, Workload};
use std::hint::black_box;

fn workload() -> Vec<SpanF64> {
    spans_up_to(256)
}

/// 2000 spans of 2 ..= `max_len` pixels.
fn spans_up_to(max_len: u32) -> Vec<SpanF64> {
    RandomWorkload {
        seed: 1,
        spans: 2000,
        max_angle_deg: 30.0,
        max_len,
    }
    .spans()
}

/// `x · 2^by`: a left shift, or an arithmetic right shift for a negative `by` (a register with
/// fewer fraction bits than its source: a plain `<<` by a negative amount is an overflow).
#[inline(always)]
fn shifted(x: i64, by: i32) -> i64 {
    if by >= 0 {
        x << by
    } else {
        x >> -by
    }
}

/// N += W; W += D per component in plain i64, from the model's own setup registers: what the
/// loop costs with no quantization, overflow check or accounting. Each addend is brought to
/// its sum's binary point by [`shifted`], whichever of the two has more fraction bits.
fn plain_fdiff(dp: &Datapath, inputs: &[SpanInput]) -> i64 {
    let mut sum = 0i64;
    let frac = |r: RegId| dp.format(r).frac();
    let (n0shift, shift, dshift) = (
        frac(RegId::N) - frac(RegId::Q),
        frac(RegId::N) - frac(RegId::W),
        frac(RegId::W) - frac(RegId::D),
    );
    for s in inputs {
        let r = dp.run_setup(s, 0);
        let mut n = r.q.map(|q| shifted(q as i64, n0shift));
        let mut w = r.w0.map(|x| x as i64);
        let d = r.d.map(|x| x as i64);
        for _ in 0..s.len {
            sum = sum.wrapping_add(n[0] ^ n[1] ^ n[2]);
            for c in 0..3 {
                n[c] += shifted(w[c], shift);
                w[c] += shifted(d[c], dshift);
            }
        }
    }
    sum
}

/// The batch driver against the plain loop over the same spans (pixels/s), and the setup stage
/// alone (spans/s: its time per span is the reciprocal), on the default spans (len 2..256) and
/// on short spans (len 2..16, where setup dominates, as on real meshes).
fn batch_vs_plain(c: &mut Criterion) {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    for (name, max_len) in [("pixels", 256), ("pixels_short", 16)] {
        let spans = spans_up_to(max_len);
        let inputs: Vec<SpanInput> = spans
            .iter()
            .map(|s| dp.span_from_f64(s.nl, s.np, s.len as u64).unwrap())
            .collect();
        let pixels: u64 = inputs.iter().map(|s| s.len as u64).sum();
        let mut g = c.benchmark_group(name);
        g.throughput(Throughput::Elements(pixels));
        // Both fold every emitted normal into a checksum, so that both do the same output work
        // and neither is measured writing 8-16 MB of pixels to memory.
        g.bench_function("batch_driver_default", |b| {
            b.iter(|| {
                let mut sum = 0i64;
                for s in &inputs {
                    black_box(
                        dp.run_span_with(s, |n| {
                            sum = sum.wrapping_add((n[0] ^ n[1] ^ n[2]) as i64)
                        }),
                    );
                }
                black_box(sum)
            })
        });
        g.bench_function("plain_integer_fdiff", |b| {
            b.iter(|| black_box(plain_fdiff(&dp, &inputs)))
        });
        g.finish();
        let mut g = c.benchmark_group(format!("{name}_setup"));
        g.throughput(Throughput::Elements(inputs.len() as u64));
        // What both of the above spend in the (shared) setup stage, per span: the i64 path
        // the batch driver takes, and the general i128 steps the cycle driver takes.
        g.bench_function("setup_only", |b| {
            b.iter(|| {
                for s in &inputs {
                    black_box(dp.run_setup(s, 0));
                }
            })
        });
        g.bench_function("setup_general_i128", |b| {
            b.iter(|| {
                for s in &inputs {
                    black_box(dp.run_setup_general(s, 0));
                }
            })
        });
        g.finish();
    }
}

fn cycle_driver(c: &mut Criterion) {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    let spans: Vec<SpanF64> = workload().into_iter().take(200).collect();
    let inputs: Vec<SpanInput> = spans
        .iter()
        .map(|s| dp.span_from_f64(s.nl, s.np, s.len as u64).unwrap())
        .collect();
    let cycles = Simulator::new(&dp)
        .run_stream(inputs.iter().copied(), u64::MAX, &mut NoObserver)
        .cycles;
    let mut g = c.benchmark_group("cycle_driver");
    g.throughput(Throughput::Elements(cycles));
    g.bench_function(BenchmarkId::new("untraced", cycles), |b| {
        b.iter(|| Simulator::new(&dp).run_stream(inputs.iter().copied(), u64::MAX, &mut NoObserver))
    });
    g.bench_function(BenchmarkId::new("vcd_to_sink", cycles), |b| {
        b.iter(|| {
            let mut sink = std::io::sink();
            let mut obs = VcdObserver::new(&mut sink, &dp, &spans, "bench").unwrap();
            let s = Simulator::new(&dp).run_stream(inputs.iter().copied(), u64::MAX, &mut obs);
            obs.finish().unwrap();
            s
        })
    });
    g.finish();
}

criterion_group!(benches, batch_vs_plain, cycle_driver);
criterion_main!(benches);
