//! `spanshade optimize`: the descent against the exact optimum of a small space, the answer
//! re-measured through `sweep --config`, determinism, and every bad input named.

mod common;

use common::{assert_fails_naming, spanshade, stdout};
use rtl_model::config::{DatapathConfig, HMethod, RegId};
use spanshade::optimize::cost::CostModel;
use spanshade::optimize::search::{descend, Evaluator};
use spanshade::optimize::space::MIN_FRAC;
use spanshade::optimize::validate::validate;
use spanshade::optimize::{exhaustive, setup, Request};
use spanshade::sweep::evaluate::Prepared;
use spanshade::sweep::row::Target;
use spanshade::workload::RandomWorkload;

fn workload(seed: u64, spans: usize) -> Prepared {
    Prepared::new(&RandomWorkload {
        seed,
        spans,
        max_angle_deg: 30.0,
        max_len: 32,
    })
}

/// A small problem: three registers free, the rest fixed at the floor design.
fn small(free: [RegId; 3], target: f64) -> (Request, Prepared) {
    let w = workload(1, 300);
    let base = DatapathConfig {
        max_len: 32,
        h: HMethod::Exact,
        ..DatapathConfig::default()
    };
    let req = Request {
        base,
        h_candidates: vec![HMethod::Exact],
        guard_w: None,
        guard_d: None,
        pinned: vec![],
        keep_base: false,
        free: Some(free.to_vec()),
        target: Target::Lsb8(target),
        cost: CostModel::Bits,
        synth: Default::default(),
    };
    (req, w)
}

/// The greedy answer's cost against the exhaustive optimum of the same space (every free
/// register from MIN_FRAC to its start fraction bits): never below it, and how far above.
fn gap(free: [RegId; 3], target: f64) -> f64 {
    let (req, w) = small(free, target);
    let set = setup(&req, &w).expect("a feasible small problem");
    let ev = Evaluator::new(&set.space, req.target, &w);
    let start = ev.eval(&set.ceiling).unwrap().unwrap();
    let (greedy, _) = descend(&ev, start, &set.ceiling, &|_, _, _| {}).unwrap();
    assert!(ev.meets(&greedy));
    let mut lo = set.ceiling;
    for r in &set.space.free {
        lo[r.index()] = MIN_FRAC;
    }
    let best = exhaustive::cheapest(&ev, &lo, &set.ceiling)
        .unwrap()
        .expect("the start design is in the space");
    assert!(ev.meets(&best));
    assert!(
        best.cost <= greedy.cost,
        "the optimum is no dearer than any point"
    );
    let gap = (greedy.cost - best.cost) as f64 / best.cost as f64;
    spanshade::output::stdout::note(&format!(
        "free {free:?}, target {target} levels: greedy {} bits, exhaustive optimum {} bits ({:+.2} %), {} points measured",
        greedy.cost,
        best.cost,
        100.0 * gap,
        ev.evaluated()
    ));
    gap
}

#[test]
fn greedy_is_near_the_exhaustive_optimum() {
    let g1 = gap([RegId::W, RegId::D, RegId::N], 1.0);
    let g2 = gap([RegId::H, RegId::G, RegId::Dt], 1.0);
    let g3 = gap([RegId::In, RegId::R, RegId::Q], 1.0);
    for g in [g1, g2, g3] {
        assert!(g <= 0.05, "greedy more than 5 % above the optimum: {g}");
    }
}

#[test]
fn an_overfitted_answer_is_repaired_until_the_validation_workload_passes() {
    // 50 search spans are few: the descent's answer fails on 200 other spans.
    let (mut req, _) = small([RegId::W, RegId::D, RegId::N], 1.0);
    req.free = None;
    let (w, v) = (workload(1, 50), workload(7, 200));
    let set = setup(&req, &w).unwrap();
    let ev = Evaluator::new(&set.space, req.target, &w);
    let val = Evaluator::new(&set.space, req.target, &v);
    let start = ev.eval(&set.ceiling).unwrap().unwrap();
    let (found, _) = descend(&ev, start, &set.ceiling, &|_, _, _| {}).unwrap();
    let found_v = val.eval(&found.fracs).unwrap().unwrap();
    assert!(
        ev.meets(&found) && !val.meets(&found_v),
        "no overfitting to repair"
    );
    let fixed = validate(&ev, &val, found.clone(), &set.ceiling).unwrap();
    assert!(ev.meets(&fixed.search) && val.meets(&fixed.validation));
    // Only bits added, one per named repair, none past the start design.
    let mut added = 0;
    for r in &set.space.free {
        let (a, b, c) = (
            found.fracs[r.index()],
            fixed.search.fracs[r.index()],
            set.ceiling[r.index()],
        );
        assert!(a <= b && b <= c, "{r}: {a} -> {b} (start {c})");
        added += b - a;
    }
    assert_eq!(added as usize, fixed.added.len());
    assert!(fixed.search.cost > found.cost);
}

