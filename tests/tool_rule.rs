//! The rule for tests that need an external tool (tests/common `require_tools`): a missing
//! tool fails the test under CI=true and prints a visible skip elsewhere; it never passes
//! silently. Checked by running this binary's own ignored probe test as a child process.

mod common;

const MISSING: &str = "spanshade-no-such-tool-for-the-test";

#[test]
#[ignore = "run as a child process by the tests below"]
fn probe_needs_a_missing_tool() {
    if !common::require_tools(&["sh", MISSING]) {
        return;
    }
    unreachable!("{MISSING} was found");
}

fn run_probe(ci: Option<&str>) -> std::process::Output {
    let mut c = std::process::Command::new(std::env::current_exe().unwrap());
    c.args([
        "--ignored",
        "--exact",
        "probe_needs_a_missing_tool",
        "--test-threads",
        "1",
    ]);
    c.env_remove("CI");
    if let Some(v) = ci {
        c.env("CI", v);
    }
    c.output().unwrap()
}

#[test]
fn a_missing_tool_fails_the_test_under_ci() {
    let o = run_probe(Some("true"));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(!o.status.success(), "passed under CI=true: {out}");
    assert!(out.contains(MISSING), "{out}");
}

#[test]
fn a_missing_tool_is_a_visible_skip_outside_ci() {
    let o = run_probe(None);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("SKIPPED") && err.contains(MISSING),
        "no visible skip: {err}"
    );
}
