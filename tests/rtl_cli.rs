//! `spanshade rtl` and `config --widths` from the command line, the bad inputs they refuse,
//! and `golden --check` on the timing files.

mod common;
use common::*;
use std::path::Path;

#[test]
fn rtl_writes_its_folder_and_refuses_a_full_one_unless_forced() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("rtl");
    let o = spanshade(&[
        "rtl",
        "--out",
        out.to_str().unwrap(),
        "--h",
        "cheb3",
        "--iter",
        "horner",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "spanshade_setup.v",
        "spanshade_iter.v",
        "spanshade_dp.v",
        "tb_spanshade_dp.v",
        "README.md",
        "design.toml",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let v = std::fs::read_to_string(out.join("spanshade_dp.v")).unwrap();
    assert!(v.contains("module spanshade_dp") && v.contains("h cheb3, iter horner"));
    // design.toml is the design point, loadable again
    let again = tmp.path().join("again");
    let cfg = out.join("design.toml");
    let o = spanshade(&[
        "rtl",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(again.join("spanshade_dp.v")).unwrap(),
        v
    );
    // a folder with something in it
    let args = ["rtl", "--out", out.to_str().unwrap()];
    assert_fails_naming(&args, 2, "--force");
    assert_fails_naming(&args, 2, "--out");
    std::fs::write(out.join("mine.txt"), "keep").unwrap();
    let o = spanshade(&["rtl", "--out", out.to_str().unwrap(), "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(out.join("mine.txt")).unwrap(),
        "keep"
    );
    assert!(!std::fs::read_to_string(out.join("spanshade_dp.v"))
        .unwrap()
        .contains("cheb3"));
    // a file where the folder should be
    let file = tmp.path().join("file");
    std::fs::write(&file, "x").unwrap();
    assert_fails_naming(&["rtl", "--out", file.to_str().unwrap()], 2, "not a folder");
}

#[test]
fn rtl_refuses_exact_h_naming_the_hardware_methods() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("rtl");
    let args = ["rtl", "--out", out.to_str().unwrap(), "--h", "exact"];
    assert_fails_naming(&args, 2, "cheb2");
    assert_fails_naming(&args, 2, "poly:");
    assert!(!out.exists(), "nothing written");
    // a design point too long for the dt ROM
    let args = [
        "rtl",
        "--out",
        out.to_str().unwrap(),
        "--unit-max-len",
        "100000",
    ];
    assert_fails_naming(&args, 2, "dt ROM");
}

#[test]
fn config_widths_prints_every_intermediate_from_the_design_point() {
    let o = spanshade(&["config", "--widths", "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    // default point: in = s16f14, so a component product is s32f28 and the dot product s34f28
    assert!(
        text.starts_with("stage,intermediate,format,width,frac\n"),
        "{text}"
    );
    assert!(
        text.contains("prep,Nl.c·Np.c (each component),s32f28,32,28"),
        "{text}"
    );
    assert!(
        text.contains("prep,r exact: the whole dot product,s34f28,34,28"),
        "{text}"
    );
    assert!(text.contains("pixel,N + W,s26f22,26,22"), "{text}");
    let o = spanshade(&[
        "config", "--widths", "--format", "csv", "--frac", "10", "--iter", "horner",
    ]);
    let text = stdout(&o);
    assert!(
        text.contains("A·t + Q (N exact)") && !text.contains("N + W"),
        "{text}"
    );
}

#[test]
fn golden_check_compares_the_timing_and_the_flags() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/narrow_sat");
    for (file, needle) in [
        ("pix0.hex", "pixel-0 edge"),
        ("ovf.hex", "overflow flags"),
        ("accept.hex", "accept edge"),
    ] {
        let dir = copy_set(&src);
        let path = dir.path().join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let w = &lines[3];
        let last = w.chars().last().unwrap().to_digit(16).unwrap();
        lines[3] = format!("{}{:x}", &w[..w.len() - 1], last ^ 1);
        std::fs::write(&path, lines.join("\n") + "\n").unwrap();
        let o = spanshade(&["golden", "--check", dir.path().to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "{file}");
        let err = stderr(&o);
        assert!(
            err.contains(&format!("span 3 {needle}")) && err.contains(file),
            "{err}"
        );
    }
    // the overflow flags of the narrow set are not all clear: N overflows
    let flags = std::fs::read_to_string(src.join("ovf.hex")).unwrap();
    let n_bit = 1u32 << rtl_model::config::RegId::N.index();
    assert!(flags
        .lines()
        .any(|l| u32::from_str_radix(l, 16).unwrap() & n_bit != 0));
    // a manifest whose digest is not its design point's
    let dir = copy_set(&src);
    let m = dir.path().join("manifest.toml");
    let text = std::fs::read_to_string(&m).unwrap();
    let digest = std::fs::read_to_string(src.join("digest.hex")).unwrap();
    std::fs::write(&m, text.replace(digest.trim(), &"0".repeat(64))).unwrap();
    assert_fails_naming(
        &["golden", "--check", dir.path().to_str().unwrap()],
        1,
        "design_sha256",
    );
}
