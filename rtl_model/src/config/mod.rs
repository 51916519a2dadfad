//! The design point: a format per register, the modes, the h and iteration methods, and the
//! maximum span length. Loads from and saves to TOML. The registers themselves are declared
//! once, in [`registers`].

mod dt;
mod formats;
mod from_toml;
mod h_method;
mod iter_method;
mod method;
mod method_widths;
mod reg;
pub mod registers;
mod widths;

pub use dt::{dt_frac_for_any_rounding, dt_frac_needed};
pub use formats::{auto_guard_w, Formats};
pub use h_method::{HMethod, HMethodError, CHEB2, CHEB3};
pub use iter_method::{IterMethod, UnknownIterMethod};
pub use method::{Method, UnknownMethod, DEFAULT_RSQRT};
pub use reg::UnknownRegister;
pub use registers::{RegId, Register, NREG, REGISTERS};
pub use widths::{intermediates, roms, Intermediate, Op, Rom, Sized, RTL_MAX_WIDTH};

use crate::fixed_point::{FormatError, OverflowMode, Rounding};
use crate::units::Rsqrt;
use serde::{Deserialize, Serialize};

/// The largest span length a design point may have (a 24-bit pixel counter).
pub const MAX_LEN_LIMIT: u32 = 1 << 24;

/// The default: 14 fraction bits everywhere (inputs s16f14), spans up to 256 pixels, cheb2 h,
/// forward differences, round to nearest, saturate.
pub const DEFAULT_FRAC: u32 = 14;
pub const DEFAULT_MAX_LEN: u32 = 256;

/// A complete design point of the datapath. Read from TOML through `config/from_toml.rs`
/// (`[formats]` may leave out the registers the design point does not compute).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, try_from = "from_toml::RawConfig")]
pub struct DatapathConfig {
    /// Longest span the unit accepts (the pixel counter counts 0 ..= max_len - 1).
    pub max_len: u32,
    pub h: HMethod,
    pub iter: IterMethod,
    /// The datapath (quadratic, nlerp, recurrence); left out of TOML when quadratic.
    #[serde(default, skip_serializing_if = "Method::is_quadratic")]
    pub method: Method,
    /// The rsqrt unit of nlerp (per pixel) and the recurrence (1/sinψ in setup), `S,I`; `None`
    /// is the method's default ([`Method::default_rsqrt`]). Written for those methods, left
    /// out of TOML for the quadratic (whose unit is `--h rsqrt:S,I`); see `config/method.rs`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rsqrt: Option<Rsqrt>,
    pub rounding: Rounding,
    pub overflow: OverflowMode,
    pub formats: Formats,
}

/// Why a design point cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    #[error("max_len {0} is out of range: a span unit takes spans of 1 to {MAX_LEN_LIMIT} pixels")]
    MaxLen(u64),
    #[error("{0} fraction bits is out of range: the --frac shorthand takes 1 to 60")]
    Frac(i64),
    #[error("register {reg}: {source}")]
    Format { reg: String, source: FormatError },
    #[error(transparent)]
    UnknownRegister(#[from] UnknownRegister),
    #[error(
        "the exact intermediate of {op} needs {bits} bits, more than the model's 128: \
         narrow those registers or bring their binary points closer"
    )]
    TooWide { op: &'static str, bits: u32 },
    #[error(
        "dt {fmt} cannot hold 1/(max_len - 1) = 1/{} to within half of itself (long spans \
         would not move): it needs at least {needs} fraction bits (e.g. --fmt dt=u{}f{needs})",
        max_len - 1, needs + 1
    )]
    Dt {
        fmt: String,
        max_len: u32,
        needs: u32,
    },
    #[error("h {0}: a polynomial needs 2 to 9 finite coefficients (degree 1 to 8)")]
    BadPoly(String),
    #[error("invalid design point TOML: {0}")]
    Toml(String),
    #[error(
        "rsqrt {0}: the rsqrt unit parameter is nlerp's and the recurrence's; the quadratic \
         takes its unit from h (h = \"rsqrt:S,I\", --h rsqrt:S,I)"
    )]
    RsqrtUnused(Rsqrt),
}

impl Default for DatapathConfig {
    fn default() -> Self {
        DatapathConfig::from_frac(DEFAULT_FRAC, None, None, DEFAULT_MAX_LEN)
            .expect("the default design point is valid")
    }
}

