//! `spanshade rtl`: Verilog of a design point, with its self-checking testbench; with
//! `--area`, its synthesized cell counts instead (or as well, with `--out`).

use crate::area::{report, SynthArgs};
use crate::design::DesignArgs;
use crate::output::{render, OutputFormat};
use crate::toolchain::yosys::Flow;
use anyhow::anyhow;
use rtl_model::Datapath;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct RtlArgs {
    #[command(flatten)]
    pub design: DesignArgs,
    /// Folder to write the Verilog (one file per module, top spanshade_dp.v), tb_spanshade_dp.v,
    /// README.md and design.toml into
    /// (created if needed; refused if it holds anything, unless --force).
    #[arg(long, value_name = "DIR", required_unless_present = "area")]
    pub out: Option<PathBuf>,
    /// Write into a folder that is not empty, replacing the RTL files in it.
    #[arg(long)]
    pub force: bool,
    /// Synthesize the RTL with Yosys and print its cells per stage, registers apart from
    /// logic, under the generic-gates and the iCE40 LUT flows (needs `yosys`).
    #[arg(long)]
    pub area: bool,
    /// Output format of --area.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table, requires = "area")]
    pub format: OutputFormat,
    /// Synthesis flows of --area, a comma list (gates: generic two-input gates; lut: iCE40).
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = Flow::ALL,
          requires = "area")]
    pub flow: Vec<Flow>,
    #[command(flatten)]
    pub synth: SynthArgs,
}

pub fn run(a: RtlArgs) -> anyhow::Result<()> {
    let cfg = a.design.resolve()?;
    let dp = Datapath::new(cfg.clone()).map_err(|e| anyhow!("design point: {e}"))?;
    if let Some(out) = &a.out {
        let files = crate::rtl::write_rtl(out, &dp, a.force, "--out")?;
        crate::output::stdout::note(&format!(
            "{}: {} files; run: iverilog -g2001 -o sim {}/*.v && vvp -n sim +golden=SET",
            out.display(),
            files.len(),
            out.display()
        ));
    }
    if a.area {
        let mut flows = a.flow.clone();
        flows.dedup();
        let rows = report::area_rows(&cfg, &flows, &a.synth)?;
        for n in report::flow_notes(&flows) {
            crate::output::stdout::note(&n);
        }
        super::print_bytes(&render(a.format, &rows)?)?;
    }
    Ok(())
}
