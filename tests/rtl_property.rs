//! Property: for random valid design points (formats, rounding, overflow, h, iteration, maximum
//! length), the generated RTL passes Icarus on a golden set of its own. At least 20 points per
//! run, drawn from a seed printed on stderr (`SPANSHADE_RTL_SEED=N` reproduces a run).

mod common;
use common::*;
use rtl_model::config::{DatapathConfig, Formats, HMethod, IterMethod, RegId};
use rtl_model::fixed_point::{Format, OverflowMode, Rounding};
use rtl_model::Datapath;
use spanshade::golden::{write_set, GoldenParams};
use spanshade::toolchain;
use spanshade::workload::Prng;

const POINTS: usize = 20;

/// Design points an earlier draw found a bug with, run every time beside the random ones.
const REGRESSIONS: [&str; 1] = [
    // a quantizer whose rounded value is one bit wide (Verilator: bit select of a scalar wire)
    r#"max_len = 17
h = "cheb2"
iter = "fdiff"
rounding = "trunc"
overflow = "wrap"
[formats]
in = "s3f5"
r = "s5f3"
h = "s5f3"
coef = "s4f3"
S = "s6f3"
G = "s5f2"
P = "s6f3"
Q = "s5f3"
dt = "u6f5"
W = "s10f7"
D = "s14f11"
N = "s9f7"
t = "s2f5"
A = "s7f3"
rs_x = "u6f3"
rs_y0 = "u4f3"
rs_y2 = "u4f3"
rs_xy2 = "u5f3"
rs_y = "u4f3"
sin2 = "s16f14"
V = "s24f22"
isin = "u26f14"
sinp = "u23f22"
cx = "s32f30"
cy = "s32f30"
cz = "s25f22"
th = "s25f22"
cos = "s32f30"
sin = "s24f22"
k = "s24f22"
Dl = "s25f22"
N1 = "s32f30"
L = "s24f22"
Rn = "s32f30"
ny_x = "u23f22"
ny_y0 = "u23f22"
ny_y2 = "u23f22"
ny_xy2 = "u24f22"
ny_y = "u23f22"
ny = "u25f22"
"#,
];

/// An integer in `lo ..= hi`.
fn int(rng: &mut Prng, lo: i32, hi: i32) -> i32 {
    lo + rng.u32_inclusive(0, (hi - lo) as u32) as i32
}

/// One of `items`.
fn pick<T: Copy>(rng: &mut Prng, items: &[T]) -> T {
    items[rng.u32_inclusive(0, items.len() as u32 - 1) as usize]
}

/// True with probability `p`.
fn coin(rng: &mut Prng, p: f64) -> bool {
    rng.f64_below(0.0, 1.0) < p
}

/// A random design point the RTL can build.
fn design(rng: &mut Prng) -> Datapath {
    loop {
        let max_len = pick(rng, &[1u32, 2, 3, 5, 17, 33, 64]);
        let frac = int(rng, 3, 18) as u32;
        let gw = coin(rng, 0.5).then(|| int(rng, 0, 4) as u32);
        let gd = coin(rng, 0.5).then(|| int(rng, 0, 8) as u32);
        let Ok(mut formats) = Formats::from_frac(frac, gw, gd, max_len) else {
            continue;
        };
        // a few registers off the --frac rule: narrower, wider, other binary points
        for _ in 0..int(rng, 0, 3) {
            let r = pick(rng, &RegId::ALL);
            let f = formats.get(r);
            let w = (f.width() as i32 + int(rng, -3, 2)).clamp(2, 64) as u32;
            let fr = f.frac() + int(rng, -2, 2);
            let signed = if coin(rng, 0.15) {
                !f.is_signed()
            } else {
                f.is_signed()
            };
            if let Ok(nf) = Format::new(signed, w, fr) {
                formats.set(r, nf);
            }
        }
        let h = match int(rng, 0, 3) {
            0 => HMethod::Cheb2,
            1 => HMethod::Cheb3,
            // the rsqrt unit's module, any size the parser takes
            2 => HMethod::Rsqrt {
                seed_bits: int(rng, 2, 12) as u32,
                iters: int(rng, 0, 4) as u32,
            },
            _ => HMethod::Poly(
                (0..int(rng, 2, 4))
                    .map(|_| rng.f64_below(-1.2, 1.2))
                    .collect(),
            ),
        };
        let cfg = DatapathConfig {
            max_len,
            h,
            iter: pick(rng, &IterMethod::ALL),
            method: Default::default(),
            rsqrt: None,
            rounding: pick(rng, &Rounding::ALL),
            overflow: pick(rng, &OverflowMode::ALL),
            formats,
        };
        let Ok(dp) = Datapath::new(cfg) else {
            continue;
        };
        if rtl_model::back::check_buildable(&dp).is_ok() {
            return dp;
        }
    }
}

