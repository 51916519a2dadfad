//! The trace validator. No VCD tool checks content (GTKWave, pyvcd and the `vcd` crate all
//! accept time going backwards and values wider than their variables), so this parses every
//! trace back with the `vcd` crate and checks: timestamps increase; every value fits its
//! declared width; every register is declared with its width and fixed-point range; the dumped
//! raw bits equal the model's registers cycle by cycle; and N(k+1) = N(k) + W(k) on every
//! iteration cycle under fdiff (modulo the width under wrap).

use rtl_model::config::{DatapathConfig, IterMethod, RegId};
use rtl_model::datapath::{CycleView, Regs, Simulator};
use rtl_model::fixed_point::{Format, OverflowMode};
use rtl_model::Datapath;
use std::collections::HashMap;
use std::io::BufReader;
use std::path::{Path, PathBuf};
use vcd::{Command, IdCode, ReferenceIndex, ScopeItem, Value};

/// A parsed trace: the design point from its header, and the value of every variable after
/// every rising clock edge (t = 10, 20, ...).
struct Parsed {
    cfg: DatapathConfig,
    /// path ("iteration.N_x") -> (width, index range)
    vars: HashMap<String, (u32, Option<ReferenceIndex>)>,
    /// one map per rising edge: path -> raw bit pattern (reals are skipped)
    edges: Vec<HashMap<String, u128>>,
}

type VarMap = HashMap<IdCode, (String, u32, Option<ReferenceIndex>, bool)>;

/// Variables by id, named `scope.name` below the top `spanshade` scope.
fn collect_vars(items: &[ScopeItem], prefix: &str, out: &mut VarMap) {
    let join = |a: &str, b: &str| {
        if a.is_empty() {
            b.to_string()
        } else {
            format!("{a}.{b}")
        }
    };
    for it in items {
        match it {
            ScopeItem::Scope(s) if prefix.is_empty() && s.identifier == "spanshade" => {
                collect_vars(&s.items, "", out)
            }
            ScopeItem::Scope(s) => collect_vars(&s.items, &join(prefix, &s.identifier), out),
            ScopeItem::Var(v) => {
                let real = v.var_type == vcd::VarType::Real;
                out.insert(v.code, (join(prefix, &v.reference), v.size, v.index, real));
            }
            _ => {}
        }
    }
}

fn parse(path: &Path) -> Parsed {
    let f = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut p = vcd::Parser::new(BufReader::new(f));
    let header = p.parse_header().expect("header parses");
    let comment = header
        .items
        .iter()
        .find_map(|i| match i {
            ScopeItem::Comment(c) => Some(c.clone()),
            _ => None,
        })
        .expect("a header comment");
    let toml = comment
        .split_once("(TOML):")
        .expect("design point in the comment")
        .1;
    let cfg = DatapathConfig::from_toml_str(toml).expect("the design point loads");
    let mut by_id = HashMap::new();
    collect_vars(&header.items, "", &mut by_id);
    let vars = by_id
        .values()
        .map(|(n, w, i, _)| (n.clone(), (*w, *i)))
        .collect();
    let mut cur: HashMap<String, u128> = HashMap::new();
    let mut edges = Vec::new();
    let mut time: Option<u64> = None;
    let flush =
        |time: Option<u64>, cur: &HashMap<String, u128>, edges: &mut Vec<HashMap<String, u128>>| {
            if let Some(t) = time {
                if t > 0 && t % 10 == 0 {
                    assert_eq!(t / 10, edges.len() as u64 + 1, "a rising edge is missing");
                    edges.push(cur.clone());
                }
            }
        };
    for cmd in p {
        match cmd.expect("the body parses") {
            Command::Timestamp(t) => {
                if let Some(prev) = time {
                    assert!(t > prev, "{}: time goes from {prev} to {t}", path.display());
                }
                flush(time, &cur, &mut edges);
                time = Some(t);
            }
            Command::ChangeScalar(id, v) => {
                let (name, w, _, _) = &by_id[&id];
                assert_eq!(*w, 1, "{name}: scalar change of a {w}-bit variable");
                cur.insert(name.clone(), (v == Value::V1) as u128);
            }
            Command::ChangeVector(id, v) => {
                let (name, w, _, _) = &by_id[&id];
                assert_eq!(
                    v.len() as u32,
                    *w,
                    "{name}: a {}-bit value for a {w}-bit variable",
                    v.len()
                );
                let mut bits = 0u128;
                for b in v.iter() {
                    assert!(
                        matches!(b, Value::V0 | Value::V1),
                        "{name}: x or z in a register"
                    );
                    bits = (bits << 1) | (b == Value::V1) as u128;
                }
                cur.insert(name.clone(), bits);
            }
            Command::ChangeReal(id, r) => {
                let (name, _, _, real) = &by_id[&id];
                assert!(*real && r.is_finite(), "{name}: real change {r}");
            }
            Command::Begin(_) | Command::End(_) => {}
            other => panic!("{}: unexpected command {other:?}", path.display()),
        }
    }
    flush(time, &cur, &mut edges);
    Parsed { cfg, vars, edges }
}

