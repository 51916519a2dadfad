//! Running Yosys on Verilog text and reading its cell counts.
//!
//! The whole run is one script fed on stdin: the Verilog sources inlined as here-documents
//! (`read_verilog <<EOF`), then the flow's commands, then `tee -q -o /dev/stdout stat -json`, so
//! nothing is written to disk and the counts come back as JSON (`stat -json`, Yosys ≥ 0.10),
//! never scraped from the text report. A run that fails, times out or prints no counts is an
//! error carrying the last lines of its log; it is never read as zero area.
//!
//! The two flows are documented in [`Flow::commands`]. Both keep the design's hierarchy (no
//! `-flatten`), so the counts come per module: a design split into stage modules is costed
//! stage by stage.

use anyhow::{anyhow, bail, Context};
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A synthesis flow.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Flow {
    /// Generic two-input gates: `synth -noabc` then `abc -fast -g AND,NAND,OR,NOR,XOR,XNOR,MUX`.
    Gates,
    /// Lattice iCE40: `synth_ice40 -noflatten` (SB_LUT4, SB_CARRY, SB_DFF*, SB_RAM40_4K).
    Lut,
}

impl Flow {
    pub const ALL: [Flow; 2] = [Flow::Gates, Flow::Lut];

    pub fn name(self) -> &'static str {
        match self {
            Flow::Gates => "gates",
            Flow::Lut => "lut",
        }
    }

    /// The flow's Yosys commands for the design whose top module is `top`.
    ///
    /// * `gates`: `synth -top TOP -noabc` (coarse synthesis, techmap to Yosys's internal gate
    ///   library, no flattening), then ABC maps the logic onto AND, NAND, OR, NOR, XOR, XNOR
    ///   and MUX (plus NOT) with `-fast`: the default ABC script takes 15–25× longer on these
    ///   multiplier-heavy designs for ~15 % fewer gates, which would make a sweep impractical.
    ///   Flip-flops stay `$_DFF*`/`$_SDFF*` cells, one per register bit.
    /// * `lut`: `synth_ice40 -top TOP -noflatten -run :check; hierarchy -check`: 4-input LUTs
    ///   (`SB_LUT4`), carry cells (`SB_CARRY`), flip-flops (`SB_DFF*`) and block RAMs
    ///   (`SB_RAM40_4K`, which the dt ROM maps into), no DSPs. `-run :check` stops before
    ///   the script's last label, `check`, whose first pass `autoname` only renames cells but
    ///   took 54 % of the run (52.9 of 87 s CPU on the default design point, 1.6 GB of memory);
    ///   the label's other pass, `hierarchy -check`, is run after it. The cell counts are the
    ///   same with and without `autoname` (measured on the default point: 17 376 LUT4s,
    ///   1 236 carries, 752 flip-flops, 2 block RAMs either way).
    pub fn commands(self, top: &str) -> String {
        match self {
            Flow::Gates => format!(
                "synth -top {top} -noabc\nabc -fast -g AND,NAND,OR,NOR,XOR,XNOR,MUX\nopt_clean\n"
            ),
            Flow::Lut => {
                format!("synth_ice40 -top {top} -noflatten -run :check\nhierarchy -check\n")
            }
        }
    }

    /// Whether a cell of this type (as `stat` names it) is a flip-flop.
    pub fn is_register(self, cell: &str) -> bool {
        let c = cell.trim_start_matches('\\');
        match self {
            Flow::Gates => {
                c.starts_with("$_DFF") || c.starts_with("$_SDFF") || c.starts_with("$_DLATCH")
            }
            Flow::Lut => c.starts_with("SB_DFF"),
        }
    }

    /// The cell type the flow's cost counts besides flip-flops, if one type (`lut`: SB_LUT4).
    pub fn unit_cell(self) -> Option<&'static str> {
        match self {
            Flow::Gates => None,
            Flow::Lut => Some("SB_LUT4"),
        }
    }

    /// The flow's carry cell type, if it has one (`lut`: SB_CARRY).
    pub fn carry_cell(self) -> Option<&'static str> {
        match self {
            Flow::Gates => None,
            Flow::Lut => Some("SB_CARRY"),
        }
    }

    /// Whether a cell of this type is a block RAM (`lut`: SB_RAM40_4K*).
    pub fn is_ram(self, cell: &str) -> bool {
        let c = cell.trim_start_matches('\\');
        match self {
            Flow::Gates => false,
            Flow::Lut => c.starts_with("SB_RAM40_4K"),
        }
    }
}

