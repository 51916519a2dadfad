//! The synthesis flags every command that runs Yosys shares (`rtl --area`, `sweep` and
//! `optimize` with `--cost gates|lut`): defined here once.

use anyhow::anyhow;
use std::path::PathBuf;
use std::time::Duration;

#[derive(clap::Args, Debug, Clone, Default)]
pub struct SynthArgs {
    /// Folder of cached Yosys results, one file per synthesized RTL + flow + Yosys version
    /// [default: $XDG_CACHE_HOME/spanshade/yosys, else ~/.cache/spanshade/yosys].
    #[arg(long, value_name = "DIR")]
    pub cache_dir: Option<PathBuf>,
    /// Give up on one Yosys run after this many seconds (an error naming the design point).
    #[arg(long, value_name = "SECS", default_value_t = 900,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub yosys_timeout: u64,
}

impl SynthArgs {
    pub fn timeout(&self) -> Duration {
        Duration::from_secs(self.yosys_timeout)
    }

    /// The cache folder: `--cache-dir`, else `$XDG_CACHE_HOME/spanshade/yosys`, else
    /// `$HOME/.cache/spanshade/yosys`.
    pub fn cache_dir(&self) -> anyhow::Result<PathBuf> {
        if let Some(d) = &self.cache_dir {
            return Ok(d.clone());
        }
        let nonempty = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty());
        if let Some(x) = nonempty("XDG_CACHE_HOME") {
            return Ok(PathBuf::from(x).join("spanshade").join("yosys"));
        }
        if let Some(h) = nonempty("HOME") {
            return Ok(PathBuf::from(h)
                .join(".cache")
                .join("spanshade")
                .join("yosys"));
        }
        Err(anyhow!(
            "no cache folder: neither XDG_CACHE_HOME nor HOME is set; pass --cache-dir DIR"
        ))
    }
}
