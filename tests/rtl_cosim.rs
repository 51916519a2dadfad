//! The generated RTL against the committed golden sets in Icarus Verilog (every word, every
//! cycle, every overflow flag), Verilator's lint, and the testbench's refusal of a set of
//! another design point.

mod common;
use common::*;
use rtl_model::Datapath;
use spanshade::golden::read_manifest;
use spanshade::toolchain;
use std::path::{Path, PathBuf};

fn datapath(set: &Path) -> Datapath {
    Datapath::new(read_manifest(set).unwrap().design).unwrap()
}

/// Write the RTL of `dp` (or `None` if it has no hardware) and compile it with its testbench.
fn build(dp: &Datapath, dir: &Path) -> Option<PathBuf> {
    let files = spanshade::rtl::texts(dp, None).ok()?;
    let mut sources = Vec::new();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
        if name.ends_with(".v") {
            sources.push(dir.join(name));
        }
    }
    let sim = dir.join("sim");
    toolchain::icarus_compile(&sources, &sim).unwrap();
    Some(sim)
}

#[test]
fn every_committed_set_passes_the_generated_rtl_in_icarus() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let sets = golden_sets();
    assert!(sets.len() >= 6);
    let results: Vec<(PathBuf, Option<toolchain::Verdict>)> = std::thread::scope(|s| {
        let handles: Vec<_> = sets
            .iter()
            .map(|set| {
                s.spawn(move || {
                    let tmp = tempfile::tempdir().unwrap();
                    let v = build(&datapath(set), tmp.path())
                        .map(|sim| toolchain::icarus_run(&sim, set).unwrap());
                    (set.clone(), v)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut simulated = 0;
    let mut rsqrt_sets = 0;
    for (set, v) in results {
        let m = read_manifest(&set).unwrap();
        match v {
            None => {
                // exact h has no hardware emitter: the sets the RTL cannot take, and it says why
                // (nlerp and the recurrence are built: tests/rtl_methods.rs checks them in full)
                let e = spanshade::rtl::texts(&datapath(&set), None).unwrap_err();
                assert_eq!(m.design.method, rtl_model::config::Method::Quadratic);
                assert_eq!(
                    m.design.h,
                    rtl_model::config::HMethod::Exact,
                    "{}",
                    set.display()
                );
                assert!(e.to_string().contains("cheb2"), "{e}");
            }
            Some(v) => {
                simulated += 1;
                assert!(v.pass, "{}:\n{}", set.display(), v.log);
                // every file compared, every word of N
                let n = format!("n.hex: {} compared, 0 mismatched", 3 * m.pixels);
                assert!(
                    v.log.contains(&n),
                    "{}: {n} not in\n{}",
                    set.display(),
                    v.log
                );
                let quadratic = m.design.method == rtl_model::config::Method::Quadratic;
                let mut files = vec!["accept", "pix0", "ovf", "dt"];
                if quadratic {
                    files.extend(["r", "h", "g", "p", "q", "w0", "d"]);
                }
                // the quadratic's rsqrt h (the recurrence's setup unit: tests/rtl_methods.rs)
                if let (true, Some(u)) = (quadratic, m.design.h.rsqrt()) {
                    rsqrt_sets += 1;
                    files.extend(["rs_x", "rs_y0", "rs_y"]);
                    if u.iters > 0 {
                        files.extend(["rs_y2", "rs_xy2"]);
                    }
                }
                for f in files {
                    let want = format!("{f}.hex: ");
                    let line = v.log.lines().find(|l| l.starts_with(&want)).unwrap();
                    assert!(
                        line.ends_with(" 0 mismatched") && !line.contains(": 0 compared"),
                        "{line}"
                    );
                }
            }
        }
    }
    assert!(simulated >= 6);
    assert!(rsqrt_sets >= 1, "the rsqrt unit's set is simulated");
}

#[test]
fn a_set_of_another_design_point_fails_naming_both_digests() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let sets = golden_sets();
    let default = sets.iter().find(|s| s.ends_with("default")).unwrap();
    let other = sets.iter().find(|s| s.ends_with("narrow_sat")).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let sim = build(&datapath(default), tmp.path()).unwrap();
    let v = toolchain::icarus_run(&sim, other).unwrap();
    assert!(!v.pass);
    let digest = std::fs::read_to_string(other.join("digest.hex")).unwrap();
    assert!(
        v.log.contains("another design point") && v.log.contains(digest.trim()),
        "{}",
        v.log
    );
    // a folder that is no set at all
    let v = toolchain::icarus_run(&sim, tmp.path()).unwrap();
    assert!(!v.pass && v.log.contains("cannot open"), "{}", v.log);
}

#[test]
fn verilator_lint_is_clean_but_for_the_readme_waivers() {
    if !require_tools(&["verilator"]) {
        return;
    }
    let waived: Vec<&str> = rtl_model::back::LINT_WAIVERS
        .iter()
        .map(|(w, _)| *w)
        .collect();
    for set in golden_sets() {
        let dp = datapath(&set);
        let Ok(modules) = rtl_model::back::modules(&dp) else {
            continue;
        };
        // every module's file, linted together under the top
        let tmp = tempfile::tempdir().unwrap();
        let mut files = Vec::new();
        for m in &modules {
            let file = tmp.path().join(m.file);
            std::fs::write(&file, &m.text).unwrap();
            files.push(file);
        }
        assert!(
            modules.len() >= 3,
            "{}: one module per stage",
            set.display()
        );
        let top = rtl_model::back::TOP;
        let issues = toolchain::verilator_lint(&files, top, &waived).unwrap();
        assert!(issues.is_empty(), "{}: {issues:#?}", set.display());
        // the waiver is needed, and the README says why
        let all = toolchain::verilator_lint(&files, top, &[]).unwrap();
        assert!(
            all.iter()
                .all(|l| waived.iter().any(|w| l.contains(w)) || l.contains("Exiting")),
            "{all:#?}"
        );
        let readme = rtl_model::back::readme(&dp, "x");
        for w in &waived {
            assert!(readme.contains(w));
        }
        for m in &modules {
            assert!(
                readme.contains(&format!("| `{}` | `{}` | {} |", m.file, m.name, m.stage)),
                "the README lists {}",
                m.file
            );
        }
    }
}

/// The rsqrt unit at other sizes than the committed set's (S = 2 with no Newton step under
/// trunc/wrap; S = 8 with three steps, horner, even; S = 12 with one step in narrow formats):
/// a golden set generated by `spanshade golden`, the RTL by `spanshade rtl --config` of the
/// set's design point, every rs_* file and every pixel compared in Icarus.
#[test]
fn rsqrt_units_of_other_sizes_pass_their_generated_golden_sets() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let points: [&[&str]; 3] = [
        &[
            "--h",
            "rsqrt:2,0",
            "--frac",
            "10",
            "--rounding",
            "trunc",
            "--overflow",
            "wrap",
        ],
        &[
            "--h",
            "rsqrt:8,3",
            "--frac",
            "16",
            "--iter",
            "horner",
            "--rounding",
            "even",
        ],
        &["--h", "rsqrt:12,1", "--frac", "7"],
    ];
    std::thread::scope(|s| {
        for p in points {
            s.spawn(move || {
                let tmp = tempfile::tempdir().unwrap();
                let set = tmp.path().join("set");
                let mut args = vec!["golden", "--out", set.to_str().unwrap()];
                args.extend(p);
                args.extend(["--spans", "60", "--max-len", "24", "--unit-max-len", "32"]);
                let o = spanshade(&args);
                assert!(o.status.success(), "{p:?}: {}", stderr(&o));
                // the RTL of the set's own design point, from the TOML `rtl` writes back
                let design = tmp.path().join("design.toml");
                let dp = datapath(&set);
                std::fs::write(&design, dp.config().to_toml_string()).unwrap();
                let rtl = tmp.path().join("rtl");
                let o = spanshade(&[
                    "rtl",
                    "--config",
                    design.to_str().unwrap(),
                    "--out",
                    rtl.to_str().unwrap(),
                ]);
                assert!(o.status.success(), "{p:?}: {}", stderr(&o));
                assert!(rtl.join("spanshade_rsqrt.v").is_file(), "{p:?}");
                let mut sources: Vec<PathBuf> = spanshade::rtl::sources(&rtl, &dp).unwrap();
                sources.push(rtl.join(spanshade::rtl::TESTBENCH));
                let sim = tmp.path().join("sim");
                toolchain::icarus_compile(&sources, &sim).unwrap();
                let v = toolchain::icarus_run(&sim, &set).unwrap();
                assert!(v.pass, "{p:?}:\n{}", v.log);
                let iters = dp.config().h.rsqrt().unwrap().iters;
                let mut files = vec!["rs_x", "rs_y0", "rs_y", "h", "n"];
                if iters > 0 {
                    files.extend(["rs_y2", "rs_xy2"]);
                }
                for f in files {
                    let want = format!("{f}.hex: ");
                    let line = v.log.lines().find(|l| l.starts_with(&want));
                    let line = line.unwrap_or_else(|| panic!("{p:?}: no {f} in\n{}", v.log));
                    assert!(
                        line.ends_with(" 0 mismatched") && !line.contains(": 0 compared"),
                        "{p:?}: {line}"
                    );
                }
                // the I = 0 unit has no Newton datapath
                let unit = std::fs::read_to_string(rtl.join("spanshade_rsqrt.v")).unwrap();
                assert_eq!(unit.contains("rsqty"), iters > 0, "{p:?}");
            });
        }
    });
}
