//! Shell completions and man pages come from the clap definition: they name every command and
//! flag the parser knows, and the shells accept them.

mod common;
use common::{assert_fails_naming, cmd, have};
use predicates::prelude::*;
use std::process::Command;

const COMMANDS: [&str; 9] = [
    "quantize",
    "paper",
    "span",
    "sweep",
    "trace",
    "golden",
    "config",
    "completions",
    "man",
];

#[test]
fn bash_completion_names_every_command_and_parses() {
    let out = cmd().args(["completions", "bash"]).assert().success();
    let script = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    for c in COMMANDS {
        assert!(script.contains(c), "{c} missing from the bash completion");
    }
    for flag in ["--target-lsb8", "--max-cycles", "--no-timing", "--rounding"] {
        assert!(
            script.contains(flag),
            "{flag} missing from the bash completion"
        );
    }
    if have("bash") {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("spanshade.bash");
        std::fs::write(&path, &script).unwrap();
        let st = Command::new("bash").arg("-n").arg(&path).status().unwrap();
        assert!(st.success(), "bash -n rejects the completion script");
    }
}

#[test]
fn every_shell_gets_a_script() {
    for (shell, marker) in [
        ("zsh", "#compdef spanshade"),
        ("fish", "complete -c spanshade"),
        ("elvish", "spanshade"),
        ("powershell", "Register-ArgumentCompleter"),
    ] {
        cmd()
            .args(["completions", shell])
            .assert()
            .success()
            .stdout(predicate::str::contains(marker).and(predicate::str::contains("sweep")));
    }
    assert_fails_naming(&["completions", "tcsh"], 2, "tcsh");
}

#[test]
fn man_pages_cover_the_program_and_each_command() {
    cmd().arg("man").assert().success().stdout(
        predicate::str::starts_with(".ie \\n(.g .ds Aq")
            .and(predicate::str::contains(".TH spanshade 1"))
            .and(predicate::str::contains(".SH SUBCOMMANDS"))
            .and(predicate::str::contains("spanshade\\-sweep")),
    );
    cmd().args(["man", "sweep"]).assert().success().stdout(
        predicate::str::contains(".TH spanshade-sweep 1")
            .and(predicate::str::contains("target\\-lsb8")),
    );
    assert_fails_naming(&["man", "nosuch"], 2, "no command `nosuch`");
}
