//! `spanshade rtl`: Verilog of a design point, with its self-checking testbench.

use crate::design::DesignArgs;
use anyhow::anyhow;
use rtl_model::Datapath;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct RtlArgs {
    #[command(flatten)]
    pub design: DesignArgs,
    /// Folder to write spanshade_dp.v, tb_spanshade_dp.v, README.md and design.toml into
    /// (created if needed; refused if it holds anything, unless --force).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Write into a folder that is not empty, replacing the RTL files in it.
    #[arg(long)]
    pub force: bool,
}

pub fn run(a: RtlArgs) -> anyhow::Result<()> {
    let cfg = a.design.resolve()?;
    let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point: {e}"))?;
    let files = crate::rtl::write_rtl(&a.out, &dp, a.force, "--out")?;
    crate::output::stdout::note(&format!(
        "{}: {} files; run: iverilog -g2001 -o sim {}/*.v && vvp -n sim +golden=SET",
        a.out.display(),
        files.len(),
        a.out.display()
    ));
    Ok(())
}
