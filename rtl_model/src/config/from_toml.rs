//! Reading a design point: `[formats]` may leave out the registers the design point does not
//! compute, so a register added to the table for one method does not make every other design
//! TOML (and golden manifest) invalid.
//!
//! The rule: a register whose `uses` says this design point computes it
//! ([`super::registers::Uses::computed`]: its value or its overflow reaches an output) must have
//! its format; any other may be left out and gets the format `--frac 14` gives it at the
//! design's `max_len` (the default design point's, [`super::DEFAULT_FRAC`]). Unknown and
//! repeated names are refused as before. What spanshade writes is unchanged: every register's
//! format, filled ones included, so a written TOML reads back to the same design point.

use super::formats::{Formats, PartialFormats};
use super::registers::REGISTERS;
use super::{
    DatapathConfig, HMethod, IterMethod, Method, DEFAULT_FRAC, DEFAULT_MAX_LEN, MAX_LEN_LIMIT,
};
use crate::fixed_point::{OverflowMode, Rounding};
use crate::units::Rsqrt;
use serde::Deserialize;

/// The TOML's fields as written, before the left-out formats are filled.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawConfig {
    max_len: u32,
    h: HMethod,
    iter: IterMethod,
    #[serde(default)]
    method: Method,
    #[serde(default)]
    rsqrt: Option<Rsqrt>,
    rounding: Rounding,
    overflow: OverflowMode,
    formats: PartialFormats,
}

impl TryFrom<RawConfig> for DatapathConfig {
    type Error = String;
    fn try_from(raw: RawConfig) -> Result<DatapathConfig, String> {
        // an out-of-range max_len is refused by `validate`; the fill only needs some length
        let fill_len = if (1..=MAX_LEN_LIMIT).contains(&raw.max_len) {
            raw.max_len
        } else {
            DEFAULT_MAX_LEN
        };
        let fill = Formats::from_frac(DEFAULT_FRAC, None, None, fill_len)
            .map_err(|e| format!("[formats]: filling the left-out formats: {e}"))?;
        let mut cfg = DatapathConfig {
            max_len: raw.max_len,
            h: raw.h,
            iter: raw.iter,
            method: raw.method,
            rsqrt: raw.rsqrt,
            rounding: raw.rounding,
            overflow: raw.overflow,
            formats: fill,
        };
        for (reg, given) in REGISTERS.iter().zip(raw.formats.0) {
            match given {
                Some(f) => cfg.formats.set(reg.id, f),
                None if reg.uses.computed(&cfg) => {
                    return Err(format!(
                        "[formats]: missing the format of register {}, which this design point \
                         (method {}, h {}, iter {}) computes (only the formats of registers it \
                         does not compute may be left out)",
                        reg.name, cfg.method, cfg.h, cfg.iter
                    ))
                }
                None => {}
            }
        }
        Ok(cfg)
    }
}

#[cfg(test)]
mod tests {
    use super::super::{DatapathConfig, Method, RegId, REGISTERS};
    use crate::config::HMethod;

    /// `cfg`'s TOML without the format lines of the registers `drop` picks.
    fn without(cfg: &DatapathConfig, drop: impl Fn(&super::super::Register) -> bool) -> String {
        let mut text = cfg.to_toml_string();
        for r in REGISTERS.iter().filter(|r| drop(r)) {
            let line = format!("\n{} = \"{}\"", r.name, cfg.formats[r.id]);
            assert!(text.contains(&line), "{line}");
            text = text.replacen(&line, "", 1);
        }
        text
    }

    #[test]
    fn a_design_toml_may_leave_out_the_registers_it_does_not_compute() {
        for method in [Method::Quadratic, Method::Nlerp, Method::Recurrence] {
            for h in [HMethod::Exact, HMethod::Cheb2] {
                let mut cfg = DatapathConfig::from_frac(10, None, None, 64).unwrap();
                cfg.method = method;
                if method == Method::Quadratic {
                    cfg.h = h.clone();
                }
                let text = without(&cfg, |r| !r.uses.computed(&cfg));
                let back = DatapathConfig::from_toml_str(&text).unwrap();
                // the fill: `--frac 14` at the design's max_len
                let fill = DatapathConfig::from_frac(14, None, None, 64)
                    .unwrap()
                    .formats;
                for r in &REGISTERS {
                    let want = if r.uses.computed(&cfg) {
                        cfg.formats[r.id]
                    } else {
                        fill[r.id]
                    };
                    assert_eq!(back.formats[r.id], want, "{method} {h}: {}", r.name);
                }
                assert_eq!(
                    (back.method, &back.h, back.max_len),
                    (cfg.method, &cfg.h, 64)
                );
                // what is written is every format: it reads back to the same design point
                assert_eq!(
                    DatapathConfig::from_toml_str(&back.to_toml_string()).unwrap(),
                    back
                );
            }
        }
    }

    #[test]
    fn a_missing_format_of_a_computed_register_is_an_error_naming_it() {
        let cfg = DatapathConfig::default();
        for id in [RegId::W, RegId::In, RegId::Dt] {
            let text = without(&cfg, |r| r.id == id);
            let e = DatapathConfig::from_toml_str(&text)
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("missing the format of register {}", id.name())),
                "{e}"
            );
        }
        // and unknown or repeated names stay errors
        let text = cfg.to_toml_string();
        let bad = text.replace("[formats]", "[formats]\nZ = \"s8f4\"");
        assert!(DatapathConfig::from_toml_str(&bad).is_err());
        let twice = text.replace("[formats]", "[formats]\nW = \"s25f22\"");
        assert!(DatapathConfig::from_toml_str(&twice).is_err());
    }
}
