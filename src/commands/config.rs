//! `spanshade config`: print a design point as TOML, a starting file to edit; with `--widths`,
//! the exact width and binary point of every intermediate instead.

use crate::design::DesignArgs;
use crate::output::{render, OutputFormat};
use rtl_model::config::intermediates;
use rtl_model::Datapath;
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct ConfigArgs {
    #[command(flatten)]
    pub design: DesignArgs,
    /// Print every exact intermediate of the datapath (stage, expression, signed width,
    /// fraction bits) instead of the TOML: what RTL must size its wires to.
    #[arg(long)]
    pub widths: bool,
    /// Output format of --widths.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table, requires = "widths")]
    pub format: OutputFormat,
}

/// One row of `--widths`.
#[derive(Serialize)]
struct WidthRow {
    stage: &'static str,
    intermediate: String,
    /// As a format: `s<width>f<frac>` (every intermediate is signed).
    format: String,
    width: u32,
    frac: i32,
}

pub fn run(a: ConfigArgs) -> anyhow::Result<()> {
    let cfg = a.design.resolve()?;
    let dp = Datapath::new(cfg.clone())?;
    if a.widths {
        let rows: Vec<WidthRow> = intermediates(&cfg)
            .into_iter()
            .map(|i| WidthRow {
                stage: i.stage,
                intermediate: i.expr,
                format: format!("s{}f{}", i.size.width, i.size.frac),
                width: i.size.width,
                frac: i.size.frac,
            })
            .collect();
        return super::print_bytes(&render(a.format, &rows)?);
    }
    let text = format!(
        "# spanshade design point (load with --config FILE.toml).\n\
         # Formats: s<W>f<F> signed / u<W>f<F> unsigned, W bits, F fraction bits.\n\
         # h: exact | cheb2 | cheb3 | \"poly:c0,c1,...\" | \"rsqrt:S,I\"; iter: fdiff | horner;\n\
         # rounding: trunc | nearest | even; overflow: wrap | sat.\n\
         # Setup latency of this design point: {} clocks.\n\n{}",
        dp.setup_latency(),
        cfg.to_toml_string()
    );
    super::print_bytes(text.as_bytes())
}