impl std::str::FromStr for Flow {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> anyhow::Result<Flow> {
        Flow::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| anyhow!("unknown synthesis flow `{s}` (gates or lut)"))
    }
}

/// The cells of one module (its own, not its submodules': instances are left out).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ModuleCells {
    pub module: String,
    /// Cell type -> count.
    pub cells: BTreeMap<String, u64>,
}

/// The result of one synthesis run.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Synthesis {
    /// `yosys -V`'s line.
    pub yosys: String,
    pub flow: String,
    pub modules: Vec<ModuleCells>,
}

/// One Verilog source, by file name (for messages) and text.
pub struct Source<'a> {
    pub name: &'a str,
    pub text: &'a str,
}

/// The end marker of the here-documents (a line no Verilog source holds).
const EOF: &str = "SPANSHADE_VERILOG_EOF";

/// The whole script of a run: the sources, the flow, the counts.
pub fn script(sources: &[Source], top: &str, flow: Flow) -> String {
    let mut s = String::new();
    for src in sources {
        s.push_str(&format!("# {}\nread_verilog <<{EOF}\n", src.name));
        s.push_str(src.text);
        if !src.text.ends_with('\n') {
            s.push('\n');
        }
        s.push_str(EOF);
        s.push('\n');
    }
    s.push_str(&format!("hierarchy -check -top {top}\n"));
    s.push_str(&flow.commands(top));
    s.push_str("tee -q -o /dev/stdout stat -json\n");
    s
}

/// How many lines of a failed run's log an error carries.
const LOG_TAIL: usize = 15;

fn tail(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(LOG_TAIL)..].join("\n")
}

/// Run `yosys` on `script` (see [`script`]) with `timeout`; `what` names the design point in
/// errors. The counts of every module but `$`-internal ones.
pub fn run_script(
    script: &str,
    flow: Flow,
    timeout: Duration,
    what: &str,
) -> anyhow::Result<Synthesis> {
    let yosys = super::find("yosys")?;
    let version = super::version("yosys")?;
    let mut child = Command::new(&yosys)
        // `-v 2`: quiet but for the headers of passes up to depth 2 (on stderr), so that the
        // log of a run that fails or times out ends with the pass it was in.
        .args(["-v", "2", "-s", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("cannot run {}", yosys.display()))?;
    // Feed and drain on threads, so that a large design cannot fill a pipe and stall the run.
    let mut stdin = child.stdin.take().expect("piped stdin");
    let text = script.to_string();
    let feeder = std::thread::spawn(move || {
        let _ = stdin.write_all(text.as_bytes());
    });
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut b = Vec::new();
            let _ = r.read_to_end(&mut b);
            String::from_utf8_lossy(&b).into_owned()
        })
    };
    let out = drain(Box::new(child.stdout.take().expect("piped stdout")));
    let err = drain(Box::new(child.stderr.take().expect("piped stderr")));
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait()? {
            break Some(s);
        }
        if start.elapsed() >= timeout {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let _ = feeder.join();
    let stdout = out.join().unwrap_or_default();
    let stderr = err.join().unwrap_or_default();
    let log = format!("{stdout}{stderr}");
    let Some(status) = status else {
        bail!(
            "yosys ({} flow) timed out after {} s on {what}; the log's last lines:\n{}",
            flow.name(),
            timeout.as_secs_f64(),
            tail(&log)
        );
    };
    if !status.success() {
        bail!(
            "yosys ({} flow) failed ({status}) on {what}; the log's last lines:\n{}",
            flow.name(),
            tail(&log)
        );
    }
    let modules = parse_stat(&stdout).map_err(|e| {
        anyhow!(
            "yosys ({} flow) on {what}: {e}; the log's last lines:\n{}",
            flow.name(),
            tail(&log)
        )
    })?;
    Ok(Synthesis {
        yosys: version,
        flow: flow.name().to_string(),
        modules,
    })
}

