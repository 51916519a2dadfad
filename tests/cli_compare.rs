//! `spanshade compare` keeps the README's methods comparison honest: on a small workload its
//! uniform answer per method is the cheapest point `sweep` finds meeting the level over the
//! same candidates and --frac, its optimizer answer is what `optimize` gives for that method
//! and level, and the ratios are against the cheapest method. Also its picture and bad input.

mod common;

use common::{assert_fails_naming, spanshade, stderr, stdout};

const SMALL: [&str; 4] = ["--spans", "100", "--max-len", "16"];

fn json(args: &[&str]) -> serde_json::Value {
    let o = spanshade(args);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("JSON output")
}

fn args<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    let mut v = head.to_vec();
    v.extend(SMALL);
    v.extend(tail);
    v
}

/// The cheapest sweep row meeting `level` (no overflow), as (cost, frac label).
fn sweep_cheapest(frac: &str, extra: &[&str], level: f64) -> Option<(u64, String)> {
    let rows = json(&args(
        &["sweep", "-q", "--frac", frac, "--format", "json"],
        extra,
    ));
    rows.as_array()
        .unwrap()
        .iter()
        .filter(|r| {
            r["max_err_lsb8"].as_f64().unwrap() <= level && r["overflows"].as_u64() == Some(0)
        })
        .map(|r| {
            (
                r["cost_bits"].as_u64().unwrap(),
                r["label"].as_str().unwrap().to_string(),
            )
        })
        .min()
}

#[test]
fn the_uniform_answers_are_the_sweeps_and_the_optimized_ones_are_optimizes() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("c.png");
    let rows = json(&args(
        &[
            "compare",
            "-q",
            "--methods",
            "quadratic,nlerp",
            "--levels",
            "1",
            "--frac",
            "10..=16",
        ],
        &["--format", "json", "--plot", png.to_str().unwrap()],
    ));
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 2, "one level x two methods");
    // 0.3 levels is below nlerp's floor at 30 deg (0.59): no optimizer run, a note instead.
    let below = json(&args(
        &["compare", "-q", "--methods", "nlerp", "--levels", "0.3"],
        &["--format", "json"],
    ));
    let r = &below[0];
    assert_eq!(r["how"], "not met", "{r}");
    assert!(r["note"].as_str().unwrap().contains("float floor"), "{r}");
    let png = std::fs::read(&png).unwrap();
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000);
    for level in [1.0] {
        let at: Vec<&serde_json::Value> = rows
            .iter()
            .filter(|r| r["level"].as_f64() == Some(level))
            .collect();
        let costs: Vec<u64> = at.iter().filter_map(|r| r["cost"].as_u64()).collect();
        let cheapest = *costs.iter().min().expect("some method meets the level");
        for r in &at {
            let method = r["method"].as_str().unwrap();
            // the uniform answer: the sweep's cheapest over the same candidates
            let sweep = match method {
                "quadratic" => sweep_cheapest(
                    "10..=16",
                    &["--h", "cheb2,cheb3,minimax2@30,minimax3@30"],
                    level,
                ),
                m => sweep_cheapest("10..=16", &["--method", m, "--rsqrt", "4,1,5,1,6,1"], level),
            };
            assert_eq!(
                sweep.as_ref().map(|s| s.0),
                r["uniform_cost"].as_u64(),
                "{method} at {level}: sweep {sweep:?}, compare {r}"
            );
            if let Some(f) = r["uniform_frac"].as_u64() {
                assert!(sweep.unwrap().1.contains(&format!("frac={f}")), "{r}");
            }
            // the optimized answer: optimize's for that method and level
            let mut extra = vec!["--target-lsb8".to_string(), level.to_string()];
            if let Some(u) = r["optimized_variant"]
                .as_str()
                .and_then(|v| v.strip_prefix("rsqrt "))
            {
                extra.extend(["--rsqrt".to_string(), u.to_string()]);
            }
            let extra: Vec<&str> = extra.iter().map(|s| s.as_str()).collect();
            let opt = spanshade(&args(
                &["optimize", "-q", "--method", method, "--format", "json"],
                &extra,
            ));
            match r["optimized_cost"].as_u64() {
                Some(c) => {
                    assert!(opt.status.success(), "{}", stderr(&opt));
                    let doc: serde_json::Value = serde_json::from_str(&stdout(&opt)).unwrap();
                    assert_eq!(doc["summary"]["cost"].as_u64(), Some(c), "{method} {level}");
                    assert!(r["optimized_validation_lsb8"].as_f64().unwrap() <= level);
                }
                None => assert!(
                    !opt.status.success(),
                    "compare has no optimize answer for {method} at {level} but optimize has: {r}"
                ),
            }
            // the cheaper of the two, and the ratio to the cheapest method
            let both: Vec<u64> = [r["uniform_cost"].as_u64(), r["optimized_cost"].as_u64()]
                .into_iter()
                .flatten()
                .collect();
            assert_eq!(r["cost"].as_u64(), both.iter().copied().min(), "{r}");
            if let Some(c) = r["cost"].as_u64() {
                let ratio = r["ratio_to_cheapest"].as_f64().unwrap();
                assert!((ratio - c as f64 / cheapest as f64).abs() < 1e-12, "{r}");
            } else {
                assert_eq!(r["how"], "not met");
            }
        }
    }
}

