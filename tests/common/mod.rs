//! Helpers shared by the CLI integration tests.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Run the `spanshade` binary with `args`.
pub fn spanshade(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spanshade"))
        .args(args)
        .output()
        .expect("run spanshade")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `spanshade` as an `assert_cmd` command: `cmd().args(..).assert().success().stdout(pred)`,
/// whose failures print the command line, its status and both streams.
pub fn cmd() -> assert_cmd::Command {
    assert_cmd::Command::new(env!("CARGO_BIN_EXE_spanshade"))
}

/// The command failed with exit status `code`, saying `needle` on stderr, without a panic.
pub fn assert_fails_naming(args: &[&str], code: i32, needle: &str) {
    use predicates::prelude::*;
    cmd()
        .args(args)
        .assert()
        .code(code)
        .stderr(predicate::str::contains(needle).and(predicate::str::contains("panicked").not()));
}

/// Whether `tool` is on the PATH.
pub fn have(tool: &str) -> bool {
    Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {tool}"))
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Whether the test is running under CI (`CI=true`), where a missing tool is a failure.
pub fn under_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// A visible skip line. It goes to the process's stderr directly, which the test harness does
/// not capture (it captures only the print macros), so it shows without `--nocapture`.
pub fn skip(what: &str) {
    use std::io::Write;
    let _ = writeln!(
        std::io::stderr(),
        "SKIPPED: {} needs {what}, which is missing (under CI=true this is a failure)",
        std::thread::current().name().unwrap_or("a test")
    );
}

/// The one rule for tests that need external tools (gtkwave, xvfb-run, iverilog, verilator,
/// yosys, ...): true when all of `tools` are on the PATH; otherwise, under `CI=true` the test
/// FAILS (panics), and elsewhere it prints a visible skip on stderr and the caller returns.
///
/// ```ignore
/// if !require_tools(&["gtkwave", "xvfb-run"]) { return; }
/// ```
#[track_caller]
pub fn require_tools(tools: &[&str]) -> bool {
    let missing: Vec<&str> = tools.iter().copied().filter(|t| !have(t)).collect();
    if missing.is_empty() {
        return true;
    }
    let what = missing.join(", ");
    if under_ci() {
        panic!("CI=true and {what} not on the PATH: install it (see README, Prerequisites)");
    }
    skip(&what);
    false
}

/// The committed golden sets (every folder of tests/golden with a manifest), sorted.
pub fn golden_sets() -> Vec<std::path::PathBuf> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let mut v: Vec<std::path::PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("manifest.toml").exists())
        .collect();
    v.sort();
    v
}

/// A private copy of a golden set, to tamper with.
pub fn copy_set(src: &std::path::Path) -> tempfile::TempDir {
    let dst = tempfile::tempdir().unwrap();
    for e in std::fs::read_dir(src).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, dst.path().join(p.file_name().unwrap())).unwrap();
    }
    dst
}
