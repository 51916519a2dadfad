//! `spanshade fit-h` and the fitted h methods (`minimaxN@DEG`) as a user runs them.

mod common;
use common::*;
use serde_json::Value;

fn json(args: &[&str]) -> Value {
    let mut a = vec!["fit-h", "--format", "json"];
    a.extend_from_slice(args);
    let o = spanshade(&a);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    v[0].clone()
}

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} in {v}"))
}

#[test]
fn degree_two_equioscillates_and_the_lattice_beats_rounding_and_the_paper() {
    let v = json(&["--degree", "2"]);
    // the Remez evidence: 4 extrema, alternating, equal in magnitude
    let ext = v["remez"]["extrema"].as_array().unwrap();
    assert_eq!(ext.len(), 4);
    let errs: Vec<f64> = ext.iter().map(|e| f(e, "err")).collect();
    assert!(
        errs.windows(2).all(|w| w[0].signum() == -w[1].signum()),
        "{errs:?}"
    );
    let e0 = errs[0].abs();
    assert!(
        errs.iter().all(|e| (e.abs() - e0).abs() <= 1e-6 * e0),
        "{errs:?}"
    );
    assert_eq!(v["remez"]["converged"], true);
    let (fl, ro, la, pa) = (
        f(&v, "max_err_float"),
        f(&v, "max_err_rounded"),
        f(&v, "max_err_lattice"),
        f(&v, "max_err_paper"),
    );
    // measured 0.00191674, 0.00197737, 0.00196533, 0.00253759 (cheb2)
    assert!(fl < la && la <= ro && ro < pa, "{fl} {la} {ro} {pa}");
    assert!(la < 0.002, "the paper's claim for cheb2: {la}");
    assert_eq!(v["paper"]["method"], "cheb2");
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 3);
    assert_eq!(v["r_words"], 16385);
}

#[test]
fn degree_three_beats_the_cheb3_claim_only_after_the_lattice_search() {
    let v = json(&["--degree", "3"]);
    // measured: rounded 0.000407, lattice 0.000351, paper cheb3 0.000617
    assert!(f(&v, "max_err_lattice") < 0.00038);
    assert!(f(&v, "max_err_rounded") > 0.00038);
    assert!(f(&v, "max_err_paper") > 0.00038);
}

