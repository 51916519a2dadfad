//! The RTL of `--method nlerp` and `--method recurrence` against the model, in Icarus Verilog:
//! the committed golden sets (every setup file, every pixel word, the cycles and the overflow
//! flags) and sets generated here at other formats, roundings and overflow modes — chosen so
//! that the recurrence's rarer branches (r < 0: the pre-rotated vectoring start; θ > π/2: the
//! pre-rotated rotation start; parallel normals: the zero detect) and overflows are reached,
//! which the test checks in the vectors themselves. Then Verilator's lint, and mutants the
//! testbench must reject.

mod common;
use common::*;
use rtl_model::back::Mutation;
use rtl_model::config::{Method, RegId};
use rtl_model::Datapath;
use spanshade::golden::read_manifest;
use spanshade::toolchain;
use std::path::{Path, PathBuf};

fn committed(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name)
}

fn datapath(set: &Path) -> Datapath {
    Datapath::new(read_manifest(set).unwrap().design).unwrap()
}

/// Compile `set`'s RTL (with `mutation`) and run its testbench on `set`.
fn cosim(set: &Path, mutation: Option<Mutation>) -> toolchain::Verdict {
    let dp = datapath(set);
    let tmp = tempfile::tempdir().unwrap();
    let mut sources = Vec::new();
    for (name, text) in spanshade::rtl::texts(&dp, mutation).unwrap() {
        std::fs::write(tmp.path().join(name), text).unwrap();
        if name.ends_with(".v") {
            sources.push(tmp.path().join(name));
        }
    }
    let sim = tmp.path().join("sim");
    toolchain::icarus_compile(&sources, &sim).unwrap();
    toolchain::icarus_run(&sim, set).unwrap()
}

/// The testbench's per-file lines `NAME.hex: C compared, M mismatched`.
fn counts(log: &str) -> Vec<(String, u64, u64)> {
    log.lines()
        .filter_map(|l| {
            let (name, rest) = l.split_once(".hex: ")?;
            let (c, rest) = rest.split_once(" compared, ")?;
            let m = rest.strip_suffix(" mismatched")?;
            Some((name.to_string(), c.parse().ok()?, m.parse().ok()?))
        })
        .collect()
}

/// PASS, and every golden file of the set that the testbench reads compared in full.
fn assert_passes_in_full(set: &Path) {
    let v = cosim(set, None);
    assert!(v.pass, "{}:\n{}", set.display(), v.log);
    let m = read_manifest(set).unwrap();
    let c = counts(&v.log);
    let compared = |stem: &str| c.iter().find(|(n, ..)| n == stem).map(|x| x.1);
    assert_eq!(compared("n"), Some(3 * m.pixels as u64), "{}", v.log);
    for (name, cmp, mis) in &c {
        assert!(
            *cmp > 0 && *mis == 0,
            "{}: {name}\n{}",
            set.display(),
            v.log
        );
    }
    // every per-span golden file but the inputs is compared (the setup bank, the cycles, the flags)
    for f in std::fs::read_dir(set).unwrap() {
        let name = f.unwrap().file_name().into_string().unwrap();
        let Some(stem) = name.strip_suffix(".hex") else {
            continue;
        };
        if ["nl", "np", "len", "count", "digest"].contains(&stem) {
            continue;
        }
        let words = std::fs::read_to_string(set.join(&name)).unwrap();
        let nonzero = words.lines().any(|l| l.trim().chars().any(|c| c != '0'));
        // a file of a unit the design point does not have holds zeros and is not read
        if nonzero {
            assert!(
                compared(stem).is_some(),
                "{}: {name} is not compared\n{}",
                set.display(),
                v.log
            );
        }
    }
}

/// Raw words of a golden file, as signed integers of `width` bits.
fn words(set: &Path, file: &str, width: u32) -> Vec<i128> {
    std::fs::read_to_string(set.join(file))
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let u = i128::from_str_radix(l.trim(), 16).unwrap();
            if u >> (width - 1) & 1 == 1 {
                u - (1 << width)
            } else {
                u
            }
        })
        .collect()
}

/// Write a golden set of `args` into a fresh folder.
fn generate(args: &[&str]) -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("set");
    let mut a = vec!["golden", "--out", out.to_str().unwrap()];
    a.extend_from_slice(args);
    cmd().args(&a).assert().success();
    tmp
}

#[test]
fn the_committed_method_sets_pass_in_full() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    std::thread::scope(|s| {
        for name in ["nlerp", "recurrence"] {
            s.spawn(move || {
                let set = committed(name);
                assert_ne!(
                    read_manifest(&set).unwrap().design.method,
                    Method::Quadratic
                );
                assert_passes_in_full(&set);
            });
        }
    });
}

