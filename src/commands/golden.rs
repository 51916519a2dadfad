//! `spanshade golden`: write, check or update a set of golden vectors.

use crate::design::DesignArgs;
use crate::error::CheckFailed;
use crate::golden::{check, write_set_as, GoldenParams};
use crate::output::stdout::note;
use anyhow::{anyhow, bail};
use rtl_model::Datapath;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("mode").required(true).args(["out", "check", "update"])))]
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
    /// Seed of the random spans.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Spans in the set (the edge cases, then random ones).
    #[arg(long, default_value_t = 200)]
    pub spans: usize,
    /// Largest angle of the random spans, degrees.
    #[arg(long, default_value_t = 90.0)]
    pub max_angle: f64,
    /// Longest random span (one edge case uses the unit's maximum length).
    #[arg(long, default_value_t = 64)]
    pub max_len: u32,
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
        if !(a.max_angle >= 0.0 && a.max_angle <= 180.0) {
            bail!("--max-angle {}: must be 0 to 180 degrees", a.max_angle);
        }
        if a.max_len == 0 || a.spans == 0 {
            bail!("--max-len and --spans must be at least 1");
        }
        let cfg = a.design.resolve()?;
        let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point: {e}"))?;
        let args: Vec<String> = std::env::args().skip(1).collect();
        let p = GoldenParams {
            seed: a.seed,
            spans: a.spans,
            max_angle: a.max_angle,
            max_len: a.max_len,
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
