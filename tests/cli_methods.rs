//! `--method`: the competing methods from the command line — a sweep axis, TOML, the flags a
//! method does not use, and the RTL's refusal.

mod common;
use common::*;

fn col(h: &csv::StringRecord, name: &str) -> usize {
    h.iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn method_is_a_sweep_axis_with_each_methods_floor() {
    let o = spanshade(&[
        "sweep",
        "--spans",
        "40",
        "--max-len",
        "64",
        "--max-angle",
        "90",
        "--frac",
        "12",
        "--method",
        "quadratic,nlerp,recurrence",
        "--h",
        "cheb2,exact",
        "--format",
        "csv",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let h = r.headers().unwrap().clone();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    let methods: Vec<&str> = rows.iter().map(|x| &x[col(&h, "method")]).collect();
    // the quadratic once per h, the others once
    assert_eq!(methods, ["quadratic", "quadratic", "nlerp", "recurrence"]);
    let floor = |i: usize| {
        rows[i][col(&h, "floor_max_err_vec")]
            .parse::<f64>()
            .unwrap()
    };
    let max = |i: usize| rows[i][col(&h, "max_err_vec")].parse::<f64>().unwrap();
    // the float recurrence is slerp (but for the rsqrt unit's algorithm, 6,2: ~2^-22 relative);
    // float nlerp is not (its error grows with the angle)
    assert!(floor(3) < 1e-5, "recurrence floor {}", floor(3));
    assert!(floor(2) > 1e-3, "nlerp floor {}", floor(2));
    for (i, row) in rows.iter().enumerate() {
        // within a few 8-bit levels of its floor at --frac 12
        assert!(
            max(i) >= floor(i) * 0.5 && max(i) < floor(i) + 0.02,
            "row {i}: {} floor {}",
            max(i),
            floor(i)
        );
        assert_eq!(&row[col(&h, "overflows")], "0", "row {i}");
    }
    // each method's cost counts its own hardware
    let cost = |i: usize| rows[i][col(&h, "cost_bits")].parse::<u64>().unwrap();
    assert!(cost(2) != cost(0) && cost(3) != cost(0) && cost(2) != cost(3));
}

#[test]
fn flags_a_method_does_not_use_are_errors_naming_them() {
    let base = ["span", "--nl", "1,0,0", "--np", "0,1,0", "--len", "5"];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        a.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    for (extra, needle) in [
        (&["--method", "nlerp", "--h", "cheb3"][..], "--h cheb3"),
        (
            &["--method", "recurrence", "--iter", "horner"][..],
            "--iter horner",
        ),
        (
            &["--method", "nlerp", "--fmt", "G=s8f4"][..],
            "register G is not in --method nlerp",
        ),
        (
            &["--method", "recurrence", "--fmt", "W=s20f16"][..],
            "register W",
        ),
        (
            &["--fmt", "cos=s20f16"][..],
            "register cos is not in --method quadratic",
        ),
    ] {
        let a = with(extra);
        let a: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
        let o = spanshade(&a);
        assert!(!o.status.success(), "{a:?}");
        assert!(stderr(&o).contains(needle), "{a:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{a:?}");
    }
    let o = spanshade(
        &with(&["--method", "slerp"])
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>(),
    );
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("quadratic, nlerp or recurrence"),
        "{}",
        stderr(&o)
    );
    // a method's own register is fine
    let o = spanshade(
        &with(&["--method", "recurrence", "--fmt", "cos=s36f34"])
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_methods_design_point_round_trips_through_toml() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rec.toml");
    let o = spanshade(&["config", "--method", "recurrence", "--frac", "12"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let toml = stdout(&o);
    assert!(toml.contains("method = \"recurrence\"\n"), "{toml}");
    assert!(
        toml.contains("rsqrt = \"6,2\"\n"),
        "the default unit is written: {toml}"
    );
    std::fs::write(&path, &toml).unwrap();
    let p = path.to_str().unwrap();
    let span = |extra: &[&str]| {
        let mut a = vec![
            "span",
            "--nl",
            "1,0,0",
            "--np",
            "0,0.6,0.8",
            "--len",
            "9",
            "--format",
            "json",
        ];
        a.extend_from_slice(extra);
        spanshade(&a)
    };
    let a = span(&["--config", p]);
    let b = span(&["--method", "recurrence", "--frac", "12"]);
    assert!(a.status.success(), "{}", stderr(&a));
    assert_eq!(stdout(&a), stdout(&b));
    // the quadratic's TOML has no method key (its files are what they were)
    let q = stdout(&spanshade(&["config"]));
    assert!(!q.contains("method") && !q.contains("rsqrt ="), "{q}");
    // --rsqrt is kept, and a file's unit is the design point's
    let o = spanshade(&["config", "--method", "nlerp", "--rsqrt", "5,1"]);
    let toml = stdout(&o);
    assert!(toml.contains("rsqrt = \"5,1\"\n"), "{toml}");
    std::fs::write(&path, &toml).unwrap();
    let a = span(&["--config", p]);
    let b = span(&["--method", "nlerp", "--rsqrt", "5,1"]);
    let c = span(&["--method", "nlerp"]);
    assert!(a.status.success(), "{}", stderr(&a));
    assert_eq!(stdout(&a), stdout(&b));
    assert_ne!(stdout(&a), stdout(&c), "5,1 is not the default unit");
}

/// `--rsqrt S,I` sweeps the unit of nlerp and the recurrence: a column of its own, fewer
/// Newton steps cost less and err more.
#[test]
fn rsqrt_is_a_sweep_axis_of_the_methods_with_its_own_column() {
    let o = spanshade(&[
        "sweep",
        "--spans",
        "30",
        "--max-len",
        "64",
        "--frac",
        "18",
        "--method",
        "quadratic,nlerp,recurrence",
        "--rsqrt",
        "4,0,6,2",
        "--format",
        "csv",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let h = r.headers().unwrap().clone();
    assert_eq!(col(&h, "rsqrt"), col(&h, "method") + 1);
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    let keys: Vec<(&str, &str)> = rows
        .iter()
        .map(|x| (&x[col(&h, "method")], &x[col(&h, "rsqrt")]))
        .collect();
    assert_eq!(
        keys,
        [
            ("quadratic", ""),
            ("nlerp", "4,0"),
            ("nlerp", "6,2"),
            ("recurrence", "4,0"),
            ("recurrence", "6,2"),
        ]
    );
    let num = |i: usize, c: &str| rows[i][col(&h, c)].parse::<f64>().unwrap();
    for (coarse, fine) in [(1, 2), (3, 4)] {
        // a 4-bit seed alone is off by a few percent (several levels); 6,2 is not
        assert!(
            num(coarse, "max_err_lsb8") > 2.0 && num(fine, "max_err_lsb8") < 1.0,
            "rows {coarse} {fine}"
        );
        assert!(num(coarse, "cost_bits") < num(fine, "cost_bits"));
        // the floor is the method with the unit's algorithm: it moves with S,I
        assert!(num(coarse, "floor_max_err_vec") > num(fine, "floor_max_err_vec"));
    }
    assert!(rows[0][col(&h, "label")].contains("method=quadratic"));
    assert!(rows[1][col(&h, "label")].contains("rsqrt=4,0"));
}

#[test]
fn bad_rsqrt_values_are_errors_naming_the_flag() {
    let span = ["span", "--nl", "1,0,0", "--np", "0,1,0", "--len", "5"];
    for (extra, needle) in [
        (
            &["--rsqrt", "6,2"][..],
            "--rsqrt 6,2: the rsqrt unit of --method nlerp or recurrence",
        ),
        (&["--method", "nlerp", "--rsqrt", "13,1"][..], "--rsqrt"),
        (
            &["--method", "nlerp", "--rsqrt", "6,5"][..],
            "Newton steps I from 0 to 4",
        ),
        (&["--method", "recurrence", "--rsqrt", "6"][..], "--rsqrt"),
    ] {
        let mut a = span.to_vec();
        a.extend_from_slice(extra);
        let o = spanshade(&a);
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        assert!(stderr(&o).contains(needle), "{a:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{a:?}");
    }
    for (extra, needle) in [
        (&["--method", "nlerp", "--rsqrt", "6,1,8"][..], "S,I pairs"),
        (
            &["--method", "nlerp", "--rsqrt", "6,1,6,1"][..],
            "listed twice",
        ),
        (&["--rsqrt", "6,1"][..], "no such point"),
    ] {
        let mut a = vec!["sweep", "--spans", "5", "-q"];
        a.extend_from_slice(extra);
        let o = spanshade(&a);
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        assert!(stderr(&o).contains(needle), "{a:?}: {}", stderr(&o));
    }
    // a quadratic design file with the methods' unit is refused, naming it
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("q.toml");
    let q = stdout(&spanshade(&["config"]));
    std::fs::write(&path, format!("rsqrt = \"6,1\"\n{q}")).unwrap();
    let p = path.to_str().unwrap();
    let o = spanshade(&[
        "span", "--config", p, "--nl", "1,0,0", "--np", "0,1,0", "--len", "3",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("rsqrt 6,1"), "{}", stderr(&o));
}

/// The rsqrt units are traced: nlerp's per-pixel rows in the iteration scope (group "pixel
/// rsqrt unit"), the recurrence's rs_* in the setup scope (group "rsqrt unit").
#[test]
fn the_methods_rsqrt_units_are_traced() {
    let dir = tempfile::tempdir().unwrap();
    for (method, rows, group) in [
        (
            "nlerp",
            &["ny_x", "ny_y0", "ny_y2", "ny_xy2", "ny_y", "ny"][..],
            "pixel rsqrt unit",
        ),
        (
            "recurrence",
            &["rs_x", "rs_y0", "rs_y2", "rs_xy2", "rs_y"][..],
            "rsqrt unit",
        ),
    ] {
        let vcd = dir.path().join(format!("{method}.vcd"));
        let v = vcd.to_str().unwrap();
        let o = spanshade(&[
            "trace",
            "--out",
            v,
            "--method",
            method,
            "--nl",
            "1,0,0",
            "--np",
            "0,0.6,0.8",
            "--len",
            "12",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = std::fs::read_to_string(&vcd).unwrap();
        let scope = if method == "nlerp" {
            "iteration"
        } else {
            "setup"
        };
        let body = &text[text.find(&format!("$scope module {scope} $end")).unwrap()..];
        let body = &body[..body.find("$upscope").unwrap()];
        for r in rows {
            assert!(
                body.contains(&format!(" {r} [")),
                "{method}: {r} in {scope}"
            );
        }
        let gtkw = std::fs::read_to_string(vcd.with_extension("gtkw")).unwrap();
        assert!(gtkw.contains(group), "{method}: savefile group {group}");
    }
}

/// A golden set records its rsqrt units' seed ROMs in `[rom]` (RTL can be written from the set
/// alone), and `golden --check` compares them with the model's.
#[test]
fn golden_sets_record_the_methods_seed_roms_and_check_them() {
    let dir = tempfile::tempdir().unwrap();
    for (method, table, other, words, first) in [
        ("nlerp", "ny_seed", "rsqrt_seed", 24, 8),
        ("recurrence", "rsqrt_seed", "ny_seed", 24, 8),
    ] {
        let out = dir.path().join(method);
        let o = out.to_str().unwrap();
        let w = spanshade(&[
            "golden", "--out", o, "--method", method, "--rsqrt", "5,1", "--spans", "3",
        ]);
        assert!(w.status.success(), "{}", stderr(&w));
        let path = out.join("manifest.toml");
        let mut m: toml::Table = toml::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let rom = m["rom"].as_table().unwrap().clone();
        let seed = rom[table].as_table().unwrap();
        assert_eq!(seed["unit"].as_str(), Some("5,1"), "{method}");
        assert_eq!(seed["first_index"].as_integer(), Some(first));
        assert_eq!(
            seed["words"].as_array().unwrap().len(),
            words,
            "3·2^(S-2) words"
        );
        assert!(!rom.contains_key(other), "{method} has no {other}");
        assert!(spanshade(&["golden", "--check", o]).status.success());
        // one seed word changed: the check names [rom]
        let mut bad = rom.clone();
        let s = bad[table].as_table_mut().unwrap();
        s["words"].as_array_mut().unwrap()[3] = toml::Value::String("0000".into());
        m.insert("rom".into(), toml::Value::Table(bad));
        std::fs::write(&path, toml::to_string(&m).unwrap()).unwrap();
        let c = spanshade(&["golden", "--check", o]);
        assert_eq!(c.status.code(), Some(1), "{method}: {}", stderr(&c));
        let all = format!("{}{}", stdout(&c), stderr(&c));
        assert!(all.contains("[rom]"), "{all}");
    }
    // a quadratic set without an rsqrt unit has neither table (its manifest is as before)
    let q = std::fs::read_to_string("tests/golden/default/manifest.toml").unwrap();
    assert!(!q.contains("rsqrt_seed") && !q.contains("ny_seed"));
}
