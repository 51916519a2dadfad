//! The design-point flags every command shares, resolved once into a validated design point.

use anyhow::{anyhow, Context};
use rtl_model::config::{DatapathConfig, Formats, HMethod, IterMethod, Method, RegId, REGISTERS};
use rtl_model::fixed_point::{OverflowMode, Rounding};
use rtl_model::units::Rsqrt;
use std::path::PathBuf;

#[derive(clap::Args, Debug, Clone, Default)]
pub struct DesignArgs {
    /// Base design point from a TOML file (see `spanshade config`); other flags override it.
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,
    /// Every register gets F fraction bits, integer bits from its value range, and W, D, N get
    /// guard bits for the maximum length.
    #[arg(long, value_name = "F")]
    pub frac: Option<u32>,
    /// Extra fraction bits of W and N with --frac [default: ceil(log2(max_len - 1))].
    #[arg(long, value_name = "BITS", requires = "frac")]
    pub guard_w: Option<u32>,
    /// Extra fraction bits of D with --frac [default: twice the W guard].
    #[arg(long, value_name = "BITS", requires = "frac")]
    pub guard_d: Option<u32>,
    /// One register's format, REG=FMT (repeatable), e.g. --fmt W=s26f24.
    #[arg(long = "fmt", value_name = "REG=FMT")]
    pub fmt: Vec<String>,
    /// h method: exact, cheb2, cheb3, poly:c0,c1,... (ascending powers), or rsqrt:S,I (the
    /// modelled 1/sqrt unit: S seed-ROM address bits 2..=12, I Newton steps 0..=4).
    #[arg(long = "h", value_name = "METHOD")]
    pub h: Option<HMethod>,
    /// Iteration method of the quadratic: fdiff (N += W, W += D) or horner.
    #[arg(long, value_name = "METHOD")]
    pub iter: Option<IterMethod>,
    /// Datapath: quadratic (the paper's; --h and --iter choose its h and iteration), nlerp
    /// (lerp + per-pixel reciprocal square root) or recurrence (slerp by N(k+1) = 2c·N(k) −
    /// N(k−1), c and sin θ by CORDIC in setup).
    #[arg(long, value_name = "METHOD")]
    pub method: Option<Method>,
    /// The rsqrt unit of --method nlerp (per pixel) or recurrence (1/sinψ in setup): S seed-ROM
    /// address bits 2..=12, I Newton steps 0..=4 [default: 6,2].
    #[arg(long, value_name = "S,I")]
    pub rsqrt: Option<Rsqrt>,
    /// Rounding at every quantization: trunc, nearest, even.
    #[arg(long)]
    pub rounding: Option<Rounding>,
    /// Overflow handling: wrap or sat (always counted).
    #[arg(long)]
    pub overflow: Option<OverflowMode>,
    /// Longest span the unit accepts (sizes the pixel counter and the --frac guard bits).
    #[arg(long = "unit-max-len", value_name = "L")]
    pub unit_max_len: Option<u32>,
}

impl DesignArgs {
    /// The design point these flags describe, validated.
    pub fn resolve(&self) -> anyhow::Result<DatapathConfig> {
        check_fmt_repeats(&self.fmt)?;
        let mut cfg = match &self.config {
            Some(path) => load_config(path)?,
            None => DatapathConfig::default(),
        };
        if let Some(l) = self.unit_max_len {
            cfg.max_len = l;
            // a longer unit needs a finer step (an explicit --fmt dt= below still wins)
            cfg.formats
                .fit_minimums(l)
                .map_err(|e| anyhow!("--unit-max-len {l}: {e}"))?;
        }
        if let Some(f) = self.frac {
            cfg.formats = Formats::from_frac(f, self.guard_w, self.guard_d, cfg.max_len)
                .map_err(|e| anyhow!("--frac {f}: {e}"))?;
        }
        if let Some(h) = &self.h {
            cfg.h = h.clone();
        }
        if let Some(i) = self.iter {
            cfg.iter = i;
        }
        if let Some(m) = self.method {
            cfg.method = m;
        }
        self.check_method_flags(&cfg)?;
        // the method's unit: --rsqrt, else the config's (if it is of this method), else its default
        cfg.rsqrt = match self.rsqrt {
            Some(u) => Some(u),
            None => cfg.rsqrt.filter(|_| cfg.method != Method::Quadratic),
        };
        cfg.rsqrt = cfg.method_rsqrt();
        if let Some(r) = self.rounding {
            cfg.rounding = r;
        }
        if let Some(o) = self.overflow {
            cfg.overflow = o;
        }
        for spec in &self.fmt {
            cfg.apply_override(spec)
                .map_err(|e| anyhow!("--fmt {spec}: {e}"))?;
        }
        cfg.validate().map_err(|e| anyhow!("design point: {e}"))?;
        Ok(cfg)
    }
}