/// (scope.name, register, component) of every traced register.
fn registers() -> Vec<(String, RegId, Option<usize>)> {
    let mut v = vec![
        ("setup.r".to_string(), RegId::R, None),
        ("setup.h".to_string(), RegId::H, None),
        ("setup.dt".to_string(), RegId::Dt, None),
    ];
    for (c, a) in ["x", "y", "z"].iter().enumerate() {
        v.push((format!("setup.S_{a}"), RegId::S, Some(c)));
        for (n, r) in [("G", RegId::G), ("P", RegId::P), ("Q", RegId::Q)] {
            v.push((format!("coefficients.{n}_{a}"), r, Some(c)));
        }
        for (n, r) in [("W", RegId::W), ("D", RegId::D), ("N", RegId::N)] {
            v.push((format!("iteration.{n}_{a}"), r, Some(c)));
        }
    }
    v
}

/// The model's value of a traced register, read straight from the register structs.
fn model_value(r: &Regs, name: &str) -> i128 {
    let c = |a: &str| match a {
        "x" => 0,
        "y" => 1,
        _ => 2,
    };
    let (scope_name, axis) = name
        .rsplit_once('_')
        .map(|(a, b)| (a, c(b)))
        .unwrap_or((name, 0));
    match scope_name {
        "setup.r" => r.setup.r,
        "setup.h" => r.setup.h,
        "setup.dt" => r.setup.dt,
        "setup.S" => r.setup.s[axis],
        "coefficients.G" => r.setup.g[axis],
        "coefficients.P" => r.setup.p[axis],
        "coefficients.Q" => r.setup.q[axis],
        "iteration.W" => r.iter.w[axis],
        "iteration.D" => r.iter.d[axis],
        "iteration.N" => r.iter.n[axis],
        other => panic!("no register {other}"),
    }
}

fn signed(f: Format, bits: u128) -> i128 {
    let w = f.width();
    if f.is_signed() && (bits >> (w - 1)) & 1 == 1 {
        bits as i128 - (1i128 << w)
    } else {
        bits as i128
    }
}

fn check_structure(p: &Parsed, what: &str) {
    for (name, reg, _) in registers() {
        let f = p.cfg.formats.get(reg);
        let (w, idx) = p
            .vars
            .get(&name)
            .unwrap_or_else(|| panic!("{what}: {name} is not declared"));
        assert_eq!(*w, f.width(), "{what}: {name} width");
        let want = ReferenceIndex::Range(f.width() as i32 - f.frac() - 1, -f.frac());
        assert_eq!(*idx, Some(want), "{what}: {name} range");
    }
    for c in [
        "clk",
        "rst",
        "in_valid",
        "in_ready",
        "out_valid",
        "pixel",
        "len",
    ] {
        assert!(
            p.vars.contains_key(&format!("control.{c}")),
            "{what}: control.{c} missing"
        );
    }
    for r in ["ref_x", "ref_y", "ref_z", "err_vec", "err_ang_deg"] {
        assert!(
            p.vars.contains_key(&format!("reference.{r}")),
            "{what}: reference.{r} missing"
        );
    }
}

