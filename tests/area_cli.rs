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
            if row["stage"] == "top" {
                // the top only connects the stages (rtl_model::back): no cells of its own
                assert_eq!(row["cells"].as_u64(), Some(0), "{row}");
                continue;
            }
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

/// A tiny sweep under `--cost gates`.
const SWEEP: &[&str] = &[
    "sweep",
    "--cost",
    "gates",
    "--h",
    "cheb2",
    "--frac",
    "4..=5",
    "--max-len",
    "4",
    "--spans",
    "20",
    "--target-lsb8",
    "40",
    "--format",
    "csv",
];

#[test]
fn sweep_cost_gates_ranks_by_synthesized_cells_and_compares_with_bits() {
    if !require_tools(&["yosys"]) {
        return;
    }
    let cache = tempfile::tempdir().unwrap();
    let o = cmd()
        .args(SWEEP)
        .arg("--cache-dir")
        .arg(cache.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let mut r = csv::Reader::from_reader(&o.stdout[..]);
    let h = r.headers().unwrap().clone();
    let col = |n: &str| {
        h.iter()
            .position(|c| c == n)
            .unwrap_or_else(|| panic!("no {n}"))
    };
    let (b, g) = (col("cost_bits"), col("cost_gates"));
    assert_eq!(g, b + 1, "cost_gates follows cost_bits");
    let rows: Vec<(u64, u64)> = r
        .records()
        .map(|x| {
            let x = x.unwrap();
            (x[b].parse().unwrap(), x[g].parse().unwrap())
        })
        .collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows.iter().all(|&(bits, gates)| bits > 0 && gates > bits),
        "{rows:?}"
    );
    assert!(
        rows[1].1 > rows[0].1,
        "a fraction bit more is more gates: {rows:?}"
    );
    assert!(
        err.contains("bits vs gates: Spearman rank correlation 1.0000 over 2 design points"),
        "{err}"
    );
    assert!(
        err.contains("gates, max err_vec"),
        "the answer is in gates: {err}"
    );
    assert_eq!(std::fs::read_dir(cache.path()).unwrap().count(), 2);
}

#[test]
fn sweep_cost_gates_refuses_exact_h_and_reports_a_failing_run() {
    let cache = tempfile::tempdir().unwrap();
    cmd()
        .args([
            "sweep",
            "--cost",
            "lut",
            "--h",
            "cheb2,exact",
            "--frac",
            "4",
            "--max-len",
            "4",
            "--spans",
            "5",
        ])
        .arg("--cache-dir")
        .arg(cache.path())
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "--cost lut: --h exact has no hardware",
        ));
    let bin = tempfile::tempdir().unwrap();
    let path = fake_yosys(bin.path(), "echo 'ERROR: no luck'; exit 3");
    cmd()
        .env("PATH", path)
        .args(SWEEP)
        .arg("--cache-dir")
        .arg(cache.path())
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("ERROR: no luck")
                .and(predicate::str::contains("design point h cheb2"))
                .and(predicate::str::contains("panicked").not()),
        );
}

#[test]
fn optimize_cost_gates_refuses_exact_h_and_reports_a_failing_run() {
    let cache = tempfile::tempdir().unwrap();
    cmd()
        .args([
            "optimize",
            "--cost",
            "gates",
            "--h",
            "exact",
            "--max-len",
            "8",
            "--spans",
            "20",
        ])
        .arg("--cache-dir")
        .arg(cache.path())
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "--cost gates: --h exact has no hardware",
        ));
    let bin = tempfile::tempdir().unwrap();
    let path = fake_yosys(bin.path(), "echo 'ERROR: optimize broke it'; exit 1");
    cmd()
        .env("PATH", path)
        .args([
            "optimize",
            "--cost",
            "lut",
            "--h",
            "cheb2",
            "--max-len",
            "8",
            "--spans",
            "20",
            "--quiet",
        ])
        .arg("--cache-dir")
        .arg(cache.path())
        .assert()
        .failure()
        .stderr(
            predicate::str::contains("ERROR: optimize broke it")
                .and(predicate::str::contains("design point h cheb2"))
                .and(predicate::str::contains("panicked").not()),
        );
}