impl DesignArgs {
    /// A flag or `--fmt` register the design point's method does not use is an error, not a
    /// silent no-op.
    fn check_method_flags(&self, cfg: &DatapathConfig) -> anyhow::Result<()> {
        let m = cfg.method;
        if m != Method::Quadratic {
            if let Some(h) = &self.h {
                return Err(anyhow!(
                    "--h {h}: h is the quadratic's; --method {m} does not use it \
                     (drop --h, or use --method quadratic)"
                ));
            }
            if let Some(i) = self.iter {
                return Err(anyhow!(
                    "--iter {i}: the iteration method is the quadratic's; --method {m} has its \
                     own (drop --iter, or use --method quadratic)"
                ));
            }
        } else if let Some(u) = self.rsqrt {
            return Err(anyhow!(
                "--rsqrt {u}: the rsqrt unit of --method nlerp or recurrence; the quadratic's \
                 is its h (use --h rsqrt:{u}, or --method nlerp|recurrence)"
            ));
        }
        for spec in &self.fmt {
            let Some((reg, _)) = spec.split_once('=') else {
                continue; // apply_override names the syntax error
            };
            if let Ok(r) = reg.parse::<RegId>() {
                if !r.reg().uses.in_method(m) {
                    let ours: Vec<&str> = REGISTERS
                        .iter()
                        .filter(|x| x.uses.in_method(m))
                        .map(|x| x.name)
                        .collect();
                    return Err(anyhow!(
                        "--fmt {spec}: register {} is not in --method {m}'s datapath (its \
                         registers: {})",
                        r.name(),
                        ours.join(", ")
                    ));
                }
            }
        }
        Ok(())
    }
}

/// `--fmt` given twice for one register is an error: the second would silently replace the
/// first.
pub fn check_fmt_repeats(specs: &[String]) -> anyhow::Result<()> {
    let mut seen: Vec<(RegId, &str)> = Vec::new();
    for spec in specs {
        // a malformed spec or an unknown register is named where the spec is applied
        let Some(r) = spec
            .split_once('=')
            .and_then(|(reg, _)| reg.parse::<RegId>().ok())
        else {
            continue;
        };
        if let Some((_, first)) = seen.iter().find(|(x, _)| *x == r) {
            return Err(anyhow!(
                "--fmt {spec}: register {} is already given by --fmt {first}",
                r.name()
            ));
        }
        seen.push((r, spec));
    }
    Ok(())
}

pub fn load_config(path: &std::path::Path) -> anyhow::Result<DatapathConfig> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("--config {}: cannot read", path.display()))?;
    DatapathConfig::from_toml_str(&text).map_err(|e| anyhow!("--config {}: {e}", path.display()))
}

/// `X,Y,Z` as three finite numbers, or an error naming `flag`.
pub fn parse_vec3(flag: &str, text: &str) -> anyhow::Result<[f64; 3]> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(anyhow!(
            "{flag} `{text}`: expected three comma-separated numbers X,Y,Z"
        ));
    }
    let mut v = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        let x: f64 = p
            .trim()
            .parse()
            .map_err(|_| anyhow!("{flag} `{text}`: `{p}` is not a number"))?;
        if !x.is_finite() {
            return Err(anyhow!("{flag} `{text}`: `{p}` is not a finite number"));
        }
        v[k] = x;
    }
    Ok(v)
}