/// The modules of `stat -json`'s output (the JSON object in `stdout`), without the instances
/// of other modules among their cells. No module, or a module with no cells, is an error:
/// a design has area.
pub fn parse_stat(stdout: &str) -> anyhow::Result<Vec<ModuleCells>> {
    let start = stdout
        .find('{')
        .ok_or_else(|| anyhow!("no `stat -json` output"))?;
    let end = stdout
        .rfind('}')
        .ok_or_else(|| anyhow!("no `stat -json` output"))?;
    let v: serde_json::Value = serde_json::from_str(&stdout[start..=end])
        .map_err(|e| anyhow!("`stat -json` output does not parse: {e}"))?;
    let mods = v
        .get("modules")
        .and_then(|m| m.as_object())
        .ok_or_else(|| anyhow!("`stat -json` output has no modules"))?;
    let names: Vec<String> = mods
        .keys()
        .map(|k| k.trim_start_matches('\\').to_string())
        .collect();
    let mut out = Vec::new();
    for (name, m) in mods {
        let name = name.trim_start_matches('\\').to_string();
        let by_type = m
            .get("num_cells_by_type")
            .and_then(|c| c.as_object())
            .ok_or_else(|| anyhow!("module {name}: no num_cells_by_type"))?;
        let mut cells = BTreeMap::new();
        for (t, n) in by_type {
            let t = t.trim_start_matches('\\');
            if names.iter().any(|m| m == t) {
                continue; // an instance of another module: counted there
            }
            let n = n
                .as_u64()
                .ok_or_else(|| anyhow!("module {name}: count of {t} is not a number"))?;
            cells.insert(t.to_string(), n);
        }
        out.push(ModuleCells {
            module: name,
            cells,
        });
    }
    if out.is_empty() || out.iter().all(|m| m.cells.values().sum::<u64>() == 0) {
        bail!("`stat -json` counts no cells");
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const STAT: &str = r#"
{
   "creator": "Yosys 0.23 (git sha1 7ce5011c24b)",
   "invocation": "stat -json ",
   "modules": {
      "\\spanshade_dp": {
         "num_cells":         3,
         "num_cells_by_type": { "$_AND_": 1, "$_SDFF_PP0_": 1, "spanshade_iter": 1 }
      },
      "\\spanshade_iter": {
         "num_cells":         2,
         "num_cells_by_type": { "$_XOR_": 2 }
      }
   },
   "design": { "num_cells": 5 }
}
"#;

    #[test]
    fn stat_json_is_read_per_module_without_instances() {
        let m = parse_stat(STAT).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].module, "spanshade_dp");
        assert_eq!(
            m[0].cells.len(),
            2,
            "the spanshade_iter instance is left out"
        );
        assert!(Flow::Gates.is_register("$_SDFF_PP0_"));
        assert!(!Flow::Gates.is_register("$_AND_"));
        assert!(Flow::Lut.is_register("SB_DFFESR") && !Flow::Lut.is_register("SB_LUT4"));
    }

    #[test]
    fn no_counts_is_an_error_not_zero() {
        assert!(parse_stat("").is_err());
        assert!(parse_stat("{ \"modules\": {} }").is_err());
        assert!(
            parse_stat("{ \"modules\": { \"\\\\m\": { \"num_cells_by_type\": {} } } }").is_err()
        );
    }

    #[test]
    fn the_script_inlines_the_sources_and_ends_with_the_counts() {
        let s = script(
            &[Source {
                name: "a.v",
                text: "module a; endmodule",
            }],
            "a",
            Flow::Gates,
        );
        assert!(s.starts_with("# a.v\nread_verilog <<SPANSHADE_VERILOG_EOF\nmodule a; endmodule\nSPANSHADE_VERILOG_EOF\n"));
        assert!(s.contains("abc -fast -g AND,NAND,OR,NOR,XOR,XNOR,MUX"));
        assert!(s.ends_with("stat -json\n"));
    }
}
