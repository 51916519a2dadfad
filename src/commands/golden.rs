//! `spanshade golden`: write, check or update a set of golden vectors.

use crate::design::DesignArgs;
use crate::error::CheckFailed;
use crate::golden::{check, write_set_as, GoldenParams};
use crate::output::stdout::note;
use crate::workload::args::WorkloadArgs;
use crate::workload::WorkloadKind;
use anyhow::{anyhow, bail};
use rtl_model::Datapath;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("mode").required(true).args(["out", "check", "update"])))]
// The shared workload flags, with a golden set's defaults.
#[command(mut_arg("workload", |a| a.hide(true)))]
#[command(mut_arg("width", |a| a.hide(true)))]
#[command(mut_arg("height", |a| a.hide(true)))]
#[command(mut_arg("view", |a| a.hide(true)))]
#[command(mut_arg("spans", |a| a.default_value("200")))]
#[command(mut_arg("max_angle", |a| a.default_value("90")))]
#[command(mut_arg("max_len", |a| a.default_value("64")))]
pub struct GoldenArgs {
    /// Write a new set into DIR (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Re-run the model on DIR's inputs and compare every word; exit 1 on a difference.
    #[arg(long, value_name = "DIR")]
    pub check: Option<PathBuf>,
    /// Rewrite DIR from its own manifest (design point and workload) with the current model:
    /// only for an intended change of the model, stated in the commit message.
    #[arg(long, value_name = "DIR")]
    pub update: Option<PathBuf>,
    #[command(flatten)]
    pub design: DesignArgs,
    /// The random spans after the edge cases (--workload does not apply: a set's spans are
    /// its own, see tests/golden/README.md).
    #[command(flatten)]
    pub workload: WorkloadArgs,
}

pub fn run(a: GoldenArgs) -> anyhow::Result<()> {
    if let Some(dir) = &a.check {
        let r = check(dir)?;
        if r.passed() {
            return super::print_bytes(
                format!("{}: all {} words match\n", dir.display(), r.words).as_bytes(),
            );
        }
        let mut msg = format!(
            "{}: {} of {} words differ",
            dir.display(),
            r.mismatches,
            r.words
        );
        if !r.first.is_empty() {
            msg += "; first differences:";
            for m in &r.first {
                msg += &format!("\n  {m}");
            }
        }
        for f in &r.manifest_mismatches {
            msg += &format!("\n  manifest: {f}");
        }
        if !r.sha_mismatches.is_empty() {
            msg += &format!(
                "\n  SHA-256 differs from the manifest for: {}",
                r.sha_mismatches.join(", ")
            );
        }
        return Err(CheckFailed(msg).into());
    }
    let (dir, dp, params, flag) = if let Some(dir) = &a.update {
        let m = crate::golden::read_manifest(dir)?;
        let dp = Datapath::new(m.design.clone()).map_err(|e| anyhow!("design point: {e}"))?;
        let p = GoldenParams {
            seed: m.seed,
            spans: m.spans,
            max_angle: m.max_angle,
            max_len: m.max_len,
            command: m.command,
        };
        (dir.clone(), dp, p, "--update")
    } else {
        let dir = a.out.clone().expect("clap requires one mode");
        if a.workload.workload != WorkloadKind::Random {
            bail!("--workload: a golden set has its own spans (the edge cases, then random ones)");
        }
        let cfg = a.design.resolve()?;
        a.workload.validate_for_unit(cfg.max_len)?;
        let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point: {e}"))?;
        let args: Vec<String> = std::env::args().skip(1).collect();
        let p = GoldenParams {
            seed: a.workload.seed,
            spans: a.workload.spans,
            max_angle: a.workload.max_angle,
            max_len: a.workload.max_len,
            command: format!("spanshade {}", args.join(" ")),
        };
        (dir, dp, p, "--out")
    };
    let m = write_set_as(&dir, flag, &dp, &params)?;
    note(&format!(
        "{}: {} spans, {} pixels, {} files",
        dir.display(),
        m.spans,
        m.pixels,
        m.files.len()
    ));
    Ok(())
}
