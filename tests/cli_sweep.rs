//! `spanshade sweep` as a user runs it: snapshot, determinism, convergence, stopping, errors.

mod common;
use common::*;
use std::path::Path;

const SMALL: &[&str] = &[
    "sweep",
    "--spans",
    "60",
    "--max-len",
    "64",
    "--frac",
    "10..=12",
    "--h",
    "exact,cheb3",
    "--iter",
    "fdiff,horner",
    "--target-lsb8",
    "4",
    "--format",
    "csv",
    "-q",
];

fn csv_records(text: &str) -> (csv::StringRecord, Vec<csv::StringRecord>) {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let h = r.headers().unwrap().clone();
    (h, r.records().map(|x| x.unwrap()).collect())
}

fn col(h: &csv::StringRecord, name: &str) -> usize {
    h.iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

/// A small sweep's CSV, pinned. Regenerate with `UPDATE_SNAPSHOTS=1 cargo test` after an
/// intended change of the model or the metrics (and say so in the commit).
#[test]
fn small_sweep_csv_matches_its_snapshot() {
    let o = spanshade(SMALL);
    assert!(o.status.success(), "{}", stderr(&o));
    let got = stdout(&o);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots/sweep_small.csv");
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(&path, &got).unwrap();
    }
    let want =
        std::fs::read_to_string(&path).expect("snapshot exists (UPDATE_SNAPSHOTS=1 to create)");
    assert_eq!(got, want);
}