/// A small optimize run (about a second).
fn small_args(extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = [
        "optimize",
        "--spans",
        "200",
        "--max-len",
        "32",
        "--h",
        "exact",
        "-q",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

fn run_small(extra: &[&str]) -> std::process::Output {
    let args = small_args(extra);
    let refs: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
    spanshade(&refs)
}

fn json(o: &std::process::Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", common::stderr(o));
    serde_json::from_str(&stdout(o)).expect("JSON output")
}

#[test]
fn the_answer_loads_with_config_and_measures_the_same_through_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let toml = dir.path().join("opt.toml");
    let toml_s = toml.to_str().unwrap();
    let doc = json(&run_small(&["--format", "json", "--output", toml_s]));
    let s = &doc["summary"];
    let f = |k: &str| s[k].as_f64().unwrap_or_else(|| panic!("{k} in {s}"));
    assert!(
        f("search_max_lsb8") <= 1.0 && f("validation_max_lsb8") <= 1.0,
        "{s}"
    );
    assert!(f("cost") < f("uniform_cost"), "{s}");
    assert!(f("cost") <= f("start_cost"), "{s}");
    assert!(f("floor_error") <= f("search_max_lsb8"), "{s}");
    // Every register it pays for is reported, with its bits saved against the uniform answer.
    let regs = doc["registers"].as_array().unwrap();
    for name in ["in", "r", "h", "S", "G", "P", "Q", "dt", "W", "D", "N"] {
        let row = regs
            .iter()
            .find(|r| r["register"] == name)
            .unwrap_or_else(|| panic!("{name} in {regs:?}"));
        let (fmt, uni): (
            rtl_model::fixed_point::Format,
            rtl_model::fixed_point::Format,
        ) = (
            row["format"].as_str().unwrap().parse().unwrap(),
            row["uniform_format"].as_str().unwrap().parse().unwrap(),
        );
        assert_eq!(
            row["bits_saved"].as_i64().unwrap(),
            uni.width() as i64 - fmt.width() as i64
        );
    }
    // The file is a design point every command loads, and the sweep measures it identically.
    let o = spanshade(&[
        "sweep",
        "--config",
        toml_s,
        "--spans",
        "200",
        "--max-len",
        "32",
        "--format",
        "json",
        "-q",
    ]);
    let rows = json(&o);
    let row = &rows[0];
    assert_eq!(row["max_err_lsb8"].as_f64(), s["search_max_lsb8"].as_f64());
    assert_eq!(row["cost_bits"].as_u64(), s["cost"].as_u64());
    assert_eq!(row["overflows"].as_u64(), Some(0));
    assert_eq!(doc["config"].as_str().unwrap().trim(), {
        let text = std::fs::read_to_string(&toml).unwrap();
        let cfg = DatapathConfig::from_toml_str(&text).unwrap();
        cfg.to_toml_string().trim().to_string()
    });
    let o = spanshade(&["config", "--config", toml_s]);
    assert!(o.status.success(), "{}", common::stderr(&o));
    // Integer bits come from ranges, not from the workload: a dense angle x length lattice up
    // to the unit's limits never overflows the answer.
    let o = spanshade(&[
        "sweep",
        "--config",
        toml_s,
        "--workload",
        "grid",
        "--spans",
        "4000",
        "--max-len",
        "32",
        "--format",
        "json",
        "-q",
    ]);
    let rows = json(&o);
    assert_eq!(rows[0]["overflows"].as_u64(), Some(0), "{}", rows[0]);
}

#[test]
fn an_angle_target_is_met_on_both_workloads() {
    let doc = json(&run_small(&["--target-ang-deg", "0.2", "--format", "json"]));
    let s = &doc["summary"];
    assert!(s["search_max_ang_deg"].as_f64().unwrap() <= 0.2, "{s}");
    assert!(s["validation_max_ang_deg"].as_f64().unwrap() <= 0.2, "{s}");
}

#[test]
fn a_mesh_is_validated_on_random_spans_up_to_its_largest_angle() {
    let o = spanshade(&[
        "optimize",
        "--workload",
        "mesh:sphere:6",
        "--width",
        "64",
        "--height",
        "64",
        "--max-len",
        "32",
        "--validate-spans",
        "200",
        "-q",
        "--format",
        "json",
    ]);
    let s = &json(&o)["summary"];
    let (search, validation) = (
        s["search_workload"].as_str().unwrap(),
        s["validation_workload"].as_str().unwrap(),
    );
    assert!(search.starts_with("mesh sphere:6"), "{search}");
    assert!(validation.starts_with("random: 200 spans"), "{validation}");
    assert!(s["validation_max_lsb8"].as_f64().unwrap() <= 1.0, "{s}");
}

#[test]
fn the_answer_is_the_same_at_any_thread_count() {
    let a = run_small(&["--format", "csv", "-j", "1"]);
    let b = run_small(&["--format", "csv", "-j", "2"]);
    assert!(a.status.success(), "{}", common::stderr(&a));
    assert_eq!(stdout(&a), stdout(&b));
    assert!(stdout(&a).starts_with("register,free,format,uniform_format,bits_saved"));
}

#[test]
fn bad_inputs_get_a_clear_error() {
    let fails = |extra: &[&str], needle: &str| {
        let args = small_args(extra);
        let refs: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        assert_fails_naming(&refs, 2, needle);
    };
    fails(&["--target-lsb8", "0.1"], "below the error floor");
    fails(&["--target-lsb8", "250"], "nothing to optimize");
    fails(&["--fmt", "N=s3f2"], "overflows");
    fails(
        &["--target-lsb8", "1", "--target-ang-deg", "0.1"],
        "cannot be used with",
    );
    fails(&["--target-lsb8", "0"], "--target-lsb8 0");
    fails(&["--free", "t"], "--free t");
    fails(&["--free", "W,w"], "twice");
    fails(&["--free", "Z"], "unknown register");
    fails(&["--fmt", "W=s30f26", "--free", "W"], "--fmt W");
    fails(&["--validate-seed", "1"], "--validate-seed 1");
    fails(&["--validate-spans", "0"], "--validate-spans 0");
    fails(&["--unit-max-len", "16"], "--unit-max-len 16");
}
