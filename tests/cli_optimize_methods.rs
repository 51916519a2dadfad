//! `spanshade optimize --method nlerp|recurrence`: the floor is the method's own (the one
//! `sweep` reports), only the method's registers are sized, and the answer meets the target
//! when `sweep` re-measures it on the validation workload and on a dense grid. Also: the
//! quadratic's default h candidates are buildable, and bad input is named.

mod common;

use common::{assert_fails_naming, spanshade, stderr, stdout};
use rtl_model::config::registers::REGISTERS;
use rtl_model::config::{DatapathConfig, Method};
use spanshade::optimize::default_h_candidates;

/// A small workload: about a second per method.
const SMALL: [&str; 4] = ["--spans", "200", "--max-len", "32"];

fn json(o: &std::process::Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_str(&stdout(o)).expect("JSON output")
}

fn run(args: &[&str]) -> serde_json::Value {
    json(&spanshade(args))
}

fn with_small<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    let mut v = head.to_vec();
    v.extend(SMALL);
    v.extend(tail);
    v
}

#[test]
fn each_method_is_optimized_on_its_own_floor_and_registers_and_sweep_confirms_it() {
    for (method, m) in [("nlerp", Method::Nlerp), ("recurrence", Method::Recurrence)] {
        let dir = tempfile::tempdir().unwrap();
        let toml = dir.path().join("opt.toml");
        let toml_s = toml.to_str().unwrap();
        let doc = run(&with_small(
            &["optimize", "--method", method, "-q"],
            &["--format", "json", "--output", toml_s],
        ));
        let s = &doc["summary"];
        let f = |k: &str| s[k].as_f64().unwrap_or_else(|| panic!("{k} in {s}"));
        assert_eq!(s["method"], method, "{s}");
        assert!(
            s["h"].is_null() && s["iter"].is_null(),
            "{method} has no h: {s}"
        );
        assert!(f("validation_max_lsb8") <= 1.0, "{s}");
        assert!(f("cost") < f("uniform_cost"), "{method}: {s}");

        // The floor is the method's float algorithm, the one sweep reports for it.
        let rows = run(&with_small(
            &["sweep", "--method", method, "--frac", "14", "-q"],
            &["--format", "json"],
        ));
        assert_eq!(
            rows[0]["floor_max_err_lsb8"].as_f64(),
            Some(f("floor_error")),
            "{method}: sweep {} against optimize {s}",
            rows[0]
        );

        // Only the method's registers are reported, and every one it pays for is sized.
        let cfg = DatapathConfig::from_toml_str(&std::fs::read_to_string(&toml).unwrap())
            .expect("the answer loads");
        assert_eq!(cfg.method, m);
        let regs: Vec<&str> = doc["registers"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["register"].as_str().unwrap())
            .collect();
        for r in &REGISTERS {
            if !r.uses.by(&cfg) {
                assert!(
                    !regs.contains(&r.name),
                    "{method} sizes {}: {regs:?}",
                    r.name
                );
            }
        }
        for own in match m {
            Method::Nlerp => ["Dl", "L", "N"],
            _ => ["cos", "Rn", "N1"],
        } {
            assert!(
                regs.contains(&own),
                "{method} does not size {own}: {regs:?}"
            );
        }
        let free_bits_moved = doc["registers"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|r| r["bits_saved"].as_i64().unwrap() > 0)
            .count();
        assert!(free_bits_moved >= 3, "{method}: {doc}");

        // The validation sweep confirms it: the same workload gives the same error, within
        // the target and with no overflow; so does a dense angle x length grid.
        let seed = "20261214";
        let rows = run(&[
            "sweep",
            "--config",
            toml_s,
            "--seed",
            seed,
            "--spans",
            "800",
            "--max-len",
            "32",
            "--format",
            "json",
            "-q",
        ]);
        let row = &rows[0];
        assert_eq!(row["max_err_lsb8"].as_f64(), Some(f("validation_max_lsb8")));
        assert_eq!(row["cost_bits"].as_u64(), s["cost"].as_u64());
        assert_eq!(row["overflows"].as_u64(), Some(0), "{row}");
        assert_eq!(row["method"], method);
        let rows = run(&[
            "sweep",
            "--config",
            toml_s,
            "--workload",
            "grid",
            "--spans",
            "2000",
            "--max-len",
            "32",
            "--format",
            "json",
            "-q",
        ]);
        assert_eq!(
            rows[0]["overflows"].as_u64(),
            Some(0),
            "{method}: {}",
            rows[0]
        );
    }
}

#[test]
fn at_90_degrees_the_recurrence_meets_a_level_that_nlerp_cannot() {
    // nlerp's float algorithm alone errs ~18 levels at 90 deg: the refusal names the method
    // and its floor.
    let args = with_small(&["optimize", "--method", "nlerp", "--max-angle", "90"], &[]);
    assert_fails_naming(&args, 2, "below the error floor");
    assert_fails_naming(&args, 2, "method nlerp");
    let doc = run(&with_small(
        &[
            "optimize",
            "--method",
            "recurrence",
            "--max-angle",
            "90",
            "-q",
        ],
        &["--format", "json"],
    ));
    let s = &doc["summary"];
    assert!(s["validation_max_lsb8"].as_f64().unwrap() <= 1.0, "{s}");
    // the recurrence is slerp up to its rsqrt unit's algorithm (6,2: about 3e-5 levels)
    assert!(s["floor_error"].as_f64().unwrap() < 1e-3, "{s}");
}

#[test]
fn the_quadratic_chooses_among_buildable_h_including_fitted_ones() {
    let names: Vec<String> = default_h_candidates(30.0)
        .iter()
        .map(|h| h.to_string())
        .collect();
    assert_eq!(names, ["cheb2", "cheb3", "minimax2@30", "minimax3@30"]);
    assert_eq!(
        default_h_candidates(37.2)[2].to_string(),
        "minimax2@38",
        "fitted for the workload's largest angle, rounded up"
    );
    let doc = run(&with_small(&["optimize", "-q"], &["--format", "json"]));
    let h = doc["summary"]["h"].as_str().unwrap().to_string();
    assert!(names.contains(&h), "{h} is not a default candidate");
}

#[test]
fn bad_method_input_gets_a_clear_error() {
    let fails = |extra: &[&str], needle: &str| {
        let args = with_small(&["optimize", "-q"], extra);
        assert_fails_naming(&args, 2, needle);
    };
    fails(&["--method", "nlerp", "--h", "cheb3"], "--h cheb3");
    fails(
        &["--method", "recurrence", "--iter", "horner"],
        "--iter horner",
    );
    fails(&["--method", "nlerp", "--free", "G"], "--free G");
    fails(
        &["--method", "nlerp", "--fmt", "cos=s20f18"],
        "--fmt cos=s20f18",
    );
    fails(&["--method", "slerp"], "slerp");
}
