//! Finding and running the external hardware tools: Icarus Verilog (`iverilog`, `vvp`), Yosys
//! ([`yosys`]) and Verilator. Each run is a subprocess with its output captured; a missing tool is an error that
//! names it and how to install it. Nothing here knows about sweeps or golden sets beyond the
//! folder a testbench is handed.

pub mod yosys;

use anyhow::{anyhow, bail, Context};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Debian package of each tool, for the error message.
fn package(tool: &str) -> &'static str {
    match tool {
        "iverilog" | "vvp" => "iverilog",
        "verilator" => "verilator",
        "yosys" => "yosys",
        _ => "?",
    }
}

/// The tool on the PATH, or an error naming it and its package.
pub fn find(tool: &str) -> anyhow::Result<PathBuf> {
    which::which(tool).map_err(|_| {
        anyhow!(
            "`{tool}` is not on the PATH: install it (Debian: apt-get install -y {})",
            package(tool)
        )
    })
}

/// The first line the tool prints for its version.
pub fn version(tool: &str) -> anyhow::Result<String> {
    let path = find(tool)?;
    let flag = match tool {
        "iverilog" => "-V",
        "yosys" => "-V",
        _ => "--version",
    };
    let o = Command::new(&path)
        .arg(flag)
        .output()
        .with_context(|| format!("cannot run {}", path.display()))?;
    let text =
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr);
    Ok(text.lines().next().unwrap_or("").trim().to_string())
}

/// What a run printed.
#[derive(Clone, Debug)]
pub struct Run {
    pub success: bool,
    pub stdout: String,
    pub stderr: String,
}

fn run(cmd: &mut Command, what: &str) -> anyhow::Result<Run> {
    let o = cmd.output().with_context(|| format!("cannot run {what}"))?;
    Ok(Run {
        success: o.status.success(),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    })
}

/// Compile Verilog-2001 `sources` with Icarus into the simulation `out`.
pub fn icarus_compile(sources: &[PathBuf], out: &Path) -> anyhow::Result<()> {
    let iverilog = find("iverilog")?;
    let r = run(
        Command::new(iverilog)
            .arg("-g2001")
            .arg("-o")
            .arg(out)
            .args(sources),
        "iverilog",
    )?;
    if !r.success {
        bail!("iverilog failed:\n{}{}", r.stdout, r.stderr);
    }
    Ok(())
}

/// The verdict of a self-checking testbench: its last line is `PASS` or `FAIL`.
#[derive(Clone, Debug)]
pub struct Verdict {
    pub pass: bool,
    pub log: String,
}

/// Run a compiled testbench on the golden set in `golden`.
pub fn icarus_run(sim: &Path, golden: &Path) -> anyhow::Result<Verdict> {
    let vvp = find("vvp")?;
    let mut arg = std::ffi::OsString::from("+golden=");
    arg.push(golden);
    let r = run(Command::new(vvp).arg("-n").arg(sim).arg(arg), "vvp")?;
    let last = r.stdout.lines().last().unwrap_or("").trim();
    if !r.success || (last != "PASS" && last != "FAIL") {
        bail!(
            "vvp {} ended without a verdict:\n{}{}",
            sim.display(),
            r.stdout,
            r.stderr
        );
    }
    Ok(Verdict {
        pass: last == "PASS",
        log: r.stdout,
    })
}

/// `verilator --lint-only -Wall --top-module TOP` on `files` (linted together), with the
/// warnings `waived` turned off: the remaining warnings and errors, one per line (empty when
/// clean).
pub fn verilator_lint(
    files: &[PathBuf],
    top: &str,
    waived: &[&str],
) -> anyhow::Result<Vec<String>> {
    let verilator = find("verilator")?;
    let mut cmd = Command::new(verilator);
    cmd.arg("--lint-only")
        .arg("-Wall")
        .arg("--top-module")
        .arg(top);
    for w in waived {
        cmd.arg(format!("-Wno-{w}"));
    }
    let r = run(cmd.args(files), "verilator")?;
    let issues: Vec<String> = r
        .stderr
        .lines()
        .chain(r.stdout.lines())
        .filter(|l| l.starts_with('%'))
        .map(str::to_string)
        .collect();
    if !r.success && issues.is_empty() {
        bail!("verilator failed:\n{}", r.stderr);
    }
    Ok(issues)
}