impl DatapathConfig {
    /// The `--frac F` design point (see [`Formats::from_frac`]) with default modes and methods.
    pub fn from_frac(
        frac: u32,
        guard_w: Option<u32>,
        guard_d: Option<u32>,
        max_len: u32,
    ) -> Result<Self, ConfigError> {
        let cfg = DatapathConfig {
            max_len,
            h: HMethod::Cheb2,
            iter: IterMethod::Fdiff,
            method: Method::Quadratic,
            rsqrt: None,
            rounding: Rounding::Nearest,
            overflow: OverflowMode::Sat,
            formats: Formats::from_frac(frac, guard_w, guard_d, max_len)?,
        };
        cfg.validate()?;
        Ok(cfg)
    }

    /// Everything that cannot be built is rejected here; a register merely too narrow for its
    /// values is allowed (its overflows are counted).
    pub fn validate(&self) -> Result<(), ConfigError> {
        if self.max_len == 0 || self.max_len > MAX_LEN_LIMIT {
            return Err(ConfigError::MaxLen(self.max_len.into()));
        }
        // The same rule as the text parser's (`poly:c0,c1,..`), for configs built in code.
        let poly = match &self.h {
            HMethod::Poly(c) => Some(c),
            // a fitted h built in code: its float coefficients are the degree's
            HMethod::Fitted(f) if f.coefficients.len() != f.spec.degree + 1 => {
                return Err(ConfigError::BadPoly(format!("{} {:?}", f, f.coefficients)));
            }
            HMethod::Fitted(f) => Some(&f.coefficients),
            _ => None,
        };
        if let Some(c) = poly {
            if !h_method::POLY_LEN.contains(&c.len()) || !c.iter().all(|v| v.is_finite()) {
                return Err(ConfigError::BadPoly(format!("{:?}", c)));
            }
        }
        if let (Method::Quadratic, Some(u)) = (self.method, self.rsqrt) {
            return Err(ConfigError::RsqrtUnused(u));
        }
        dt::check(self)?;
        widths::check(self)
    }

    /// Bits of the pixel counter: enough for 0 ..= max_len - 1.
    pub fn counter_bits(&self) -> u32 {
        (32 - (self.max_len.max(2) - 1).leading_zeros()).max(1)
    }

    /// Set one register's format from `REG=FMT` (as `--fmt W=s26f24`).
    pub fn apply_override(&mut self, spec: &str) -> Result<(), ConfigError> {
        let (reg, fmt) = spec.split_once('=').ok_or_else(|| ConfigError::Format {
            reg: spec.to_string(),
            source: FormatError::Syntax(format!("{spec} (expected REG=FMT, e.g. W=s26f24)")),
        })?;
        let reg: RegId = reg.parse()?;
        let fmt = fmt.parse().map_err(|e| ConfigError::Format {
            reg: reg.name().to_string(),
            source: e,
        })?;
        self.formats.set(reg, fmt);
        Ok(())
    }

    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        let mut cfg: DatapathConfig =
            toml::from_str(text).map_err(|e| ConfigError::Toml(e.to_string()))?;
        cfg.validate()?;
        cfg.rsqrt = cfg.method_rsqrt();
        Ok(cfg)
    }

    /// TOML, with the method's rsqrt unit written out (its default made explicit).
    pub fn to_toml_string(&self) -> String {
        let explicit = DatapathConfig {
            rsqrt: self.method_rsqrt(),
            ..self.clone()
        };
        toml::to_string(&explicit).expect("a design point serializes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_round_trips_and_rejects_unknown_registers() {
        let mut cfg = DatapathConfig {
            h: HMethod::Poly(vec![0.7, -0.3, 0.1]),
            ..DatapathConfig::default()
        };
        cfg.apply_override("W=s26f24").unwrap();
        let text = cfg.to_toml_string();
        assert_eq!(DatapathConfig::from_toml_str(&text).unwrap(), cfg);
        let bad = text.replace("[formats]", "[formats]\nZ = \"s8f4\"");
        assert!(DatapathConfig::from_toml_str(&bad)
            .unwrap_err()
            .to_string()
            .contains('Z'));
        assert!(DatapathConfig::from_toml_str("max_len = ").is_err());
    }

    #[test]
    fn overrides_name_what_is_wrong() {
        let mut cfg = DatapathConfig::default();
        assert!(cfg
            .apply_override("Z=s8f4")
            .unwrap_err()
            .to_string()
            .contains("`Z`"));
        assert!(cfg
            .apply_override("W=s99f4")
            .unwrap_err()
            .to_string()
            .contains("register W"));
        assert!(cfg.apply_override("W").is_err());
    }

    #[test]
    fn max_len_is_checked() {
        let cfg = DatapathConfig {
            max_len: 0,
            ..DatapathConfig::default()
        };
        assert_eq!(cfg.validate(), Err(ConfigError::MaxLen(0)));
        assert_eq!(DatapathConfig::default().counter_bits(), 8);
    }
}
