//! `spanshade span` and `spanshade config` as a user runs them.

mod common;
use common::*;

fn csv_rows(out: &str) -> Vec<csv::StringRecord> {
    csv::Reader::from_reader(out.as_bytes())
        .records()
        .map(|r| r.unwrap())
        .collect()
}

#[test]
fn fixed_point_converges_to_the_float_quadratic_at_32_fraction_bits() {
    let o = spanshade(&[
        "span", "--nl", "1,0,0", "--np", "0,1,0", "--len", "33", "--h", "exact", "--frac", "32",
        "--format", "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.starts_with(
        "i,t,n_x,n_y,n_z,raw_x,raw_y,raw_z,ref_x,ref_y,ref_z,err_vec,err_ang_deg,err_len\n"
    ));
    let rows = csv_rows(&out);
    assert_eq!(rows.len(), 33);
    let max_err = rows
        .iter()
        .map(|r| r[11].parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    // the float quadratic's own max error, from the summary on stderr
    let err = stderr(&o);
    let floor: f64 = err
        .split("nothing quantized: ")
        .nth(1)
        .and_then(|s| s.split(')').next())
        .unwrap()
        .parse()
        .unwrap();
    assert!((floor - 0.030).abs() < 1e-3, "floor {floor}");
    assert!((max_err - floor).abs() < 1e-6, "{max_err} vs {floor}");
    let last = &rows[32];
    let n: Vec<f64> = (2..5).map(|k| last[k].parse().unwrap()).collect();
    assert!(
        (n[0] - 0.0).abs() < 1e-5 && (n[1] - 1.0).abs() < 1e-5 && n[2].abs() < 1e-5,
        "{n:?}"
    );
}

#[test]
fn narrow_formats_show_their_overflows() {
    let o = spanshade(&[
        "span", "--nl", "1,0,0", "--np", "0,1,0", "--len", "16", "--fmt", "N=s8f7", "--fmt",
        "W=s6f4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("first_cycle"), "{out}");
    let summary = out.lines().last().unwrap();
    assert!(
        summary.contains("overflows: ") && summary.contains("N="),
        "{summary}"
    );
}

#[test]
fn bad_span_input_is_named_and_exits_2() {
    let base = ["span", "--nl", "1,0,0", "--np", "0,1,0"];
    fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        base.iter().chain(extra.iter()).copied().collect()
    }
    assert_fails_naming(&with(&base, &["--len", "0"]), 2, "--len");
    assert_fails_naming(&with(&base, &["--len", "257"]), 2, "--len");
    assert_fails_naming(&with(&base, &["--len", "9", "--frac", "0"]), 2, "--frac 0");
    assert_fails_naming(&with(&base, &["--len", "9", "--fmt", "Z=s8f4"]), 2, "`Z`");
    assert_fails_naming(
        &["span", "--nl", "0,0,0", "--np", "0,1,0", "--len", "3"],
        2,
        "--nl",
    );
    assert_fails_naming(
        &["span", "--nl", "1,0,0", "--np", "nan,1,0", "--len", "3"],
        2,
        "--np",
    );
    assert_fails_naming(
        &[
            "span", "--nl", "1,0,0", "--np", "-1,0,0", "--len", "3", "--h", "exact",
        ],
        2,
        "antiparallel",
    );
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "max_len = \n").unwrap();
    assert_fails_naming(
        &with(&base, &["--len", "3", "--config", bad.to_str().unwrap()]),
        2,
        "bad.toml",
    );
}

#[test]
fn a_wide_span_runs_with_a_warning() {
    let o = spanshade(&["span", "--nl", "1,0,0", "--np", "-1,0.2,0", "--len", "5"]);
    assert!(o.status.success());
    assert!(stderr(&o).contains("outside the Chebyshev fit"));
}

#[test]
fn config_prints_a_design_point_that_loads_back() {
    let o = spanshade(&[
        "config", "--frac", "20", "--h", "cheb3", "--fmt", "D=s40f38",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let cfg = rtl_model::DatapathConfig::from_toml_str(&text).unwrap();
    assert_eq!(
        cfg.formats[rtl_model::config::RegId::D].to_string(),
        "s40f38"
    );
    assert_eq!(
        cfg.formats[rtl_model::config::RegId::In].to_string(),
        "s22f20"
    );
    // and the file drives another command
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dp.toml");
    std::fs::write(&path, &text).unwrap();
    let o = spanshade(&["config", "--config", path.to_str().unwrap()]);
    assert_eq!(stdout(&o), text);
}