/// N(k+1) = N(k) + W(k) on every iteration cycle, exactly, wrapped or saturated by the mode.
/// Returns how many cycles it checked.
fn check_accumulation(p: &Parsed, what: &str) -> usize {
    if p.cfg.iter != IterMethod::Fdiff {
        return 0;
    }
    let (nf, wf) = (p.cfg.formats[RegId::N], p.cfg.formats[RegId::W]);
    assert!(
        nf.frac() >= wf.frac(),
        "{what}: N must keep W's fraction bits for an exact sum"
    );
    let mut checked = 0;
    for k in 0..p.edges.len().saturating_sub(1) {
        let (a, b) = (&p.edges[k], &p.edges[k + 1]);
        let same_span = a["control.span"] == b["control.span"];
        if a["control.out_valid"] == 1
            && b["control.out_valid"] == 1
            && same_span
            && b["control.pixel"] == a["control.pixel"] + 1
        {
            for axis in ["x", "y", "z"] {
                let n = signed(nf, a[&format!("iteration.N_{axis}")]);
                let w = signed(wf, a[&format!("iteration.W_{axis}")]);
                let sum = n + (w << (nf.frac() - wf.frac()));
                let want = match p.cfg.overflow {
                    OverflowMode::Wrap => nf.from_bit_pattern(sum as u128),
                    OverflowMode::Sat => sum.clamp(nf.min_raw(), nf.max_raw()),
                };
                assert_eq!(
                    signed(nf, b[&format!("iteration.N_{axis}")]),
                    want,
                    "{what}: edge {k} N_{axis}"
                );
            }
            checked += 1;
        }
    }
    checked
}

fn committed() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("traces");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "vcd"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_committed_trace_is_well_formed_and_accumulates_exactly() {
    let traces = committed();
    assert!(traces.len() >= 3, "the examples are committed");
    for t in traces {
        let what = t.display().to_string();
        let p = parse(&t);
        check_structure(&p, &what);
        assert!(
            check_accumulation(&p, &what) > 10,
            "{what}: too few iteration cycles checked"
        );
        assert!(
            t.with_extension("gtkw").exists(),
            "{what}: savefile beside it"
        );
    }
}

#[test]
fn a_fresh_trace_holds_the_models_bits_cycle_by_cycle() {
    use spanshade::workload::{RandomWorkload, Workload};
    let dir = tempfile::tempdir().unwrap();
    for (i, (frac, ovf)) in [(14u32, OverflowMode::Sat), (9, OverflowMode::Wrap)]
        .into_iter()
        .enumerate()
    {
        let mut cfg = DatapathConfig::from_frac(frac, None, None, 40).unwrap();
        cfg.overflow = ovf;
        if i == 1 {
            cfg.apply_override("N=s15f15").unwrap(); // [-0.5, 0.5), W's fraction bits: overflows often
        }
        let dp = Datapath::new(cfg).unwrap();
        let spans = RandomWorkload {
            seed: 9,
            spans: 20,
            max_angle_deg: 80.0,
            max_len: 40,
        }
        .spans();
        let path = dir.path().join(format!("t{i}.vcd"));
        spanshade::trace::write_trace(&dp, &spans, 10_000, &path).unwrap();
        // the model, clock by clock, independently of the tracer
        let mut regs = Vec::new();
        let inputs: Vec<_> = spans
            .iter()
            .map(|s| dp.span_from_f64(s.nl, s.np, s.len as u64).unwrap())
            .collect();
        let mut rec = |v: &CycleView<'_>| regs.push(*v.regs);
        Simulator::new(&dp).run_stream(inputs, 10_000, &mut rec);
        let p = parse(&path);
        check_structure(&p, "fresh");
        assert_eq!(p.edges.len(), regs.len());
        for (k, (dumped, model)) in p.edges.iter().zip(&regs).enumerate() {
            for (name, reg, _) in registers() {
                let f = dp.format(reg);
                assert_eq!(
                    signed(f, dumped[&name]),
                    model_value(model, &name),
                    "edge {k} {name}"
                );
            }
            assert_eq!(
                dumped["control.out_valid"], model.out_valid as u128,
                "edge {k}"
            );
            assert_eq!(dumped["control.pixel"], model.iter.i as u128, "edge {k}");
        }
        assert!(check_accumulation(&p, "fresh") > 100);
    }
}

#[test]
fn an_unwritable_trace_path_is_a_clear_error() {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_spanshade"))
        .args([
            "trace",
            "--out",
            "/nonexistent-dir/x.vcd",
            "--nl",
            "1,0,0",
            "--np",
            "0,1,0",
            "--len",
            "4",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--out /nonexistent-dir/x.vcd") && !err.contains("panicked"),
        "{err}"
    );
}