#[test]
fn bad_compare_input_gets_a_clear_error() {
    let fails = |extra: &[&str], needle: &str| {
        assert_fails_naming(&args(&["compare", "-q", "--no-optimize"], extra), 2, needle);
    };
    fails(&["--levels", "0"], "--levels");
    fails(&["--levels", "1,x"], "--levels");
    fails(&["--frac", "0..=4"], "--frac 0..=4");
    fails(&["--frac", "9..=3"], "--frac");
    fails(&["--plot", "/tmp/x.svg"], "--plot /tmp/x.svg");
    fails(&["--max-angle", "0"], "--max-angle");
    fails(&["--methods", "nlerp,nlerp"], "twice");
    fails(&["--methods", "slerp"], "slerp");
}

#[test]
fn the_recurrence_is_compared_too_and_the_table_names_the_cheapest() {
    // Uniform designs only (the optimizer path is the one checked above): at 90 deg only the
    // recurrence meets a level, so it is the cheapest, and the others say why not.
    let rows = json(&args(
        &[
            "compare",
            "-q",
            "--no-optimize",
            "--max-angle",
            "90",
            "--levels",
            "1",
            "--frac",
            "12..=18",
        ],
        &["--format", "json"],
    ));
    let rows = rows.as_array().unwrap();
    let by = |m: &str| rows.iter().find(|r| r["method"] == m).unwrap();
    assert_eq!(by("recurrence")["ratio_to_cheapest"].as_f64(), Some(1.0));
    assert_eq!(
        by("recurrence")["uniform_cost"].as_u64(),
        sweep_cheapest(
            "12..=18",
            &[
                "--method",
                "recurrence",
                "--rsqrt",
                "4,2,5,2,6,2",
                "--max-angle",
                "90"
            ],
            1.0
        )
        .map(|s| s.0)
    );
    for m in ["quadratic", "nlerp"] {
        assert_eq!(by(m)["how"], "not met", "{}", by(m));
        assert!(by(m)["floor_lsb8"].as_f64().unwrap() > 1.0);
    }
    let o = spanshade(&args(
        &[
            "compare",
            "-q",
            "--no-optimize",
            "--max-angle",
            "90",
            "--levels",
            "1",
        ],
        &["--frac", "12..=18"],
    ));
    let text = stdout(&o);
    assert!(
        text.lines()
            .any(|l| l.contains("recurrence") && l.contains("+0.0 %")),
        "{text}"
    );
}
