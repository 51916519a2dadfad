//! Sweeps as a whole, without output: the default sweep, a many-points sweep (10,000 design
//! points over a small workload) and a many-spans sweep (one design point over 50,000 spans),
//! each at 1 and 2 threads. Throughput is design-point·pixels, so that the cases compare.

use clap::Parser;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use spanshade::cli::{Cli, Command};
use spanshade::commands::sweep::SweepPlan;
use spanshade::sweep::evaluate::Prepared;
use spanshade::sweep::{run_sweep, EngineOptions};
use spanshade::workload::Workload;

fn plan(args: &[&str]) -> (SweepPlan, Box<dyn Workload>) {
    let mut argv = vec!["spanshade", "sweep", "-q"];
    argv.extend_from_slice(args);
    let Command::Sweep(a) = Cli::parse_from(argv).command else {
        unreachable!("parsed a sweep")
    };
    let plan = a.plan().expect("a valid sweep");
    let w = a.workload.build().expect("a valid workload");
    (plan, w)
}

fn case(c: &mut Criterion, name: &str, args: &[&str]) {
    let (plan, w) = plan(args);
    let pixels = Prepared::new(w.as_ref()).pixels() as u64;
    let mut g = c.benchmark_group(format!("sweep_{name}"));
    g.sample_size(10);
    g.throughput(Throughput::Elements(plan.points.len() as u64 * pixels));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool");
        g.bench_function(BenchmarkId::new("threads", threads), |b| {
            b.iter(|| {
                pool.install(|| run_sweep(&plan.points, w.as_ref(), EngineOptions::default()))
                    .expect("runs")
            })
        });
    }
    g.finish();
}

fn sweeps(c: &mut Criterion) {
    case(c, "default", &[]);
    case(
        c,
        "many_points_10000",
        &[
            "--spans",
            "20",
            "--max-len",
            "16",
            "--h",
            "exact",
            "--vary",
            "G.frac=8..=17",
            "--vary",
            "P.frac=8..=17",
            "--vary",
            "Q.frac=8..=17",
            "--vary",
            "h.frac=8..=17",
        ],
    );
    case(
        c,
        "many_spans_50000",
        &["--spans", "50000", "--frac", "14", "--h", "exact"],
    );
}

criterion_group!(benches, sweeps);
criterion_main!(benches);
