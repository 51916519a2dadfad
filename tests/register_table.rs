//! Every consumer of the register table shows every register its row asks for: formats and
//! TOML, `--fmt` names, the sweep's `fmt_` columns, golden files, trace signals and savefile
//! groups, `span`'s setup listing and overflow reports. A consumer that lists registers by hand
//! fails here as soon as a register is added to the table.

mod common;
use common::*;

use rtl_model::config::registers::{Golden, Shape, AXES};
use rtl_model::config::{DatapathConfig, Formats, Method, RegId, NREG, REGISTERS};
use rtl_model::datapath::{Simulator, SpanOverflow};
use rtl_model::Datapath;
use spanshade::output::{render, OutputFormat};
use spanshade::sweep::row::SweepRow;
use spanshade::workload::SpanF64;
use std::collections::BTreeSet;

fn names(reg: &rtl_model::config::Register, name: &str) -> Vec<String> {
    match reg.shape {
        Shape::Scalar => vec![name.to_string()],
        Shape::Vector => AXES.iter().map(|a| format!("{name}_{a}")).collect(),
    }
}

fn set<T: Ord>(v: impl IntoIterator<Item = T>) -> BTreeSet<T> {
    v.into_iter().collect()
}

#[test]
fn formats_toml_and_fmt_names_cover_every_register() {
    let mut cfg = DatapathConfig::default();
    let text = cfg.to_toml_string();
    let section = text.split("[formats]").nth(1).expect("a [formats] table");
    let keys: Vec<&str> = section
        .lines()
        .filter_map(|l| l.split_once(" = ").map(|(k, _)| k))
        .collect();
    let table: Vec<&str> = REGISTERS.iter().map(|r| r.name).collect();
    assert_eq!(keys, table, "TOML [formats] keys in table order");
    for r in &REGISTERS {
        cfg.apply_override(&format!("{}=s9f3", r.name)).unwrap();
        assert_eq!(cfg.formats[r.id].to_string(), "s9f3");
    }
    let mut o = SpanOverflow::default();
    for r in RegId::ALL {
        o.record(r, 1);
    }
    let summary: Vec<String> = REGISTERS.iter().map(|r| format!("{}=1", r.name)).collect();
    assert_eq!(o.summary(), summary.join(" "));
}

#[test]
fn the_sweep_has_one_fmt_column_per_register() {
    let formats = Formats::from_frac(12, None, None, 64).unwrap();
    let row = SweepRow {
        config: "dp000".into(),
        label: "x".into(),
        formats,
        method: "quadratic".into(),
        rsqrt: String::new(),
        h: "cheb2".into(),
        iter: "fdiff".into(),
        rounding: "nearest".into(),
        overflow: "sat".into(),
        cost_bits: 1,
        synth: None,
        max_err_vec: 0.5,
        mean_err_vec: 0.25,
        rms_err_vec: 0.25,
        p999_err_vec: 0.5,
        max_err_ang_deg: 1.0,
        max_err_len: 0.1,
        max_err_lsb8: 2.0,
        overflows: 0,
        overflow_regs: String::new(),
        zero_n_pixels: 0,
        floor_max_err_vec: 0.1,
        floor_max_err_ang_deg: 0.1,
        floor_max_err_lsb8: 0.1,
        bound_err_vec: f64::INFINITY,
        pixels: 9,
        pareto: true,
        meets_target: None,
    };
    let csv = String::from_utf8(render(OutputFormat::Csv, &[row]).unwrap()).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let values: Vec<&str> = lines.next().unwrap().split(',').collect();
    let fmt_cols: Vec<(&str, &str)> = header
        .iter()
        .zip(&values)
        .filter(|(h, _)| h.starts_with("fmt_"))
        .map(|(h, v)| (*h, *v))
        .collect();
    assert_eq!(fmt_cols.len(), NREG);
    for r in &REGISTERS {
        let col = format!("fmt_{}", r.name);
        let v = fmt_cols.iter().find(|(h, _)| *h == col).map(|x| x.1);
        assert_eq!(v, Some(formats[r.id].to_string().as_str()), "{col}");
    }
    let at = |c: &str| values[header.iter().position(|h| *h == c).unwrap()];
    assert_eq!(
        (at("pareto"), at("meets_target"), at("bound_err_vec")),
        ("yes", "", "inf")
    );
}

#[test]
fn golden_sets_record_every_register_the_table_says() {
    for m in Method::ALL {
        golden_set_of(m);
    }
}