#[test]
fn the_printed_h_method_is_the_searched_words() {
    let v = json(&["--degree", "3", "--coef", "s10f8"]);
    let h = v["h_method"].as_str().unwrap();
    assert!(h.starts_with("poly:"));
    assert_eq!(v["toml"].as_str().unwrap(), format!("h = \"{h}\""));
    // the poly loads back into the same coefficient words
    let o = spanshade(&["config", "--h", h, "--fmt", "coef=s10f8"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains(&format!("h = \"{h}\"")),
        "{}",
        stdout(&o)
    );
    let c: Vec<f64> = h[5..].split(',').map(|x| x.parse().unwrap()).collect();
    let words: Vec<i64> = v["coefficient_words"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| i64::from_str_radix(w.as_str().unwrap().trim_start_matches("0x"), 16).unwrap())
        .collect();
    for (c, w) in c.iter().zip(&words) {
        let raw = (c * 256.0) as i64;
        assert_eq!(raw & 0x3ff, *w, "{c}");
    }
    // coarse coefficients: the search matters (measured 0.00396 -> 0.00059)
    assert!(f(&v, "max_err_lattice") < 0.2 * f(&v, "max_err_rounded"));
}

#[test]
fn exact_at_one_holds_and_has_one_extremum_fewer() {
    let v = json(&["--degree", "3", "--exact-at-1", "--angle-max", "60"]);
    assert_eq!(v["remez"]["extrema"].as_array().unwrap().len(), 4);
    assert_eq!(v["lattice_exact_at_1"], true);
    assert_eq!(v["r_lo"], 0.5);
    assert!(f(&v, "max_err_lattice") <= f(&v, "max_err_rounded"));
}

#[test]
fn table_and_csv_carry_the_result() {
    let o = spanshade(&["fit-h", "--degree", "2", "--angle-max", "60"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for needle in [
        "Remez exchange: converged",
        "lattice-searched",
        "paper cheb2",
        "\n--h poly:",
        "\nh = \"poly:",
    ] {
        assert!(out.contains(needle), "{needle}: {out}");
    }
    assert!(
        out.lines()
            .all(|l| l.chars().count() <= 80 && !l.ends_with(' ')),
        "{out}"
    );
    let o = spanshade(&["fit-h", "--degree", "4", "--format", "csv"]);
    let out = stdout(&o);
    let mut rdr = csv::Reader::from_reader(out.as_bytes());
    let head: Vec<String> = rdr.headers().unwrap().iter().map(String::from).collect();
    for k in [
        "max_err_float",
        "max_err_rounded",
        "max_err_lattice",
        "max_err_paper",
        "coefficients",
    ] {
        assert!(head.iter().any(|h| h == k), "{k}: {head:?}");
    }
    let row = rdr.records().next().unwrap().unwrap();
    // no paper polynomial of degree 4: an empty field
    assert_eq!(
        &row[head.iter().position(|h| h == "max_err_paper").unwrap()],
        ""
    );
    assert_eq!(
        row[head.iter().position(|h| h == "coefficients").unwrap()]
            .split(',')
            .count(),
        5
    );
}

#[test]
fn bad_fits_are_named_and_exit_2() {
    for (args, needle) in [
        (vec!["--degree", "0"], "--degree 0"),
        (vec!["--degree", "9"], "--degree 9"),
        (vec!["--degree", "2", "--angle-max", "0"], "--angle-max 0"),
        (
            vec!["--degree", "2", "--angle-max", "180"],
            "--angle-max 180",
        ),
        (vec!["--degree", "2", "--angle-max", "-30"], "no interval"),
        (
            vec!["--degree", "2", "--coef", "u15f14"],
            "--coef u15f14: coef u15f14 is too narrow",
        ),
        (
            vec!["--degree", "8", "--angle-max", "150"],
            "coef s15f14 is too narrow",
        ),
        (
            vec!["--degree", "2", "--coef", "s8f0", "--exact-at-1"],
            "exact at 1 needs",
        ),
        (vec!["--degree", "2", "--coef", "s99f2"], "--coef"),
        (
            vec!["--degree", "2", "--h", "cheb2"],
            "--h: fit-h designs h",
        ),
    ] {
        let mut a = vec!["fit-h"];
        a.extend(args);
        assert_fails_naming(&a, 2, needle);
    }
}

#[test]
fn a_sweep_with_fitted_h_runs_and_is_the_same_at_any_j() {
    let args = |j: &'static str| {
        vec![
            "sweep",
            "--h",
            "cheb2,minimax2@60,minimax3@90+exact1",
            "--frac",
            "11,13",
            "--spans",
            "300",
            "--max-angle",
            "60",
            "--format",
            "csv",
            "-j",
            j,
        ]
    };
    let one = spanshade(&args("1"));
    assert!(one.status.success(), "{}", stderr(&one));
    let two = spanshade(&args("2"));
    assert_eq!(one.stdout, two.stdout);
    let out = stdout(&one);
    assert_eq!(out.lines().count(), 1 + 6);
    assert!(out.contains("frac=13 h=minimax2@60,"), "{out}");
    assert!(out.contains("frac=11 h=minimax3@90+exact1,"), "{out}");
    // a bad fitted name is a clear error naming the flag
    assert_fails_naming(&["sweep", "--h", "minimax9@60", "--spans", "10"], 2, "--h");
    // and every command that takes an h method takes a fitted one
    let o = spanshade(&["config", "--h", "minimax2@60"]);
    assert!(stdout(&o).contains("h = \"minimax2@60\""), "{}", stderr(&o));
    let o = spanshade(&[
        "span",
        "--nl",
        "1,0,0",
        "--np",
        "0.6,0.8,0",
        "--len",
        "4",
        "--h",
        "minimax2@60",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}
