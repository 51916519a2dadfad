//! Inputs that were accepted and then silently ignored or written wrong: each is now refused
//! with an error naming the flag or the file at fault (exit 2), or is right.

mod common;
use common::*;

#[test]
fn golden_seed_above_i64_max_is_refused_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    // 2^63: a TOML integer is a signed 64-bit number, so the manifest could not hold it
    for seed in ["9223372036854775808", "18446744073709551615"] {
        assert_fails_naming(
            &["golden", "--out", out.to_str().unwrap(), "--seed", seed],
            2,
            "--seed",
        );
        assert!(!out.exists(), "{seed}: nothing is written");
    }
    for (args, flag) in [
        (
            &["sweep", "--seed", "9223372036854775808", "--spans", "2"][..],
            "--seed",
        ),
        (
            &["optimize", "--validate-seed", "9223372036854775808"],
            "--validate-seed",
        ),
    ] {
        let o = spanshade(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(
            err.contains(flag) && err.contains("must be 0 to 9223372036854775807"),
            "{err}"
        );
    }
}

#[test]
fn golden_seed_i64_max_round_trips_through_its_manifest() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    let max = "9223372036854775807";
    let o = spanshade(&[
        "golden",
        "--out",
        out.to_str().unwrap(),
        "--seed",
        max,
        "--spans",
        "2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("manifest.toml")).unwrap();
    let doc: toml::Table = text.parse().unwrap();
    assert_eq!(doc["seed"].as_integer(), Some(i64::MAX));
    let o = spanshade(&["golden", "--check", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn golden_manifest_seed_above_i64_max_is_an_error_naming_the_manifest() {
    let set = copy_set(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/default"
    )));
    let p = set.path().join("manifest.toml");
    let text = std::fs::read_to_string(&p).unwrap();
    let line = text.lines().find(|l| l.starts_with("seed = ")).unwrap();
    std::fs::write(&p, text.replace(line, "seed = 9223372036854775808")).unwrap();
    let o = spanshade(&["golden", "--check", set.path().to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("manifest.toml") && err.contains("seed"),
        "{err}"
    );
}

#[test]
fn mesh_workload_refuses_seed_spans_and_max_angle_instead_of_ignoring_them() {
    let dir = tempfile::tempdir().unwrap();
    let vcd = dir.path().join("t.vcd");
    let trace = ["trace", "--out", vcd.to_str().unwrap()];
    for cmd in [&["sweep"][..], &["optimize"], &trace] {
        for (flag, v) in [("--seed", "3"), ("--spans", "5"), ("--max-angle", "40")] {
            let mut args = cmd.to_vec();
            args.extend(["--workload", "mesh:sphere", flag, v]);
            assert_fails_naming(
                &args,
                2,
                &format!("{flag} {v}: does not apply to --workload mesh:sphere"),
            );
        }
    }
    assert!(!vcd.exists());
}

#[test]
fn random_and_grid_workloads_refuse_width_height_and_view() {
    for w in ["random", "grid"] {
        for (flag, v) in [("--width", "64"), ("--height", "64"), ("--view", "10,10")] {
            assert_fails_naming(
                &["sweep", "--workload", w, flag, v, "--spans", "2"],
                2,
                &format!("{flag} {v}: does not apply to --workload {w}"),
            );
        }
    }
    // golden's spans are random (its --workload and view flags are hidden)
    assert_fails_naming(&["golden", "--out", "g", "--width", "3"], 2, "--width 3");
}

#[test]
fn the_flags_a_workload_uses_are_still_accepted() {
    let o = spanshade(&[
        "sweep",
        "--workload",
        "mesh:sphere:6",
        "--width",
        "32",
        "--height",
        "32",
        "--view",
        "10,10",
        "--max-len",
        "32",
        "--frac",
        "10",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = spanshade(&[
        "sweep",
        "--workload",
        "grid",
        "--seed",
        "3",
        "--spans",
        "20",
        "--max-angle",
        "40",
        "--frac",
        "10",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn golden_check_and_update_refuse_flags_they_would_ignore() {
    let set = copy_set(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/default"
    )));
    let dir = set.path().to_str().unwrap();
    for mode in ["--check", "--update"] {
        for extra in [
            &["--seed", "4"][..],
            &["--fmt", "W=s20f18"],
            &["--frac", "12"],
        ] {
            let mut args = vec!["golden", mode, dir];
            args.extend_from_slice(extra);
            assert_fails_naming(
                &args,
                2,
                &format!("{} {}: does not apply to {mode}", extra[0], extra[1]),
            );
        }
    }
    let o = spanshade(&["golden", "--check", dir]);
    assert!(o.status.success(), "the set is untouched: {}", stderr(&o));
}

#[test]
fn trace_of_one_span_refuses_workload_flags() {
    let dir = tempfile::tempdir().unwrap();
    let vcd = dir.path().join("t.vcd");
    let one = [
        "trace",
        "--out",
        vcd.to_str().unwrap(),
        "--nl",
        "1,0,0",
        "--np",
        "0,1,0",
        "--len",
        "4",
    ];
    for (flag, v) in [
        ("--seed", "3"),
        ("--spans", "9"),
        ("--max-len", "8"),
        ("--workload", "grid"),
    ] {
        let mut args = one.to_vec();
        args.extend([flag, v]);
        assert_fails_naming(&args, 2, &format!("{flag} {v}: does not apply to --nl"));
    }
    assert!(!vcd.exists());
    let o = spanshade(&one);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// `spanshade config`'s TOML without the `[formats]` lines whose name `drop` picks.
fn config_without(dir: &std::path::Path, drop: &[&str]) -> std::path::PathBuf {
    let text = stdout(&spanshade(&["config"]));
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !drop.iter().any(|d| l.starts_with(&format!("{d} = "))))
        .collect();
    let p = dir.join("design.toml");
    std::fs::write(&p, kept.join("\n") + "\n").unwrap();
    p
}

#[test]
fn a_design_toml_without_the_formats_of_registers_it_does_not_compute_loads() {
    let dir = tempfile::tempdir().unwrap();
    // the default design point (quadratic, cheb2, fdiff) has no rsqrt unit, nlerp or recurrence
    let p = config_without(
        dir.path(),
        &["rs_x", "rs_y0", "rs_y2", "rs_xy2", "rs_y", "cos", "k"],
    );
    let o = spanshade(&["config", "--config", p.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // filled as the default design point's: the same bytes as `spanshade config`
    assert_eq!(stdout(&o), stdout(&spanshade(&["config"])));
}

#[test]
fn a_design_toml_without_a_format_it_uses_is_an_error_naming_register_and_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = config_without(dir.path(), &["W"]);
    let o = spanshade(&[
        "sweep",
        "--config",
        p.to_str().unwrap(),
        "--spans",
        "2",
        "-q",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("design.toml") && err.contains("missing the format of register W"),
        "{err}"
    );
}

#[test]
fn fmt_twice_for_one_register_is_refused_not_last_wins() {
    for cmd in [
        &["config"][..],
        &["span", "--nl", "1,0,0", "--np", "0,1,0", "--len", "4"],
        &["sweep", "--spans", "2", "-q"],
    ] {
        let mut args = cmd.to_vec();
        args.extend([
            "--fmt", "W=s26f24", "--fmt", "N=s24f22", "--fmt", "W=s20f18",
        ]);
        assert_fails_naming(
            &args,
            2,
            "--fmt W=s20f18: register W is already given by --fmt W=s26f24",
        );
    }
    // different registers are fine
    let o = spanshade(&["config", "--fmt", "W=s26f24", "--fmt", "N=s24f22"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn obj_with_an_unknown_statement_is_an_error_naming_the_line() {
    use spanshade::mesh::obj::parse;
    let tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (extra, word) in [
        ("vv 1 2 3\n", "vv"),
        ("curv 0 1 1 2\n", "curv"),
        ("F 1 2 3\n", "F"),
    ] {
        let text = format!("{tri}{extra}f 1 2 3\n");
        let Err(e) = parse(text.as_bytes(), "m.obj") else {
            panic!("{word}: accepted");
        };
        let e = e.to_string();
        assert!(
            e.contains(&format!("m.obj:4: unknown OBJ statement `{word}`")),
            "{e}"
        );
    }
    // the statements that do not change the shape still load, comments and blank lines too
    let text = format!(
        "# a comment\n\nmtllib m.mtl\no tri\ng side\ns 1\n{tri}vt 0 0\nvn 0 0 1\nusemtl red\nf 1//1 2//1 3//1\nl 1 2\n"
    );
    let (mesh, _) = parse(text.as_bytes(), "m.obj").unwrap();
    assert_eq!(mesh.triangles.len(), 1);
}

#[test]
fn sweep_axes_that_change_no_design_point_are_refused() {
    let base = [
        "sweep", "--spans", "2", "--frac", "10", "-q", "--method", "nlerp",
    ];
    for (extra, needle) in [
        (
            &["--h", "exact,cheb2"][..],
            "--h exact,cheb2: the quadratic's",
        ),
        (&["--iter", "horner"], "--iter horner: the quadratic's"),
        (
            &["--vary", "W.frac=10..=11"],
            "--vary W.frac=10..=11: register W is in no",
        ),
        (
            &["--fmt", "G=s20f18"],
            "--fmt G=s20f18: register G is in no",
        ),
    ] {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        assert_fails_naming(&args, 2, needle);
    }
    // with a quadratic point among them they change something
    let o = spanshade(&[
        "sweep",
        "--spans",
        "2",
        "--frac",
        "10",
        "-q",
        "--method",
        "nlerp,quadratic",
        "--h",
        "exact,cheb2",
        "--vary",
        "W.frac=10..=11",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}
