//! The default sweep as a whole (`spanshade sweep` with no flags), without output.

use clap::Parser;
use criterion::{criterion_group, criterion_main, Criterion};
use spanshade::cli::{Cli, Command};
use spanshade::sweep::{run_sweep, EngineOptions};

fn default_sweep(c: &mut Criterion) {
    let Command::Sweep(args) = Cli::parse_from(["spanshade", "sweep", "-q"]).command else {
        unreachable!("parsed a sweep")
    };
    let plan = args.plan().expect("the default sweep is valid");
    let workload = args.workload.build().expect("default workload");
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10);
    g.bench_function("default_sweep", |b| {
        b.iter(|| {
            run_sweep(&plan.points, workload.as_ref(), EngineOptions::default()).expect("runs")
        })
    });
    g.finish();
}

criterion_group!(benches, default_sweep);
criterion_main!(benches);
