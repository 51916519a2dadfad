//! The workload flags (`--workload`, `--seed`, `--spans`, `--max-angle`, `--max-len`), defined
//! once: each flag's range is one parser here, its help one doc comment, its default one
//! constant. A flag given that the chosen workload does not use is refused by
//! [`crate::given`]. `sweep`, `trace` and `golden` flatten [`WorkloadArgs`]; a command that needs a
//! different default (a trace is short) overrides only the default, with
//! `#[command(mut_arg("spans", |a| a.default_value("8")))]`, never the range.

use super::mesh::{MeshWorkload, ViewArgs};
use super::{GridWorkload, RandomWorkload, Workload, WorkloadKind};
use anyhow::bail;
use rtl_model::config::MAX_LEN_LIMIT;

pub const DEFAULT_SEED: u64 = 1;
/// The largest seed: a golden manifest records it as a TOML integer, which is a signed 64-bit
/// number (a strict TOML reader refuses anything above `i64::MAX`).
pub const MAX_SEED: u64 = i64::MAX as u64;
pub const DEFAULT_SPANS: usize = 2000;
pub const DEFAULT_MAX_ANGLE: f64 = 30.0;
pub const DEFAULT_MAX_LEN: u32 = 256;
/// The most spans a workload may have (a bound before anything is allocated for them).
pub const MAX_SPANS: usize = 10_000_000;

#[derive(clap::Args, Debug, Clone)]
pub struct WorkloadArgs {
    /// Spans to run: random (angle uniform in [0, max-angle], random orientation, length uniform
    /// in [2, max-len]), grid (an angle x length lattice), or mesh:SPEC (every front-facing span
    /// of a rasterized mesh, rows split at max-len; SPEC: scene, sphere[:RINGS],
    /// torus[:RINGS] or FILE.obj; seen as --width, --height, --view say).
    #[arg(long, default_value = "random", value_name = "random|grid|mesh:SPEC")]
    pub workload: WorkloadKind,
    /// Seed of a random or grid workload, 0 to 9223372036854775807 = 2^63 - 1 (same seed, same
    /// spans).
    #[arg(long, default_value_t = DEFAULT_SEED, value_parser = parse_seed)]
    pub seed: u64,
    /// Number of spans of a random or grid workload, 1 to 10000000 (grid: about this many).
    #[arg(long, default_value_t = DEFAULT_SPANS, value_parser = parse_spans)]
    pub spans: usize,
    /// Largest angle between a span's end normals (random, grid), degrees, above 0 and below
    /// 180. 30 is a coarse mesh; the paper's claims go to 90, where the interpolation itself
    /// errs ~0.03.
    #[arg(long, default_value_t = DEFAULT_MAX_ANGLE, allow_negative_numbers = true, value_parser = parse_max_angle)]
    pub max_angle: f64,
    /// Longest span in pixels, 2 to the unit's max length (--unit-max-len; sweep sizes its unit
    /// for it: the pixel counter and guard bits).
    #[arg(long, default_value_t = DEFAULT_MAX_LEN, value_parser = parse_max_len)]
    pub max_len: u32,
    #[command(flatten)]
    pub view: ViewArgs,
}

impl Default for WorkloadArgs {
    fn default() -> Self {
        WorkloadArgs {
            workload: WorkloadKind::Random,
            seed: DEFAULT_SEED,
            spans: DEFAULT_SPANS,
            max_angle: DEFAULT_MAX_ANGLE,
            max_len: DEFAULT_MAX_LEN,
            view: ViewArgs::default(),
        }
    }
}

/// `--seed`: 0 to [`MAX_SEED`].
pub fn parse_seed(s: &str) -> Result<u64, String> {
    let n: u64 = s.parse().map_err(|e| format!("`{s}`: {e}"))?;
    check_seed(n)
}

fn check_seed(n: u64) -> Result<u64, String> {
    if n <= MAX_SEED {
        Ok(n)
    } else {
        Err(format!(
            "{n}: must be 0 to {MAX_SEED} (2^63 - 1: it is written as a TOML integer)"
        ))
    }
}

/// `--spans`: 1 to [`MAX_SPANS`].
pub fn parse_spans(s: &str) -> Result<usize, String> {
    let n: usize = s.parse().map_err(|e| format!("`{s}`: {e}"))?;
    check_spans(n)
}

fn check_spans(n: usize) -> Result<usize, String> {
    if (1..=MAX_SPANS).contains(&n) {
        Ok(n)
    } else {
        Err(format!("{n}: must be 1 to {MAX_SPANS}"))
    }
}

/// `--max-angle`: degrees, above 0 and below 180 (a span of 180° has no plane to turn in).
pub fn parse_max_angle(s: &str) -> Result<f64, String> {
    let x: f64 = s.parse().map_err(|e| format!("`{s}`: {e}"))?;
    check_max_angle(x)
}

fn check_max_angle(x: f64) -> Result<f64, String> {
    if x > 0.0 && x < 180.0 {
        Ok(x)
    } else {
        Err(format!("{x}: must be above 0 and below 180 degrees"))
    }
}

/// `--max-len`: 2 to the largest unit ([`MAX_LEN_LIMIT`]); the unit's own max length is
/// checked by [`WorkloadArgs::validate_for_unit`].
pub fn parse_max_len(s: &str) -> Result<u32, String> {
    let n: u32 = s.parse().map_err(|e| format!("`{s}`: {e}"))?;
    check_max_len(n)
}

fn check_max_len(n: u32) -> Result<u32, String> {
    if (2..=MAX_LEN_LIMIT).contains(&n) {
        Ok(n)
    } else {
        Err(format!("{n}: must be 2 to {MAX_LEN_LIMIT}"))
    }
}

/// `--len` of one span: 1 to the largest unit ([`MAX_LEN_LIMIT`]); the unit's own max length
/// is checked where the span meets the unit.
pub fn parse_len(s: &str) -> Result<u32, String> {
    let n: u32 = s.parse().map_err(|e| format!("`{s}`: {e}"))?;
    if (1..=MAX_LEN_LIMIT).contains(&n) {
        Ok(n)
    } else {
        Err(format!("{n}: must be 1 to {MAX_LEN_LIMIT}"))
    }
}

impl WorkloadArgs {
    /// The ranges of the parsers, for values that did not come through them (a manifest,
    /// code).
    pub fn validate(&self) -> anyhow::Result<()> {
        check_seed(self.seed).map_err(|e| anyhow::anyhow!("--seed {e}"))?;
        check_max_angle(self.max_angle).map_err(|e| anyhow::anyhow!("--max-angle {e}"))?;
        check_max_len(self.max_len).map_err(|e| anyhow::anyhow!("--max-len {e}"))?;
        check_spans(self.spans).map_err(|e| anyhow::anyhow!("--spans {e}"))?;
        Ok(())
    }

    /// [`validate`](Self::validate), and the spans fit a unit of `unit_max_len` pixels.
    pub fn validate_for_unit(&self, unit_max_len: u32) -> anyhow::Result<()> {
        self.validate()?;
        if self.max_len > unit_max_len {
            bail!(
                "--max-len {}: longer than the unit's max length {unit_max_len} (--unit-max-len)",
                self.max_len
            );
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
