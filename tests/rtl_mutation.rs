//! The mutation check: small faults in the generated RTL (one rounding mode, one register a bit
//! narrower, one cycle of latency, saturate and wrap swapped; also inside the rsqrt unit) each make the testbench FAIL, in
//! the file that pins them. The vectors pin what they claim.

mod common;
use common::*;
use rtl_model::back::Mutation;
use rtl_model::config::RegId;
use rtl_model::Datapath;
use spanshade::toolchain;
use std::path::{Path, PathBuf};

fn set(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name)
}

/// Run the mutant of `set`'s RTL on `set`: the testbench log.
fn run_mutant(set: &Path, m: Mutation) -> toolchain::Verdict {
    let dp = Datapath::new(spanshade::golden::read_manifest(set).unwrap().design).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let mut sources = Vec::new();
    let clean = spanshade::rtl::texts(&dp, None).unwrap();
    for (name, text) in spanshade::rtl::texts(&dp, Some(m)).unwrap() {
        if name.ends_with(".v") {
            std::fs::write(tmp.path().join(name), &text).unwrap();
            sources.push(tmp.path().join(name));
        }
    }
    // a small change: the mutant differs from the clean RTL in few lines (of its modules)
    let mutant = spanshade::rtl::texts(&dp, Some(m)).unwrap();
    let changed: usize = clean
        .iter()
        .zip(&mutant)
        .filter(|((n, _), _)| n.ends_with(".v"))
        .map(|((_, a), (_, b))| a.lines().zip(b.lines()).filter(|(x, y)| x != y).count())
        .sum();
    assert!(changed > 0, "{m:?} changed nothing");
    let sim = tmp.path().join("sim");
    toolchain::icarus_compile(&sources, &sim).unwrap();
    toolchain::icarus_run(&sim, set).unwrap()
}

fn mismatched(log: &str, file: &str) -> bool {
    log.lines()
        .find(|l| l.starts_with(&format!("{file}: ")))
        .is_some_and(|l| !l.ends_with(" 0 mismatched"))
}

#[test]
fn every_mutation_fails_the_testbench() {
    if !require_tools(&["iverilog"]) {
        return;
    }
    let cases = [
        ("default", Mutation::Rounding(RegId::G), "g.hex"),
        ("default", Mutation::Narrower(RegId::W), "w0.hex"),
        ("default", Mutation::ExtraLatency, "pix0.hex"),
        ("narrow_sat", Mutation::Overflow(RegId::N), "n.hex"),
        ("narrow_wrap", Mutation::Overflow(RegId::N), "n.hex"),
        ("trunc_cheb3", Mutation::Rounding(RegId::H), "h.hex"),
        ("horner_cheb2", Mutation::Rounding(RegId::A), "n.hex"),
        // the rsqrt unit's module: a Newton rounding, a narrower seed ROM
        ("rsqrt_s6i2", Mutation::Rounding(RegId::RsY2), "rs_y2.hex"),
        ("rsqrt_s6i2", Mutation::Narrower(RegId::RsY0), "rs_y0.hex"),
        ("rsqrt_s6i2", Mutation::Rounding(RegId::RsY), "rs_y.hex"),
    ];
    std::thread::scope(|s| {
        let hs: Vec<_> = cases
            .iter()
            .map(|(name, m, file)| {
                s.spawn(move || {
                    let v = run_mutant(&set(name), *m);
                    assert!(!v.pass, "{name} {m:?} passed:\n{}", v.log);
                    assert_eq!(v.log.lines().last(), Some("FAIL"));
                    assert!(
                        mismatched(&v.log, file),
                        "{name} {m:?}: {file} clean:\n{}",
                        v.log
                    );
                })
            })
            .collect();
        for h in hs {
            h.join().unwrap();
        }
    });
}
