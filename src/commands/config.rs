//! `spanshade config`: print a design point as TOML, a starting file to edit.

use crate::design::DesignArgs;
use rtl_model::Datapath;

#[derive(clap::Args, Debug)]
pub struct ConfigArgs {
    #[command(flatten)]
    pub design: DesignArgs,
}

pub fn run(a: ConfigArgs) -> anyhow::Result<()> {
    let cfg = a.design.resolve()?;
    let dp = Datapath::new(cfg.clone())?;
    let text = format!(
        "# spanshade design point (load with --config FILE.toml).\n\
         # Formats: s<W>f<F> signed / u<W>f<F> unsigned, W bits, F fraction bits.\n\
         # h: exact | cheb2 | cheb3 | \"poly:c0,c1,...\"; iter: fdiff | horner;\n\
         # rounding: trunc | nearest | even; overflow: wrap | sat.\n\
         # Setup latency of this design point: {} clocks.\n\n{}",
        dp.setup_latency(),
        cfg.to_toml_string()
    );
    super::print_bytes(text.as_bytes())
}
