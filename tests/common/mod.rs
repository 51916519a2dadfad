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

/// The command failed with exit status `code`, one `Error:` line naming `needle`, and no panic.
pub fn assert_fails_naming(args: &[&str], code: i32, needle: &str) {
    let o = spanshade(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert!(err.contains(needle), "{args:?}: `{needle}` not in: {err}");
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
