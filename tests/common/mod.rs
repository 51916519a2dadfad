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

/// Whether `tool` is on the PATH (for tests that need GTKWave and skip without it).
pub fn have(tool: &str) -> bool {
    Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {tool}"))
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Whether an external `tool` is there for a test that needs it. Missing under `CI=true`, the
/// test fails; elsewhere it prints a visible skip on stderr and the caller returns.
pub fn require_tool(tool: &str, test: &str) -> bool {
    if have(tool) {
        return true;
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("{test}: `{tool}` is required under CI=true and is not on the PATH");
    }
    eprintln!("SKIP {test}: `{tool}` is not on the PATH (CI=true makes this a failure)");
    false
}