/// A set of a design point of method `m` has a file for each register of m's datapath.
fn golden_set_of(method: Method) {
    let mut want = Vec::new();
    for r in REGISTERS.iter().filter(|r| r.uses.in_method(method)) {
        match r.golden {
            Golden::Inputs(ends) => want.extend(ends.map(|e| e.0.to_string())),
            Golden::Setup { file, .. } | Golden::Pixels(file) => want.push(file.to_string()),
            Golden::None => {}
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let cfg = DatapathConfig {
        method,
        ..DatapathConfig::default()
    };
    let dp = Datapath::new(cfg).unwrap();
    let params = spanshade::golden::GoldenParams {
        seed: 1,
        spans: 3,
        max_angle: 30.0,
        max_len: 8,
        command: "test".into(),
    };
    let m = spanshade::golden::write_set(dir.path(), &dp, &params).unwrap();
    let files: Vec<String> = m.files.iter().map(|f| f.name.clone()).collect();
    want.push("len.hex".into());
    // the files that are no register's: timing, flags, counts, digest
    want.extend(spanshade::golden::TIMING_FILES.map(String::from));
    assert_eq!(set(files.clone()), set(want), "{method}: {files:?}");
    assert!(
        spanshade::golden::check(dir.path()).unwrap().passed(),
        "{method}"
    );
    if method != Method::Quadratic {
        return; // no RTL
    }
    // the RTL testbench (emitted from the table) reads every file of the set that records a
    // register the design computes, and no other: the default has no rsqrt unit, whose files
    // hold zeros
    let tb = rtl_model::back::testbench(&dp, &"0".repeat(64));
    let read: Vec<String> = tb
        .split("open_or_fail(\"")
        .skip(1)
        .map(|s| s.split('"').next().unwrap().to_string())
        .collect();
    let unit = [
        "rs_x.hex",
        "rs_y0.hex",
        "rs_y2.hex",
        "rs_xy2.hex",
        "rs_y.hex",
    ];
    let computed: Vec<String> = files
        .iter()
        .filter(|f| !unit.contains(&f.as_str()))
        .cloned()
        .collect();
    assert_eq!(computed.len() + unit.len(), files.len());
    assert_eq!(
        set(read.clone()),
        set(computed),
        "the testbench reads {read:?}"
    );
}

#[test]
fn traces_show_every_traced_register_in_its_scope_and_savefile_group() {
    for m in Method::ALL {
        trace_of(m);
    }
    // a design point without the rsqrt unit does not trace its registers, nor their group
    let plain = Datapath::new(DatapathConfig::default()).unwrap();
    let save = spanshade::trace::gtkw::savefile(&plain, "t.vcd", "t.gtkw", 20);
    assert!(
        !save.contains("rs_") && !save.contains("-rsqrt unit"),
        "{save}"
    );
}

/// A trace of a design point of method `m` shows the traced registers it computes, and no
/// other register (the quadratic with rsqrt h computes every quadratic register that has a
/// trace group).
fn trace_of(m: Method) {
    let h = if m == Method::Quadratic {
        "rsqrt:6,1"
    } else {
        "cheb2"
    };
    let cfg = DatapathConfig {
        method: m,
        h: h.parse().unwrap(),
        ..DatapathConfig::default()
    };
    let dp = Datapath::new(cfg).unwrap();
    let spans = [SpanF64 {
        nl: [1.0, 0.0, 0.0],
        np: [0.0, 1.0, 0.0],
        len: 4,
    }];
    let input = dp.span_from_f64(spans[0].nl, spans[0].np, 4).unwrap();
    let mut bytes = Vec::new();
    let mut obs =
        spanshade::trace::vcd_observer::VcdObserver::new(&mut bytes, &dp, &spans, "t").unwrap();
    Simulator::new(&dp).run_stream([input], 100, &mut obs);
    obs.finish().unwrap();
    let header = vcd::Parser::new(&bytes[..]).parse_header().unwrap();
    let save = spanshade::trace::gtkw::savefile(&dp, "t.vcd", "t.gtkw", 20);
    for r in REGISTERS.iter().filter(|r| r.uses.in_method(m)) {
        let Some(group) = r.trace else { continue };
        for n in names(r, r.name) {
            assert!(
                header.find_var(&["spanshade", group.scope(), &n]).is_some(),
                "{m}: {n} in scope {}",
                group.scope()
            );
            assert!(
                save.contains(&format!("spanshade.{}.{n}[", group.scope())),
                "{n} in the savefile"
            );
        }
        let title = save
            .lines()
            .find(|l| l.starts_with(&format!("-{}", group.title())))
            .unwrap_or_else(|| panic!("a savefile group for {group:?}"));
        assert!(
            title.split(' ').any(|w| w == r.name),
            "{} in `{title}`",
            r.name
        );
    }
    let untraced = REGISTERS
        .iter()
        .filter(|r| r.trace.is_none() || !r.uses.computed(dp.config()));
    for r in untraced {
        for n in names(r, r.name) {
            for scope in ["setup", "coefficients", "iteration"] {
                assert!(header.find_var(&["spanshade", scope, &n]).is_none(), "{n}");
            }
        }
    }
}

#[test]
fn span_lists_every_setup_register_golden_sets_record() {
    for m in Method::ALL {
        span_listing_of(m);
    }
}

fn span_listing_of(m: Method) {
    // the quadratic with rsqrt h lists every quadratic setup register
    let h = if m == Method::Quadratic {
        "rsqrt:6,1"
    } else {
        "cheb2"
    };
    let cfg = DatapathConfig {
        method: m,
        h: h.parse().unwrap(),
        ..DatapathConfig::default()
    };
    let mut args = vec![
        "span",
        "--nl",
        "1,0,0",
        "--np",
        "0,1,0",
        "--len",
        "5",
        "--format",
        "json",
        "--method",
        m.name(),
    ];
    if m == Method::Quadratic {
        args.extend(["--h", h]);
    }
    let o = spanshade(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let shown: Vec<String> = doc["setup"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["register"].as_str().unwrap().to_string())
        .collect();
    let mut want = Vec::new();
    for r in REGISTERS.iter().filter(|r| r.uses.computed(&cfg)) {
        if let Golden::Setup { name, .. } = r.golden {
            want.extend(names(r, name));
        }
    }
    assert_eq!(set(shown.clone()), set(want), "{m}: {shown:?}");
}
