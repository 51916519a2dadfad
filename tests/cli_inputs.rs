//! Inputs that were accepted and then silently wrong (issue #10 part 3): each reproduction is
//! now either right or a usage error naming the flag.

mod common;
use common::*;

fn csv_rows(o: &std::process::Output) -> Vec<Vec<String>> {
    stdout(o)
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

#[test]
fn huge_and_tiny_vectors_are_normalised_not_zeroed() {
    for nl in ["1e300,1e300,0", "1e-300,1e-300,0", "4e-320,4e-320,0"] {
        let o = spanshade(&[
            "span", "--nl", nl, "--np", "0,1,0", "--len", "8", "--format", "csv",
        ]);
        assert!(o.status.success(), "{nl}: {}", stderr(&o));
        let rows = csv_rows(&o);
        let n_x: f64 = rows[0][2].parse().unwrap();
        let n_y: f64 = rows[0][3].parse().unwrap();
        assert!(
            (n_x - 0.5f64.sqrt()).abs() < 1e-3,
            "{nl}: N0 = {n_x}, {n_y}"
        );
        assert!(
            (n_y - 0.5f64.sqrt()).abs() < 1e-3,
            "{nl}: N0 = {n_x}, {n_y}"
        );
    }
}

#[test]
fn zero_and_non_finite_vectors_are_refused() {
    for nl in ["0,0,0", "1e309,0,0", "nan,0,0", "inf,1,0"] {
        assert_fails_naming(
            &["span", "--nl", nl, "--np", "0,1,0", "--len", "4"],
            2,
            "--nl",
        );
    }
}

#[test]
fn lengths_beyond_u32_or_zero_are_range_errors_not_casts() {
    for len in ["4294967297", "0", "1e3"] {
        assert_fails_naming(
            &[
                "trace",
                "--out",
                "/nonexistent/x.vcd",
                "--nl",
                "1,0,0",
                "--np",
                "0,1,0",
                "--len",
                len,
            ],
            2,
            "--len",
        );
        assert_fails_naming(
            &["span", "--nl", "1,0,0", "--np", "0,1,0", "--len", len],
            2,
            "--len",
        );
    }
}

#[test]
fn shared_workload_flags_have_one_range_in_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let vcd = dir.path().join("t.vcd");
    let gold = dir.path().join("g");
    let commands: [Vec<&str>; 3] = [
        vec!["sweep", "--frac", "10", "-q"],
        vec!["trace", "--out", vcd.to_str().unwrap()],
        vec!["golden", "--out", gold.to_str().unwrap()],
    ];
    for cmd in &commands {
        for (flag, v) in [
            ("--max-angle", "0"),
            ("--max-angle", "180"),
            ("--max-angle", "-5"),
            ("--max-angle", "nan"),
            ("--max-len", "1"),
            ("--max-len", "4294967296"),
            ("--spans", "0"),
            ("--spans", "10000001"),
        ] {
            let mut a = cmd.clone();
            a.extend([flag, v]);
            assert_fails_naming(&a, 2, flag);
        }
    }
    // above the unit's max length: an error for the commands with a fixed unit (sweep sizes its
    // unit for the workload)
    for cmd in &commands[1..] {
        let mut a = cmd.clone();
        a.extend(["--max-len", "300"]);
        assert_fails_naming(&a, 2, "--max-len 300");
    }
    assert!(!gold.exists() && !vcd.exists());
}

#[test]
fn repeated_axis_values_and_vary_keys_are_usage_errors() {
    for (args, needle) in [
        (vec!["--h", "exact,exact"], "`exact` is listed twice"),
        (
            vec!["--iter", "fdiff,horner,fdiff"],
            "`fdiff` is listed twice",
        ),
        (vec!["--rounding", "trunc,trunc"], "`trunc`"),
        (vec!["--frac", "8,9,8"], "8 is listed twice"),
        (
            vec!["--vary", "W.frac=8..=9", "--vary", "W.frac=10..=12"],
            "--vary W.frac is given twice",
        ),
        (vec!["--frac", "0..=9223372036854775806"], "more than 4096"),
    ] {
        let mut a = vec!["sweep", "-q"];
        a.extend(args);
        assert_fails_naming(&a, 2, needle);
    }
}

#[test]
fn dt_is_sized_for_a_long_unit_and_a_short_dt_is_refused_naming_the_bits() {
    // 1/39999 rounds to 0 in 14 fraction bits: every pixel was Nl = (1, 0, 0). Now --frac and
    // --unit-max-len size dt for the unit's max_len and the span turns towards Np = (0, 1, 0).
    for extra in [&["--frac", "14"][..], &[][..]] {
        let mut a = vec![
            "span",
            "--nl",
            "1,0,0",
            "--np",
            "0,1,0",
            "--len",
            "40000",
            "--unit-max-len",
            "40000",
            "--format",
            "csv",
        ];
        a.extend(extra);
        let o = spanshade(&a);
        assert!(o.status.success(), "{}", stderr(&o));
        let rows = csv_rows(&o);
        let last = rows.last().unwrap();
        let (x, y): (f64, f64) = (last[2].parse().unwrap(), last[3].parse().unwrap());
        assert!(
            x < 0.95 && y > 0.5,
            "{extra:?}: last pixel {x}, {y} did not move off Nl"
        );
    }
    // an explicit dt too short for the unit: refused, naming the bits it needs
    assert_fails_naming(
        &["config", "--unit-max-len", "40000", "--fmt", "dt=u16f14"],
        2,
        "at least 15 fraction bits",
    );
    let o = spanshade(&["config", "--unit-max-len", "1048576"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("dt = \"u22f21\""), "{}", stdout(&o));
}

#[test]
fn an_antiparallel_span_and_zero_n_pixels_are_reported_not_folded_into_error_0() {
    let args = [
        "span", "--nl", "1,0,0", "--np", "-1,0,0", "--len", "3", "--h", "cheb2",
    ];
    let o = spanshade(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(!out.contains("max err_vec 0 "), "{out}");
    assert!(out.contains("antiparallel span"), "{out}");
    assert!(
        out.contains("1 pixel(s) with N = 0 (no direction): i = 1"),
        "{out}"
    );
    let mut j = args.to_vec();
    j.extend(["--format", "json"]);
    let doc: serde_json::Value = serde_json::from_str(&stdout(&spanshade(&j))).unwrap();
    assert_eq!(doc["antiparallel"], true);
    assert_eq!(doc["zero_n_pixels"], serde_json::json!([1]));
    assert!(doc["max_err_vec"].is_null(), "{}", doc["max_err_vec"]);
    // an ordinary span says neither
    let o = spanshade(&["span", "--nl", "1,0,0", "--np", "0,1,0", "--len", "5"]);
    let out = stdout(&o);
    assert!(
        !out.contains("antiparallel") && !out.contains("N = 0"),
        "{out}"
    );
}

#[test]
fn sweep_rows_count_pixels_whose_n_is_zero() {
    // N = s3f-1 has a step of 2: every unit normal rounds to the zero vector
    for (fmt, zero) in [("N=s3f-1", true), ("N=s24f22", false)] {
        let o = spanshade(&[
            "sweep", "--spans", "20", "--fmt", fmt, "--format", "csv", "-q",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = stdout(&o);
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        let at = |c: &str| row[header.iter().position(|h| *h == c).unwrap()];
        let n: u64 = at("zero_n_pixels").parse().unwrap();
        assert_eq!(n > 0, zero, "{fmt}: {n}");
        if zero {
            assert_eq!(at("zero_n_pixels"), at("pixels"));
        }
    }
}