#[test]
fn output_is_byte_identical_across_runs_and_thread_counts() {
    let run = |jobs: &str| {
        let mut a: Vec<&str> = SMALL.to_vec();
        a.extend(["-j", jobs]);
        let o = spanshade(&a);
        assert!(o.status.success());
        o.stdout
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    assert_eq!(one, run("3"));
    assert_eq!(one, spanshade(SMALL).stdout);
}

#[test]
fn csv_and_json_carry_the_documented_fields() {
    let (h, rows) = csv_records(&stdout(&spanshade(SMALL)));
    for c in [
        "config",
        "fmt_N",
        "fmt_W",
        "fmt_D",
        "fmt_G",
        "fmt_P",
        "fmt_Q",
        "h",
        "iter",
        "rounding",
        "overflow",
        "cost_bits",
        "max_err_vec",
        "mean_err_vec",
        "rms_err_vec",
        "p999_err_vec",
        "max_err_ang_deg",
        "max_err_len",
        "max_err_lsb8",
        "overflows",
        "floor_max_err_vec",
        "bound_err_vec",
        "pixels",
        "pareto",
        "meets_target",
    ] {
        col(&h, c);
    }
    assert_eq!(rows.len(), 12);
    let mut a: Vec<&str> = SMALL.to_vec();
    a.pop();
    a.pop();
    a.pop();
    a.extend(["--format", "json", "-q"]);
    let json: serde_json::Value = serde_json::from_slice(&spanshade(&a).stdout).unwrap();
    let arr = json.as_array().unwrap();
    assert_eq!(arr.len(), 12);
    for name in h.iter() {
        assert!(arr[0].get(name).is_some(), "json lacks {name}");
    }
}

#[test]
fn many_fraction_bits_reach_the_floor_and_the_bound_holds() {
    let o = spanshade(&[
        "sweep",
        "--spans",
        "200",
        "--frac",
        "26..=32",
        "--h",
        "exact,cheb2",
        "--format",
        "csv",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (h, rows) = csv_records(&stdout(&o));
    let f = |r: &csv::StringRecord, c: &str| -> f64 { r[col(&h, c)].parse().unwrap() };
    for r in &rows {
        let frac: u32 = r[col(&h, "label")].split_whitespace().next().unwrap()[5..]
            .parse()
            .unwrap();
        if frac >= 28 {
            assert!(
                (f(r, "max_err_vec") - f(r, "floor_max_err_vec")).abs() < 1e-6,
                "{r:?}"
            );
        }
        assert!(f(r, "bound_err_vec") >= f(r, "max_err_vec"), "{r:?}");
    }
}

#[test]
fn error_falls_with_bits_in_the_default_sweep() {
    let o = spanshade(&["sweep", "--format", "csv", "-q"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (h, rows) = csv_records(&stdout(&o));
    let exact: Vec<f64> = rows
        .iter()
        .filter(|r| &r[col(&h, "h")] == "exact")
        .map(|r| r[col(&h, "max_err_vec")].parse().unwrap())
        .collect();
    assert!(exact.len() > 10);
    assert!(exact[0] > 100.0 * exact[exact.len() - 1]);
    let floor: f64 = rows.iter().find(|r| &r[col(&h, "h")] == "exact").unwrap()
        [col(&h, "floor_max_err_vec")]
    .parse()
    .unwrap();
    assert!(exact[exact.len() - 1] < 1.01 * floor);
    assert!(rows.iter().any(|r| &r[col(&h, "meets_target")] == "yes"));
}

#[test]
fn a_stopped_sweep_leaves_only_a_partial_file_never_the_final_name() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    let partial = dir.path().join("sweep.csv.partial");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_spanshade"))
        .args([
            "sweep",
            "--spans",
            "3000",
            "--frac",
            "8..=40",
            "--h",
            "exact,cheb2,cheb3",
            "--iter",
            "fdiff,horner",
            "--format",
            "csv",
            "-q",
            "-j",
            "1",
            "--output",
        ])
        .arg(&out)
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while !partial.exists() && start.elapsed() < std::time::Duration::from_secs(60) {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(100));
    let finished_early = child.try_wait().unwrap().is_some();
    child.kill().ok();
    child.wait().unwrap();
    assert!(
        !finished_early,
        "the sweep ended before it could be stopped; make it longer"
    );
    assert!(
        !out.exists(),
        "an unfinished sweep must not leave a file under the final name"
    );
    let text = std::fs::read_to_string(&partial).expect("a partial file was written");
    let (h, rows) = csv_records(&text);
    assert_eq!(h.get(0), Some("config"));
    assert!(!rows.is_empty() && rows.len() < 198, "{} rows", rows.len());
    for r in &rows {
        assert_eq!(r.len(), h.len());
    }
    assert!(text.ends_with('\n'));
}

#[test]
fn a_finished_sweep_renames_its_output_into_place_and_removes_the_partial() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.csv");
    let o = spanshade(&[
        "sweep",
        "--spans",
        "40",
        "--frac",
        "8..=9",
        "--h",
        "cheb2",
        "--format",
        "csv",
        "-q",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.exists());
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names, ["s.csv"], "no .partial or temporary file is left");
}

#[test]
fn bad_sweep_flags_are_named_and_exit_2() {
    for (args, needle) in [
        (vec!["--frac", "5..=3"], "--frac"),
        (vec!["--frac", "3..3"], "--frac"),
        (vec!["--vary", "Z.frac=1..=3"], "`Z`"),
        (vec!["--max-angle", "180"], "--max-angle"),
        (vec!["--max-angle", "0"], "--max-angle"),
        (vec!["--max-angle", "-5"], "--max-angle"),
        (vec!["--max-len", "1"], "--max-len"),
        (vec!["--target-lsb8", "0"], "--target-lsb8"),
        (vec!["--target-ang-deg", "-1"], "--target-ang-deg"),
        (vec!["--output", "/nonexistent-dir/x.csv"], "--output"),
        (vec!["--plot", "x.gif"], "--plot"),
        (vec!["--h", "cheb7"], "--h"),
        (vec!["--h", "exact,rsqrt:13,1"], "seed bits 2 to 12"),
        (vec!["--h", "rsqrt:6,5"], "Newton steps 0 to 4"),
    ] {
        let mut a = vec!["sweep"];
        a.extend(args);
        assert_fails_naming(&a, 2, needle);
    }
}

/// The rsqrt unit is a sweep axis beside the other h methods (`rsqrt:S,I` keeps its comma), its
/// formats are columns, and its error falls with the register bits.
#[test]
fn rsqrt_h_methods_sweep_beside_exact() {
    let o = spanshade(&[
        "sweep",
        "--spans",
        "40",
        "--max-len",
        "32",
        "--frac",
        "8,14",
        "--h",
        "exact,rsqrt:6,1,rsqrt:8,2",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (h, rows) = csv_records(&stdout(&o));
    let hs: Vec<&str> = rows.iter().map(|r| &r[col(&h, "h")]).collect();
    assert_eq!(
        hs,
        [
            "exact",
            "rsqrt:6,1",
            "rsqrt:8,2",
            "exact",
            "rsqrt:6,1",
            "rsqrt:8,2"
        ]
    );
    let err = |i: usize| rows[i][col(&h, "max_err_vec")].parse::<f64>().unwrap();
    let cost = |i: usize| rows[i][col(&h, "cost_bits")].parse::<u64>().unwrap();
    assert_eq!(&rows[4][col(&h, "fmt_rs_y")], "u15f14");
    for k in [1, 2] {
        assert!(err(k + 3) < err(k) / 4.0, "rsqrt error falls with bits");
        assert!(
            cost(k) > cost(0),
            "the unit costs bits; exact has no hardware"
        );
    }
    assert!(
        cost(2) > cost(1),
        "a bigger ROM and a second Newton step cost more"
    );
}

#[test]
fn plots_are_written_as_svg_and_png() {
    let dir = tempfile::tempdir().unwrap();
    for (name, magic) in [("p.svg", &b"<svg"[..]), ("p.png", &b"\x89PNG"[..])] {
        let path = dir.path().join(name);
        let o = spanshade(&[
            "sweep",
            "--spans",
            "40",
            "--frac",
            "8..=12",
            "--workload",
            "grid",
            "-q",
            "--target-lsb8",
            "2",
            "--plot",
            path.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let bytes = std::fs::read(&path).unwrap();
        assert!(bytes.len() > 2000, "{name}: {} bytes", bytes.len());
        let head = if name.ends_with("svg") {
            String::from_utf8_lossy(&bytes)
                .find("<svg")
                .map(|i| &bytes[i..])
                .unwrap()
                .to_vec()
        } else {
            bytes.clone()
        };
        assert!(head.starts_with(magic), "{name}");
    }
}
