//! The committed golden sets pass, and the check catches real regressions: a flipped bit, a
//! changed design point, a truncated file, a missing or malformed manifest.

mod common;
use common::*;
use spanshade::golden::check;

#[test]
fn every_committed_set_matches_the_model_bit_for_bit() {
    let sets = golden_sets();
    assert!(sets.len() >= 6, "at least six committed sets");
    for s in sets {
        let r = check(&s).unwrap_or_else(|e| panic!("{}: {e:#}", s.display()));
        assert!(r.passed(), "{}: {:?}", s.display(), r.first);
        assert!(r.words > 20_000);
    }
}

#[test]
fn the_sets_cover_the_design_space() {
    let ms: Vec<_> = golden_sets()
        .iter()
        .map(|s| spanshade::golden::read_manifest(s).unwrap())
        .collect();
    let has = |f: &dyn Fn(&rtl_model::DatapathConfig) -> bool| ms.iter().any(|m| f(&m.design));
    use rtl_model::config::{HMethod, IterMethod};
    use rtl_model::fixed_point::{OverflowMode, Rounding};
    assert!(has(&|c| *c == rtl_model::DatapathConfig::default()));
    for r in Rounding::ALL {
        assert!(has(&|c| c.rounding == r), "{r}");
    }
    for h in [HMethod::Exact, HMethod::Cheb2, HMethod::Cheb3] {
        assert!(has(&|c| c.h == h), "{h}");
    }
    // the rsqrt unit with Newton steps
    assert!(has(&|c| c.h.rsqrt().is_some_and(|u| u.iters >= 1)));
    for i in IterMethod::ALL {
        assert!(has(&|c| c.iter == i), "{i}");
    }
    for o in OverflowMode::ALL {
        // a narrow point with overflows under each mode: N cannot hold 1.0
        assert!(
            has(&|c| c.overflow == o && c.formats[rtl_model::config::RegId::N].max_value() < 1.0),
            "{o}"
        );
    }
    for m in &ms {
        assert!(m.spans >= 200);
    }
}

#[test]
fn a_flipped_bit_fails_the_check_and_is_named() {
    let src = &golden_sets()[0];
    let dir = copy_set(src);
    let path = dir.path().join("n.hex");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    // line 101: global pixel 33, component y; the spans start with lengths 1, 2 and 256, so it
    // is pixel 30 of span 2
    let line = 100;
    let original = lines[line].clone();
    lines[line] = flip_lowest_bit(&original);
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    let r = check(dir.path()).unwrap();
    assert_eq!(r.mismatches, 1);
    let m = &r.first[0];
    assert_eq!(
        (
            m.file.as_str(),
            m.line,
            m.span,
            m.pixel,
            m.register.as_str()
        ),
        ("n.hex", line + 1, 2, Some(30), "N_y")
    );
    assert_eq!(m.actual, original);
    assert_eq!(m.expected, lines[line]);
    assert_eq!(r.sha_mismatches, vec!["n.hex".to_string()]);
    // and the command says so, with exit status 1
    let o = spanshade(&["golden", "--check", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("1 of") && err.contains("span 2 pixel 30 N_y") && err.contains(&original),
        "{err}"
    );
}

fn flip_lowest_bit(word: &str) -> String {
    let last = word.chars().last().unwrap().to_digit(16).unwrap();
    format!("{}{:x}", &word[..word.len() - 1], last ^ 1)
}

#[test]
fn a_changed_design_point_fails_the_check() {
    let src = golden_sets()
        .into_iter()
        .find(|s| s.ends_with("default"))
        .unwrap();
    let dir = copy_set(&src);
    let mpath = dir.path().join("manifest.toml");
    let text = std::fs::read_to_string(&mpath).unwrap();
    assert!(text.contains("rounding = \"nearest\""));
    std::fs::write(
        &mpath,
        text.replace("rounding = \"nearest\"", "rounding = \"trunc\""),
    )
    .unwrap();
    let r = check(dir.path()).unwrap();
    assert!(r.mismatches > 100, "{}", r.mismatches);
    assert_fails_naming(
        &["golden", "--check", dir.path().to_str().unwrap()],
        1,
        "words differ",
    );
}

#[test]
fn a_truncated_file_is_a_clear_error() {
    let dir = copy_set(&golden_sets()[0]);
    let path = dir.path().join("n.hex");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, &text[..text.len() / 2]).unwrap();
    let e = check(dir.path()).unwrap_err().to_string();
    assert!(e.contains("n.hex"), "{e}");
    assert_fails_naming(
        &["golden", "--check", dir.path().to_str().unwrap()],
        2,
        "n.hex",
    );
    // a line cut in the middle of a word
    let cut = &text[..text.len() / 2 - 3];
    std::fs::write(&path, cut).unwrap();
    assert_fails_naming(
        &["golden", "--check", dir.path().to_str().unwrap()],
        2,
        "n.hex",
    );
}

#[test]
fn a_missing_or_malformed_manifest_is_a_clear_error() {
    let dir = copy_set(&golden_sets()[0]);
    let m = dir.path().join("manifest.toml");
    std::fs::write(&m, "version = 1\nseed = \"x\"\n").unwrap();
    assert_fails_naming(
        &["golden", "--check", dir.path().to_str().unwrap()],
        2,
        "malformed manifest",
    );
    std::fs::remove_file(&m).unwrap();
    assert_fails_naming(
        &["golden", "--check", dir.path().to_str().unwrap()],
        2,
        "manifest",
    );
}

#[test]
fn update_rewrites_a_set_identically_when_the_model_is_unchanged() {
    let src = golden_sets()
        .into_iter()
        .find(|s| s.ends_with("narrow_wrap"))
        .unwrap();
    let dir = copy_set(&src);
    let o = spanshade(&["golden", "--update", dir.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for e in std::fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        let fresh = std::fs::read(dir.path().join(p.file_name().unwrap())).unwrap();
        assert!(
            fresh == std::fs::read(&p).unwrap(),
            "{} changed",
            p.display()
        );
    }
}
