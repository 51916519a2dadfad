//! Flags shared by the commands that search design points (`sweep`, `optimize`): the error
//! target and the worker pool. Each is defined here once — range, default and help — and
//! flattened into both commands.

use crate::sweep::row::Target;
use anyhow::anyhow;

/// The target both commands fall back to: one 8-bit display level.
pub const DEFAULT_TARGET_LSB8: f64 = 1.0;

#[derive(clap::Args, Debug, Clone, Default)]
pub struct TargetArgs {
    /// Target: max error in 8-bit display levels (255·max err_vec). sweep marks and names the
    /// cheapest design point meeting it; optimize sizes every register for it [optimize and the
    /// embedded default sweep: 1].
    #[arg(
        long,
        value_name = "X",
        allow_negative_numbers = true,
        conflicts_with = "target_ang_deg"
    )]
    pub target_lsb8: Option<f64>,
    /// Target: max angle to slerp in degrees.
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub target_ang_deg: Option<f64>,
}

impl TargetArgs {
    /// The validated target, if one was given.
    pub fn target(&self) -> anyhow::Result<Option<Target>> {
        Ok(match (self.target_lsb8, self.target_ang_deg) {
            (Some(x), _) => Some(Target::Lsb8(positive("--target-lsb8", x)?)),
            (_, Some(x)) => Some(Target::AngDeg(positive("--target-ang-deg", x)?)),
            _ => None,
        })
    }
}

fn positive(flag: &str, x: f64) -> anyhow::Result<f64> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(anyhow!("{flag} {x}: must be a positive number"))
    }
}

#[derive(clap::Args, Debug, Clone, Default)]
pub struct PoolArgs {
    /// Worker threads [default: all cores]. Results are identical at any count.
    #[arg(short = 'j', long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    pub jobs: Option<u16>,
}

impl PoolArgs {
    /// The rayon pool the command runs in.
    pub fn pool(&self) -> anyhow::Result<rayon::ThreadPool> {
        let mut b = rayon::ThreadPoolBuilder::new();
        if let Some(j) = self.jobs {
            b = b.num_threads(usize::from(j));
        }
        Ok(b.build()?)
    }
}
