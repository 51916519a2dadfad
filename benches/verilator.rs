//! Verilator as the speed anchor: the generated RTL of the default design point (cheb2,
//! `--frac 14`, max_len 256) built with `verilator --cc --build -O3` and driven by
//! `benches/verilator/harness.cpp`, against the model's cycle driver and batch driver, on the
//! same spans as `benches/simulator.rs` (2000 random spans up to 30°, len 2..=256, seed 1),
//! measured one after the other in this one run and printed as pixels/s, cycles/s and ratios.
//!
//! `cargo bench --bench verilator` (not criterion: the Verilator model runs in its own process,
//! which times its own loop; each side is the best of `REPS` passes). The bench checks that
//! Verilator and the model agree — the same clock count as the cycle driver, the same
//! checksum of every output pixel as the batch driver — so the three do the same work.
//! Without `verilator` (or a C++ compiler) it prints SKIPPED and exits 0 under `cargo bench`,
//! and fails under `CI=true`.

use rtl_model::config::RegId;
use rtl_model::datapath::{NoObserver, Simulator, SpanInput};
use rtl_model::{Datapath, DatapathConfig};
use spanshade::workload::{RandomWorkload, Workload};
use std::hint::black_box;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Passes per side; the best is kept.
const REPS: usize = 5;

fn best_of(mut f: impl FnMut() -> f64) -> f64 {
    (0..REPS).map(|_| f()).fold(f64::INFINITY, f64::min)
}

fn main() -> anyhow::Result<()> {
    if which::which("verilator").is_err() {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            anyhow::bail!("CI=true and verilator is not on the PATH");
        }
        spanshade::output::stdout::note("SKIPPED: benches/verilator.rs needs verilator");
        return Ok(());
    }
    let dp = Datapath::new(DatapathConfig::default())?;
    let spans = RandomWorkload {
        seed: 1,
        spans: 2000,
        max_angle_deg: 30.0,
        max_len: 256,
    }
    .spans();
    let inputs: Vec<SpanInput> = spans
        .iter()
        .map(|s| dp.span_from_f64(s.nl, s.np, s.len as u64))
        .collect::<Result<_, _>>()?;
    let pixels: u64 = inputs.iter().map(|s| s.len as u64).sum();

    // ---- the Verilator model
    let dir = tempfile::tempdir()?;
    let rtl = dir.path().join("rtl");
    spanshade::rtl::write_rtl(&rtl, &dp, false, "--out")?;
    let fin = dp.format(RegId::In);
    let mut text = String::new();
    for s in &inputs {
        let w: Vec<String> =
            s.nl.iter()
                .chain(s.np.iter())
                .map(|&v| fin.bit_pattern(v).to_string())
                .collect();
        text.push_str(&format!("{} {}\n", w.join(" "), s.len));
    }
    let span_file = dir.path().join("spans.txt");
    spanshade::output::file::write_file(&span_file, "spans", text.as_bytes())?;
    let harness = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/verilator/harness.cpp");
    let obj = dir.path().join("obj");
    let t = Instant::now();
    let o = Command::new("verilator")
        .args([
            "--cc",
            "--build",
            "-O3",
            "--exe",
            "-Wno-fatal",
            "--top-module",
            "spanshade_dp",
        ])
        .arg("-Mdir")
        .arg(&obj)
        .arg(&harness)
        .args(spanshade::rtl::sources(&rtl, &dp)?)
        .output()?;
    if !o.status.success() {
        anyhow::bail!(
            "verilator --build failed:\n{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let build_s = t.elapsed().as_secs_f64();
    let exe = obj.join("Vspanshade_dp");
    let mut v_cycles = 0u64;
    let mut v_sum = 0u64;
    let v_secs = best_of(|| {
        let o = Command::new(&exe)
            .arg(&span_file)
            .arg("1")
            .output()
            .expect("run the Verilator model");
        let out = String::from_utf8_lossy(&o.stdout);
        let f: Vec<&str> = out.split_whitespace().collect();
        assert!(o.status.success() && f.len() == 4, "harness: {out}");
        v_cycles = f[0].parse().unwrap();
        assert_eq!(
            f[1].parse::<u64>().unwrap(),
            pixels,
            "Verilator's pixel count"
        );
        v_sum = f[3].parse().unwrap();
        f[2].parse().unwrap()
    });

    // ---- the model: cycle driver and batch driver
    let mut cycles = 0u64;
    let c_secs = best_of(|| {
        let t = Instant::now();
        let s = Simulator::new(&dp).run_stream(inputs.iter().copied(), u64::MAX, &mut NoObserver);
        cycles = black_box(s).cycles;
        t.elapsed().as_secs_f64()
    });
    let fnw = dp.format(RegId::N);
    let mut b_sum = 0u64;
    let b_secs = best_of(|| {
        let t = Instant::now();
        let mut sum = 0u64;
        for s in &inputs {
            black_box(dp.run_span_with(s, |n| {
                let bits = |v: i128| fnw.bit_pattern(v) as u64;
                sum = sum.wrapping_add(bits(n[0]) ^ bits(n[1]) ^ bits(n[2]))
            }));
        }
        b_sum = black_box(sum);
        t.elapsed().as_secs_f64()
    });
    assert_eq!(
        v_sum, b_sum,
        "Verilator and the batch driver emit the same pixels"
    );
    // The harness stops at the first idle clock; the cycle driver also counts that one.
    assert!(
        v_cycles.abs_diff(cycles) <= 1,
        "Verilator ran {v_cycles} clocks, the cycle driver {cycles}"
    );

    let row = |name: &str, secs: f64| {
        format!(
            "{name:<14} {:>12.3e} {:>12.3e} {:>10.2}\n",
            pixels as f64 / secs,
            cycles as f64 / secs,
            v_secs / secs
        )
    };
    let mut out = format!(
        "verilator speed anchor: default design point (cheb2, --frac 14), {} spans, {pixels} pixels, {cycles} clocks (Verilator {v_cycles}); best of {REPS}; Verilator build {build_s:.1} s\n\
         {:<14} {:>12} {:>12} {:>10}\n",
        inputs.len(),
        "simulator",
        "pixels/s",
        "cycles/s",
        "x Verilator"
    );
    out.push_str(&row("verilator -O3", v_secs));
    out.push_str(&row("cycle driver", c_secs));
    out.push_str(&row("batch driver", b_secs));
    spanshade::output::stdout::print_str(&out)?;
    Ok(())
}