#[test]
fn random_design_points_pass_their_own_golden_sets_in_icarus() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let seed: u64 = std::env::var("SPANSHADE_RTL_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap()
                .as_nanos() as u64
        });
    spanshade::output::stdout::note(&format!(
        "rtl property seed {seed} (SPANSHADE_RTL_SEED={seed} reproduces this run)"
    ));
    let mut rng = Prng::seed_from_u64(seed);
    let mut points: Vec<(Datapath, u64)> = (0..POINTS)
        .map(|_| (design(&mut rng), rng.next_u64() >> 2))
        .collect();
    for toml in REGRESSIONS {
        let cfg = DatapathConfig::from_toml_str(toml).unwrap();
        points.push((Datapath::new(cfg).unwrap(), 1));
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let failures = std::sync::Mutex::new(Vec::new());
    let overflowed = std::sync::atomic::AtomicUsize::new(0);
    let lint = have("verilator");
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((dp, wseed)) = points.get(k) else {
                    break;
                };
                match one_point(dp, *wseed, lint) {
                    Ok(true) => {
                        overflowed.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    }
                    Ok(false) => {}
                    Err(e) => {
                        failures.lock().unwrap().push(format!(
                            "point {k} (seed {seed}):\n{}\n{e}",
                            dp.config().to_toml_string()
                        ));
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    // the draw reaches the overflow logic, not only the clean path
    let rsqrt = points
        .iter()
        .filter(|(dp, _)| dp.config().h.rsqrt().is_some())
        .count();
    spanshade::output::stdout::note(&format!("{rsqrt} points have the rsqrt unit"));
    let o = overflowed.into_inner();
    spanshade::output::stdout::note(&format!(
        "{o} of {} points overflowed some register",
        points.len()
    ));
    assert!(
        o >= 2,
        "only {o} of {POINTS} points overflowed (seed {seed})"
    );
}

/// PASS or the log; Ok(true) when some span of the set overflowed a register.
fn one_point(dp: &Datapath, seed: u64, lint: bool) -> Result<bool, String> {
    let tmp = tempfile::tempdir().unwrap();
    let set = tmp.path().join("set");
    let params = GoldenParams {
        seed,
        spans: 24,
        max_angle: 120.0,
        max_len: 20,
        command: "rtl_property".into(),
    };
    write_set(&set, dp, &params).map_err(|e| format!("golden: {e:#}"))?;
    let mut sources = Vec::new();
    for (name, text) in spanshade::rtl::texts(dp, None).map_err(|e| e.to_string())? {
        if name.ends_with(".v") {
            std::fs::write(tmp.path().join(name), text).unwrap();
            sources.push(tmp.path().join(name));
        }
    }
    if lint {
        let waived: Vec<&str> = rtl_model::back::LINT_WAIVERS
            .iter()
            .map(|(w, _)| *w)
            .collect();
        let modules: Vec<std::path::PathBuf> = sources
            .iter()
            .filter(|p| !p.ends_with(spanshade::rtl::TESTBENCH))
            .cloned()
            .collect();
        let issues = toolchain::verilator_lint(&modules, rtl_model::back::TOP, &waived)
            .map_err(|e| format!("{e:#}"))?;
        if !issues.is_empty() {
            return Err(format!("verilator: {issues:#?}"));
        }
    }
    let sim = tmp.path().join("sim");
    toolchain::icarus_compile(&sources, &sim).map_err(|e| format!("{e:#}"))?;
    let v = toolchain::icarus_run(&sim, &set).map_err(|e| format!("{e:#}"))?;
    if !v.pass {
        return Err(v.log);
    }
    let flags = std::fs::read_to_string(set.join("ovf.hex")).unwrap();
    Ok(flags.lines().any(|l| l.bytes().any(|b| b != b'0')))
}
