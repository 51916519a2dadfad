//! An RTL folder: the Verilog of a design point (one file per module of
//! `rtl_model::back::modules`), its testbench, its README and the design point itself, written
//! from `rtl_model::back`'s text.

use crate::golden::design_sha256;
use crate::output::file::{create_dir_all, write_file};
use anyhow::{anyhow, bail, Context};
use rtl_model::back::{self, Mutation};
use rtl_model::Datapath;
use std::path::{Path, PathBuf};

/// The files of an RTL folder besides the modules' (`rtl_model::back::Module::file`).
pub const TESTBENCH: &str = "tb_spanshade_dp.v";
pub const README: &str = "README.md";
pub const DESIGN: &str = "design.toml";

/// The texts of an RTL folder (the Verilog with one fault in it, if `mutation`): every
/// module's file (top last), then the testbench, the README and the design point.
pub fn texts(
    dp: &Datapath,
    mutation: Option<Mutation>,
) -> anyhow::Result<Vec<(&'static str, String)>> {
    let digest = design_sha256(dp.config());
    let modules = match mutation {
        None => back::modules(dp),
        Some(m) => back::modules_mutant(dp, m),
    }
    .map_err(|e| anyhow!("{e}"))?;
    let mut files: Vec<(&'static str, String)> =
        modules.into_iter().map(|m| (m.file, m.text)).collect();
    files.extend([
        (TESTBENCH, back::testbench(dp, &digest)),
        (README, back::readme(dp, &digest)),
        (
            DESIGN,
            format!(
                "# The design point of this RTL (load with --config {DESIGN}).\n{}",
                dp.config().to_toml_string()
            ),
        ),
    ]);
    Ok(files)
}

/// The Verilog sources of an RTL folder written by [`write_rtl`]: every module's file, top
/// last (no testbench), for simulators and synthesis.
pub fn sources(dir: &Path, dp: &Datapath) -> anyhow::Result<Vec<PathBuf>> {
    Ok(back::modules(dp)
        .map_err(|e| anyhow!("{e}"))?
        .iter()
        .map(|m| dir.join(m.file))
        .collect())
}

/// Write the RTL folder of `dp` into `dir` (created if needed). A folder that holds other
/// entries is refused unless `force` (then the RTL's files are replaced, nothing else touched).
/// `flag` names the option the folder came from, for errors.
pub fn write_rtl(
    dir: &Path,
    dp: &Datapath,
    force: bool,
    flag: &str,
) -> anyhow::Result<Vec<PathBuf>> {
    let files = texts(dp, None)?;
    if dir.exists() {
        if !dir.is_dir() {
            bail!("{flag} {}: exists and is not a folder", dir.display());
        }
        let mut entries = std::fs::read_dir(dir)
            .with_context(|| format!("{flag} {}: cannot read the folder", dir.display()))?;
        if entries.next().is_some() && !force {
            bail!(
                "{flag} {}: the folder is not empty (pass --force to replace the RTL files in it)",
                dir.display()
            );
        }
    }
    create_dir_all(dir, flag)?;
    let mut written = Vec::new();
    for (name, text) in files {
        let path = dir.join(name);
        write_file(&path, flag, text.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}
