//! The workload flags (`--workload`, `--seed`, `--spans`, `--max-angle`, `--max-len`).

use super::mesh::{MeshWorkload, ViewArgs};
use super::{GridWorkload, RandomWorkload, Workload, WorkloadKind};
use anyhow::bail;
use rtl_model::config::MAX_LEN_LIMIT;

pub const DEFAULT_SPANS: usize = 2000;
pub const DEFAULT_MAX_ANGLE: f64 = 30.0;
pub const DEFAULT_MAX_LEN: u32 = 256;

#[derive(clap::Args, Debug, Clone)]
pub struct WorkloadArgs {
    /// Spans to run: random (angle uniform in [0, max-angle], random orientation, length uniform
    /// in [2, max-len]), grid (an angle x length lattice), or mesh:SPEC (every front-facing span
    /// of a rasterized mesh, rows split at max-len; SPEC: scene, sphere[:RINGS],
    /// torus[:RINGS] or FILE.obj; seen as --width, --height, --view say).
    #[arg(long, default_value = "random", value_name = "random|grid|mesh:SPEC")]
    pub workload: WorkloadKind,
    /// Seed of the workload (same seed, same spans).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Number of spans (grid: about this many).
    #[arg(long, default_value_t = DEFAULT_SPANS)]
    pub spans: usize,
    /// Largest angle between a span's end normals, degrees, in (0, 180). The default, 30, is a
    /// coarse mesh; the paper's claims go to 90, where the interpolation itself errs ~0.03.
    #[arg(long, default_value_t = DEFAULT_MAX_ANGLE, allow_negative_numbers = true)]
    pub max_angle: f64,
    /// Longest span in pixels (>= 2); the unit's pixel counter and guard bits are sized for it.
    #[arg(long, default_value_t = DEFAULT_MAX_LEN)]
    pub max_len: u32,
    #[command(flatten)]
    pub view: ViewArgs,
}

impl WorkloadArgs {
    pub fn validate(&self) -> anyhow::Result<()> {
        if !(self.max_angle > 0.0 && self.max_angle < 180.0) {
            bail!(
                "--max-angle {}: must be above 0 and below 180 degrees",
                self.max_angle
            );
        }
        if self.max_len < 2 || self.max_len > MAX_LEN_LIMIT {
            bail!("--max-len {}: must be 2 to {MAX_LEN_LIMIT}", self.max_len);
        }
        if self.spans == 0 || self.spans > 10_000_000 {
            bail!("--spans {}: must be 1 to 10000000", self.spans);
        }
        Ok(())
    }

    pub fn build(&self) -> anyhow::Result<Box<dyn Workload>> {
        self.validate()?;
        Ok(match &self.workload {
            WorkloadKind::Random => Box::new(RandomWorkload {
                seed: self.seed,
                spans: self.spans,
                max_angle_deg: self.max_angle,
                max_len: self.max_len,
            }),
            WorkloadKind::Grid => Box::new(GridWorkload {
                seed: self.seed,
                spans: self.spans,
                max_angle_deg: self.max_angle,
                max_len: self.max_len,
            }),
            WorkloadKind::Mesh(spec) => {
                Box::new(MeshWorkload::new(spec, &self.view, self.max_len)?)
            }
        })
    }
}