#[test]
fn generated_method_sets_pass_at_other_formats_and_modes() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let cases = [
        // wide angles and short spans: r < 0 and θ > π/2 (len 2), near-antiparallel normals
        "--method recurrence --rsqrt 2,0 --frac 10 --rounding trunc --overflow wrap \
         --max-angle 178 --max-len 5 --spans 300 --seed 7",
        "--method recurrence --rsqrt 12,4 --frac 20 --rounding even --max-angle 60 \
         --max-len 200 --spans 30 --seed 3",
        // an N too narrow for 1.0: overflows, saturated
        "--method recurrence --rsqrt 4,1 --frac 12 --fmt N=s13f12 --max-angle 120 --spans 80 \
         --seed 5",
        "--method nlerp --rsqrt 3,0 --frac 8 --rounding trunc --overflow wrap --max-angle 179 \
         --max-len 9 --spans 300 --seed 11",
        "--method nlerp --rsqrt 8,3 --frac 18 --rounding even --fmt N=s19f18 --spans 80 \
         --seed 2",
    ];
    let sets: Vec<tempfile::TempDir> = cases
        .iter()
        .map(|a| generate(&a.split_whitespace().collect::<Vec<_>>()))
        .collect();
    std::thread::scope(|s| {
        for t in &sets {
            s.spawn(move || assert_passes_in_full(&t.path().join("set")));
        }
    });
    // the vectors reach what they are there for
    let set = |k: usize| sets[k].path().join("set");
    let m = read_manifest(&set(0)).unwrap();
    let f = |r: RegId| m.design.formats[r].width();
    let r = words(&set(0), "r.hex", f(RegId::R));
    let th = words(&set(0), "th.hex", f(RegId::Th));
    let sin2 = words(&set(0), "sin2.hex", f(RegId::Sin2));
    let half_pi =
        (std::f64::consts::FRAC_PI_2 * 2f64.powi(m.design.formats[RegId::Th].frac())) as i128;
    assert!(r.iter().any(|&x| x < 0), "no span with r < 0");
    assert!(th.iter().any(|&x| x > half_pi), "no span with θ > π/2");
    assert!(sin2.iter().any(|&x| x <= 0), "no span with sin2 <= 0");
    for k in [2, 4] {
        let m = read_manifest(&set(k)).unwrap();
        let ovf = words(&set(k), "ovf.hex", rtl_model::config::NREG as u32 + 1);
        let n_bit = 1i128 << RegId::N.index();
        assert!(
            ovf.iter().any(|o| o & n_bit != 0),
            "{:?}: no N overflow",
            m.design.method
        );
    }
}

#[test]
fn method_rtl_lints_clean_but_for_the_readme_waivers() {
    if !require_tools(&["verilator"]) {
        return;
    }
    let waived: Vec<&str> = rtl_model::back::LINT_WAIVERS
        .iter()
        .map(|(w, _)| *w)
        .collect();
    for name in ["nlerp", "recurrence"] {
        let dp = datapath(&committed(name));
        let tmp = tempfile::tempdir().unwrap();
        let mut files = Vec::new();
        for m in rtl_model::back::modules(&dp).unwrap() {
            let p = tmp.path().join(m.file);
            std::fs::write(&p, &m.text).unwrap();
            files.push(p);
        }
        let issues = toolchain::verilator_lint(&files, rtl_model::back::TOP, &waived).unwrap();
        assert!(issues.is_empty(), "{name}: {issues:#?}");
    }
}

#[test]
fn method_mutants_fail_the_testbench_in_the_file_that_pins_them() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let cases = [
        ("recurrence", Mutation::Rounding(RegId::Cx), "cos"),
        ("recurrence", Mutation::Rounding(RegId::Th), "th"),
        ("recurrence", Mutation::Narrower(RegId::Rn), "n"),
        ("recurrence", Mutation::Rounding(RegId::VecV), "v"),
        ("recurrence", Mutation::ExtraLatency, "pix0"),
        ("nlerp", Mutation::Rounding(RegId::Dl), "dl"),
        ("nlerp", Mutation::Narrower(RegId::Lerp), "n"),
        ("nlerp", Mutation::Rounding(RegId::NyY), "n"),
        ("nlerp", Mutation::Narrower(RegId::NyY), "n"),
        ("nlerp", Mutation::Rounding(RegId::NyXy2), "n"),
        ("recurrence", Mutation::Rounding(RegId::RsY), "rs_y"),
        ("recurrence", Mutation::Narrower(RegId::RsX), "rs_x"),
    ];
    std::thread::scope(|s| {
        for (name, m, file) in cases {
            s.spawn(move || {
                let v = cosim(&committed(name), Some(m));
                assert!(!v.pass, "{name} {m:?} passed:\n{}", v.log);
                let c = counts(&v.log);
                assert!(
                    c.iter().any(|(n, _, mis)| n == file && *mis > 0),
                    "{name} {m:?}: {file}.hex clean\n{}",
                    v.log
                );
            });
        }
    });
}

/// `spanshade rtl` writes a method's RTL: the recurrence's setup stage holds the CORDIC's
/// arctangent ROM and the rsqrt unit's seed ROM, nlerp's iteration stage its per-pixel unit, and
/// the design file keeps the method and its unit.
#[test]
fn spanshade_rtl_writes_the_methods_rtl() {
    for (method, rsqrt, setup_has, iter_has) in [
        ("recurrence", "4,1", ["atan_rom", "rsq_rom"], "rne_x"),
        ("nlerp", "5,2", ["dle_x", "dt_rom"], "ny_rom"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("rtl");
        cmd()
            .args(["rtl", "--method", method, "--rsqrt", rsqrt, "--out"])
            .arg(&out)
            .assert()
            .success();
        let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap();
        let setup = read("spanshade_setup.v");
        for s in setup_has {
            assert!(setup.contains(s), "{method}: no {s} in the setup stage");
        }
        assert!(
            read("spanshade_iter.v").contains(iter_has),
            "{method}: {iter_has}"
        );
        let design = read("design.toml");
        assert!(
            design.contains(&format!("method = \"{method}\""))
                && design.contains(&format!("rsqrt = \"{rsqrt}\"")),
            "{design}"
        );
    }
}
