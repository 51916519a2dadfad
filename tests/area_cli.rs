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

/// The stage rows of one flow, and its total row.
fn stages_and_total<'a>(
    rows: &'a [serde_json::Value],
    flow: &str,
) -> (Vec<&'a serde_json::Value>, &'a serde_json::Value) {
    let r: Vec<_> = rows.iter().filter(|r| r["flow"] == flow).collect();
    let (total, stages): (Vec<_>, Vec<_>) = r.into_iter().partition(|r| r["stage"] == "total");
    assert_eq!(total.len(), 1, "one {flow} total row");
    (stages, total[0])
}

#[test]
fn area_counts_cells_per_stage_and_flow_and_caches_them() {
    if !require_tools(&["yosys"]) {
        return;
    }
    let cache = tempfile::tempdir().unwrap();
    let out = tempfile::tempdir().unwrap();
    let run = || {
        let o = cmd()
            .args(TINY)
            .args(["--format", "json", "--force", "--out"])
            .arg(out.path())
            .arg("--cache-dir")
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
    // The design point the rows are of, as `rtl --out` wrote it.
    let toml = std::fs::read_to_string(out.path().join("design.toml")).unwrap();
    let cfg = rtl_model::config::DatapathConfig::from_toml_str(&toml).unwrap();
    let table = spanshade::sweep::cost::stage_registers(&cfg);
    let rows: serde_json::Value = serde_json::from_slice(&first).unwrap();
    let rows = rows.as_array().unwrap();
    let n = |r: &serde_json::Value, k: &str| r[k].as_u64().unwrap_or_else(|| panic!("{k}: {r}"));
    for flow in ["gates", "lut"] {
        let (stages, total) = stages_and_total(rows, flow);
        let names: Vec<&str> = stages
            .iter()
            .map(|r| r["stage"].as_str().unwrap())
            .collect();
        assert_eq!(names, ["setup", "iteration", "top"], "{flow}");
        let mut keys = vec!["registers", "logic", "cells"];
        if flow == "lut" {
            keys.extend(["luts", "carries", "brams"]);
        }
        for k in keys {
            let sum: u64 = stages.iter().map(|r| n(r, k)).sum();
            assert_eq!(
                sum,
                n(total, k),
                "{flow}: the stages' {k} add up to the total"
            );
        }
        for r in &stages {
            assert!(r["yosys"].as_str().unwrap().starts_with("Yosys"));
            assert_eq!(n(r, "cells"), n(r, "registers") + n(r, "logic"), "{r}");
        }
        let top = stages[2];
        assert_eq!(n(top, "cells"), 0, "the top only wires the stages: {top}");
        // Flip-flops per stage are the stage's register bits from the register table: every
        // data and control bit, and of the overflow-flag word those bits Yosys cannot prove
        // constant (a unit the design has not, a register that cannot overflow).
        for (r, t) in stages.iter().zip(&table) {
            assert_eq!(r["stage"], t.stage);
            let ff = n(r, "registers");
            assert!(
                t.data <= ff && ff <= t.data + t.flag_word,
                "{flow} {}: {ff} flip-flops, the table has {} data bits + a {}-bit flag word",
                t.stage,
                t.data,
                t.flag_word
            );
            assert!(n(r, "logic") > ff / 2, "{r}");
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

/// The `gates` cells of a design point by `rtl --area --flow gates` (its total row, or its one
/// module's row).
fn gates_of(design: &[&str], cache: &Path) -> u64 {
    let o = cmd()
        .arg("rtl")
        .args(design)
        .args([
            "--area",
            "--flow",
            "gates",
            "--format",
            "json",
            "--cache-dir",
        ])
        .arg(cache)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert!(
        rows.iter().all(|r| r["flow"] == "gates"),
        "--flow gates alone"
    );
    let total = rows
        .iter()
        .find(|r| r["stage"] == "total")
        .or_else(|| (rows.len() == 1).then(|| &rows[0]))
        .expect("a total row");
    total["cells"].as_u64().unwrap()
}

/// One fraction bit more (and one bit wider, so the integer bits stay): `s8f6` -> `s9f7`.
fn one_frac_bit_wider(fmt: &str) -> String {
    let (sign, rest) = fmt.split_at(1);
    let (w, f) = rest.split_once('f').unwrap();
    let (w, f): (u32, u32) = (w.parse().unwrap(), f.parse().unwrap());
    format!("{sign}{}f{}", w + 1, f + 1)
}

/// `optimize --cost gates` on a tiny space (every register at `--frac 4` but N, max_len 4):
/// the answer's cost is in synthesized cells, an independent synthesis of the written design
/// gets the same number, and the design with N one fraction bit wider (the descent's last
/// step back) is no cheaper by gates.
#[test]
fn optimize_cost_gates_reports_synthesized_cells_no_worse_than_a_wider_neighbour() {
    if !require_tools(&["yosys"]) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    let toml = dir.path().join("answer.toml");
    let o = cmd()
        .args([
            "optimize",
            "--cost",
            "gates",
            "--h",
            "cheb2",
            "--frac",
            "4",
            "--free",
            "N",
            "--max-len",
            "4",
            "--spans",
            "20",
            "--target-lsb8",
            "40",
            "--format",
            "json",
            "--quiet",
            "--output",
        ])
        .arg(&toml)
        .arg("--cache-dir")
        .arg(&cache)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let s = &doc["summary"];
    assert_eq!(s["cost_model"], "gates", "{s}");
    let cost = s["cost"].as_u64().unwrap();
    let start = s["start_cost"].as_u64().unwrap();
    assert!(cost > 0 && cost <= start, "answer {cost} vs start {start}");
    let n = doc["registers"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["register"] == "N")
        .expect("an N row")["format"]
        .as_str()
        .unwrap()
        .to_string();
    let t = toml.to_str().unwrap();
    let fresh = dir.path().join("fresh");
    assert_eq!(
        gates_of(&["--config", t], &fresh),
        cost,
        "an independent synthesis of the answer gets the reported cells"
    );
    let wider = format!("N={}", one_frac_bit_wider(&n));
    let alt = gates_of(&["--config", t, "--fmt", &wider], &cache);
    assert!(
        alt >= cost,
        "--fmt {wider}: {alt} gates < the answer's {cost}"
    );
}

#[test]
fn the_yosys_timeout_and_the_flows_are_validated_flags() {
    for (args, needle) in [
        (&["--yosys-timeout", "0"][..], "--yosys-timeout"),
        (&["--flow", "asic"][..], "--flow"),
    ] {
        cmd().args(TINY).args(args).assert().code(2).stderr(
            predicate::str::contains(needle).and(predicate::str::contains("panicked").not()),
        );
    }
}

/// `--quiet` drops the progress and the notes, never a result: the sweep's answer and its
/// bits-vs-synthesis report stay (on stderr beside CSV), and optimize's summary too.
#[test]
fn quiet_keeps_the_requested_reports() {
    if !require_tools(&["yosys"]) {
        return;
    }
    let cache = tempfile::tempdir().unwrap();
    let o = cmd()
        .args(SWEEP)
        .arg("--quiet")
        .arg("--cache-dir")
        .arg(cache.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("bits vs gates: Spearman rank correlation")
            && err.contains("cheapest meeting the target"),
        "{err}"
    );
    assert!(!err.contains("synthesizing"), "a note under --quiet: {err}");
    let o = cmd()
        .args([
            "optimize",
            "--h",
            "exact",
            "--max-len",
            "32",
            "--spans",
            "200",
            "--format",
            "csv",
            "--quiet",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("target: ") && err.contains("cost: "), "{err}");
}
