//! The committed example traces: regenerated from the exact commands in traces/README.md they
//! must match byte for byte (so a trace carries nothing run-dependent), and GTKWave's own
//! `vcd2fst` must accept each (skipped, saying so, where GTKWave is not installed).

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::require_tools;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `spanshade trace ...` line of traces/README.md.
fn readme_commands() -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(root().join("traces/README.md")).unwrap();
    text.lines()
        .filter(|l| l.starts_with("spanshade trace "))
        .map(|l| l.split_whitespace().skip(1).map(String::from).collect())
        .collect()
}

#[test]
fn committed_traces_regenerate_byte_for_byte() {
    let cmds = readme_commands();
    assert!(cmds.len() >= 3);
    let scratch = tempfile::tempdir().unwrap();
    for args in cmds {
        let args: Vec<String> = args
            .into_iter()
            .map(|a| match a.strip_prefix("traces/") {
                Some(name) => scratch.path().join(name).to_string_lossy().into_owned(),
                None => a,
            })
            .collect();
        let o = Command::new(env!("CARGO_BIN_EXE_spanshade"))
            .args(&args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let vcd = PathBuf::from(&args[args.iter().position(|a| a == "--out").unwrap() + 1]);
        for fresh in [vcd.clone(), vcd.with_extension("gtkw")] {
            let name = fresh.file_name().unwrap();
            let committed = root().join("traces").join(name);
            let want = std::fs::read(&committed)
                .unwrap_or_else(|_| panic!("{} is committed", committed.display()));
            assert!(
                std::fs::read(&fresh).unwrap() == want,
                "{} differs from a fresh run",
                committed.display()
            );
        }
    }
}

/// Needs GTKWave (`apt-get install gtkwave`); CI installs it.
#[test]
fn gtkwave_vcd2fst_accepts_every_committed_trace() {
    if !require_tools(&["vcd2fst"]) {
        return;
    }
    let scratch = tempfile::tempdir().unwrap();
    let dir = root().join("traces");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "vcd") {
            let fst = scratch
                .path()
                .join(Path::new(p.file_name().unwrap()).with_extension("fst"));
            let o = Command::new("vcd2fst").arg(&p).arg(&fst).output().unwrap();
            assert!(
                o.status.success(),
                "vcd2fst rejects {}: {}",
                p.display(),
                String::from_utf8_lossy(&o.stderr)
            );
            assert!(std::fs::metadata(&fst).unwrap().len() > 0);
            n += 1;
        }
    }
    assert!(n >= 3);
}
