//! Whether `dt` can hold the step `1/(len - 1)` of the unit's longest span.
//!
//! `dt` is `1/(len - 1)` rounded into its format. If the format has too few fraction bits,
//! the step of a long span rounds to 0 (or far from its value): every pixel then equals Nl, with
//! no overflow to show for it. A design point is valid only if `dt` holds `1/(max_len - 1)`
//! to within half of itself; shorter spans have larger steps and are then fine too.

use super::{ConfigError, DatapathConfig, RegId};
use crate::fixed_point::{reciprocal_raw, Format, OverflowMode, Rounding};

/// Whether `1/d` rounded into `fmt` is within half of `1/d` (and does not overflow).
fn holds(d: u64, fmt: Format, rounding: Rounding) -> bool {
    let f = fmt.frac();
    if !(0..=127).contains(&f) {
        // f < 0: steps of 2 or more cannot hold any 1/d within half of it
        return false;
    }
    let (q, o) = reciprocal_raw(d, fmt, rounding, OverflowMode::Sat);
    if o || q < 0 {
        return false;
    }
    // |q·2^-f - 1/d| <= 1/(2d)  <=>  2·|q·d - 2^f| <= 2^f
    let num = 1u128 << f;
    let qd = (q as u128) * d as u128;
    let diff = qd.abs_diff(num);
    diff <= num / 2
}

/// The fewest fraction bits a `dt` needs for a unit of `max_len` pixels under `rounding`.
pub fn dt_frac_needed(max_len: u32, rounding: Rounding) -> u32 {
    let d = max_len.max(2) as u64 - 1;
    (0..=62)
        .find(|&f| holds(d, Format::unsigned(f + 2, f as i32), rounding))
        .unwrap_or(63)
}

/// Fraction bits that hold `1/(max_len - 1)` within half of itself under every rounding mode
/// (`2^f >= 2(max_len - 1)`): what the `--frac` shorthand gives `dt` at least.
pub fn dt_frac_for_any_rounding(max_len: u32) -> u32 {
    let d = max_len.max(2) as u64 - 1;
    64 - (2 * d - 1).leading_zeros()
}

pub fn check(cfg: &DatapathConfig) -> Result<(), ConfigError> {
    if cfg.max_len < 2 {
        return Ok(()); // no span has a step
    }
    let fmt = cfg.formats[RegId::Dt];
    if holds(cfg.max_len as u64 - 1, fmt, cfg.rounding) {
        Ok(())
    } else {
        Err(ConfigError::Dt {
            fmt: fmt.to_string(),
            max_len: cfg.max_len,
            needs: dt_frac_needed(cfg.max_len, cfg.rounding),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_needed_bits_are_the_least_that_hold_the_step() {
        for rounding in Rounding::ALL {
            for max_len in [2u32, 3, 17, 255, 256, 257, 4096, 65536, 1 << 24] {
                let f = dt_frac_needed(max_len, rounding);
                let d = max_len as u64 - 1;
                assert!(holds(d, Format::unsigned(f + 2, f as i32), rounding));
                if f > 0 {
                    let g = f - 1;
                    assert!(!holds(d, Format::unsigned(g + 2, g as i32), rounding));
                }
                assert!(
                    f <= dt_frac_for_any_rounding(max_len),
                    "{max_len} {rounding}"
                );
            }
        }
    }

    #[test]
    fn a_long_unit_with_a_short_dt_is_invalid_naming_the_bits() {
        let cfg = DatapathConfig {
            max_len: 1 << 20,
            ..DatapathConfig::default()
        };
        let e = cfg.validate().unwrap_err();
        assert!(matches!(e, ConfigError::Dt { needs: 20, .. }), "{e}");
        assert!(e.to_string().contains("20 fraction bits"), "{e}");
    }
}
