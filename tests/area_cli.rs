//! `spanshade rtl --area` (Yosys): cell counts per flow, the cache, and every way a Yosys run
//! can go wrong — failing, timing out, printing no counts — reported with the design point and
//! the log's last lines, never as zero area. The real-Yosys tests use a tiny design point.

mod common;
use common::{cmd, require_tools};
use predicates::prelude::*;
use std::os::unix::fs::PermissionsExt;
use std::path::Path;

/// A tiny buildable design point (a few seconds per flow).
const TINY: &[&str] = &[
    "rtl",
    "--h",
    "cheb2",
    "--frac",
    "4",
    "--unit-max-len",
    "4",
    "--area",
];

#[test]
fn area_counts_cells_per_flow_and_caches_them() {
    if !require_tools(&["yosys"]) {
        return;
    }
    let cache = tempfile::tempdir().unwrap();
    let run = || {
        let o = cmd()
            .args(TINY)
            .args(["--format", "json", "--cache-dir"])
            .arg(cache.path())
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (o.stdout, String::from_utf8_lossy(&o.stderr).into_owned())
    };
    let (first, notes) = run();
    assert!(
        notes.contains("flow gates: synth") && notes.contains("flow lut: synth_ice40"),
        "{notes}"
    );
    let rows: serde_json::Value = serde_json::from_slice(&first).unwrap();
    let rows = rows.as_array().unwrap();
    for flow in ["gates", "lut"] {
        let r: Vec<_> = rows.iter().filter(|r| r["flow"] == flow).collect();
        assert!(!r.is_empty(), "no {flow} rows");
        for row in r {
            assert!(row["yosys"].as_str().unwrap().starts_with("Yosys"));
            assert!(row["registers"].as_u64().unwrap() > 50, "{row}");
            assert!(row["logic"].as_u64().unwrap() > row["registers"].as_u64().unwrap());
        }
    }
    let files = std::fs::read_dir(cache.path()).unwrap().count();
    assert_eq!(files, 2, "one cache file per flow");
    let (second, _) = run();
    assert_eq!(first, second, "the cached result is the same");
}

#[test]
fn exact_h_has_no_area() {
    let cache = tempfile::tempdir().unwrap();
    cmd()
        .args(["rtl", "--h", "exact", "--area", "--cache-dir"])
        .arg(cache.path())
        .assert()
        .failure()
        .stderr(predicate::str::contains("exact").and(predicate::str::contains("panicked").not()));
}

/// A fake `yosys` on the PATH that answers `-V` and then runs `body`.
fn fake_yosys(dir: &Path, body: &str) -> std::ffi::OsString {
    let p = dir.join("yosys");
    std::fs::write(
        &p,
        format!("#!/bin/sh\nif [ \"$1\" = \"-V\" ]; then echo 'Yosys 0.0 (fake)'; exit 0; fi\ncat >/dev/null\n{body}\n"),
    )
    .unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    let mut path = dir.as_os_str().to_owned();
    path.push(":");
    path.push(std::env::var_os("PATH").unwrap_or_default());
    path
}

fn fails_with(body: &str, extra: &[&str], needles: &[&str]) {
    let bin = tempfile::tempdir().unwrap();
    let cache = tempfile::tempdir().unwrap();
    let path = fake_yosys(bin.path(), body);
    let a = cmd()
        .env("PATH", path)
        .args(TINY)
        .args(extra)
        .arg("--cache-dir")
        .arg(cache.path())
        .assert()
        .failure()
        .stderr(predicate::str::contains("panicked").not());
    let err = String::from_utf8_lossy(&a.get_output().stderr).into_owned();
    for n in needles {
        assert!(err.contains(n), "no `{n}` in:\n{err}");
    }
    assert!(
        err.contains("design point h cheb2"),
        "names the design point:\n{err}"
    );
    assert_eq!(
        std::fs::read_dir(cache.path()).unwrap().count(),
        0,
        "nothing cached"
    );
}

#[test]
fn a_failing_yosys_run_is_reported_with_its_log() {
    fails_with(
        "echo 'ERROR: something broke in abc'; exit 1",
        &[],
        &["failed", "ERROR: something broke in abc"],
    );
}

#[test]
fn a_yosys_run_that_times_out_is_an_error() {
    fails_with(
        "echo 'still thinking'; sleep 30",
        &["--yosys-timeout", "1"],
        &["timed out after 1 s", "still thinking"],
    );
}

#[test]
fn a_yosys_run_without_counts_is_an_error_not_zero_area() {
    fails_with(
        "echo 'End of script.'; exit 0",
        &[],
        &["no `stat -json` output", "End of script."],
    );
    fails_with(
        "printf '%s\\n' '{ \"modules\": { \"spanshade_dp\": { \"num_cells_by_type\": {} } } }'; exit 0",
        &[],
        &["counts no cells"],
    );
}

#[test]
fn a_missing_yosys_is_named() {
    let empty = tempfile::tempdir().unwrap();
    cmd()
        .env("PATH", empty.path())
        .args(TINY)
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("`yosys` is not on the PATH")
                .and(predicate::str::contains("apt-get install -y yosys")),
        );
}
