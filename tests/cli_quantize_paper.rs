//! The `quantize` and `paper` commands as a user runs them.

mod common;
use common::*;

#[test]
fn quantize_csv_has_the_documented_columns_and_bits() {
    let o = spanshade(&["quantize", "s16f14", "0.7071", "-1", "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("format,value,raw,hex,quantized,error,overflow")
    );
    assert!(lines
        .next()
        .unwrap()
        .starts_with("s16f14,0.7071,11585,0x2d41,0.70709228515625,"));
    assert!(lines
        .next()
        .unwrap()
        .starts_with("s16f14,-1,-16384,0xc000,-1.0,0.0,no"));
}

#[test]
fn quantize_reports_overflow_with_the_modes_result() {
    let o = spanshade(&[
        "quantize",
        "u8f4",
        "20",
        "--overflow",
        "wrap",
        "--format",
        "csv",
    ]);
    assert!(o.status.success());
    // 20 * 16 = 320 = 0x140, the low 8 bits are 0x40 = 64 = 4.0
    assert!(
        stdout(&o).contains("u8f4,20,64,0x40,4.0,-16.0,wrap"),
        "{}",
        stdout(&o)
    );
    assert!(stderr(&o).contains("overflows"));
}

#[test]
fn quantize_rejects_bad_formats_and_values_by_name() {
    for (fmt, needle) in [
        ("s0f3", "s0f3"),
        ("s65f0", "s65f0"),
        ("x16f4", "x16f4"),
        ("s16f999", "s16f999"),
    ] {
        assert_fails_naming(&["quantize", fmt, "1"], 2, needle);
    }
    for v in ["abc", "nan", "1e400"] {
        assert_fails_naming(&["quantize", "s16f14", v], 2, v);
    }
}

#[test]
fn paper_csv_rows_are_computed() {
    let o = spanshade(&["paper", "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "id,claim,paper,measured,holds");
    assert_eq!(lines.len(), 15);
    for id in ["speed_midpoint", "speed_quadratic", "speed_fdiff"] {
        assert!(
            lines.iter().any(|l| l.starts_with(&format!("{id},"))),
            "{id}"
        );
    }
    let o = spanshade(&["paper", "--format", "csv", "--no-timing"]);
    assert_eq!(stdout(&o).lines().count(), 12);
    let measured = |id: &str| -> f64 {
        let line = lines
            .iter()
            .find(|l| l.starts_with(&format!("{id},")))
            .unwrap();
        let mut rdr = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(line.as_bytes());
        let rec = rdr.records().next().unwrap().unwrap();
        rec[3].parse().unwrap()
    };
    // SPEC §3's float64 orientation figures, reproduced by our own sampling
    assert!((measured("vec_err_exact") - 0.0300).abs() < 2e-4);
    assert!((measured("len_err_exact") - 0.0108).abs() < 2e-4);
    assert!((measured("len_err_cheb2") - 0.0121).abs() < 2e-4);
    assert!((measured("ang_err_exact") - 1.64).abs() < 0.01);
}

/// The table is for a terminal: every line fits 80 columns, every claim keeps its id, and the
/// notes say how the speed rows were measured.
#[test]
fn paper_table_fits_80_columns() {
    let o = spanshade(&["paper"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for line in out.lines() {
        assert!(
            line.chars().count() <= 80,
            "{} columns: {line}",
            line.chars().count()
        );
    }
    for id in ["h_err_cheb2", "ang_err_cheb3", "speed_fdiff"] {
        assert!(out.lines().any(|l| l.starts_with(id)), "{id} in\n{out}");
    }
    assert!(out.contains("cargo bench --bench paper"), "{out}");
    let o = spanshade(&["paper", "--no-timing"]);
    let out = stdout(&o);
    assert!(out.lines().all(|l| l.chars().count() <= 80), "{out}");
    assert!(!out.contains("speed"), "{out}");
    assert!(
        out.contains("\nclaims that do not hold here: h_err_cheb2, h_err_cheb3\n"),
        "{out}"
    );
}

/// The whole `paper --no-timing` table, as a reader sees it (insta snapshot; after an intended
/// change: `INSTA_UPDATE=always cargo test --release --test cli_quantize_paper`, or
/// `cargo insta review`, and say why in the commit).
#[test]
fn paper_table_snapshot() {
    let o = spanshade(&["paper", "--no-timing"]);
    assert!(o.status.success(), "{}", stderr(&o));
    insta::assert_snapshot!("paper_no_timing_table", stdout(&o));
}
