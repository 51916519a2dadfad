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

/// Whether `tool` is on the PATH (for tests that need GTKWave and skip without it).
pub fn have(tool: &str) -> bool {
    Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {tool}"))
        .output()
        .is_ok_and(|o| o.status.success())
}
