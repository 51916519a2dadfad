//! The ROM contents a hardware implementation builds in, recorded in the manifest so that RTL
//! can be written from the set alone.

use rtl_model::config::RegId;
use rtl_model::Datapath;
use serde::{Deserialize, Serialize};

/// `[rom]` of `manifest.toml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rom {
    /// The format of the h coefficients.
    pub coef_format: String,
    /// The coefficients c0, c1, ... of h (ascending powers of r), raw hex words in
    /// `coef_format` (rounded to nearest-even when the design is built); empty for exact h.
    pub coef: Vec<String>,
    /// How many coefficients overflowed `coef_format` (each span then flags `coef`).
    pub coef_overflows: u32,
    /// The dt ROM's rule.
    pub dt_rule: String,
}

pub fn rom(dp: &Datapath) -> Rom {
    let cfg = dp.config();
    let f = dp.format(RegId::Coef);
    let (coef, coef_overflows) = dp.coefficients();
    Rom {
        coef_format: f.to_string(),
        coef: coef.iter().map(|&c| f.hex(c)).collect(),
        coef_overflows,
        dt_rule: format!(
            "dt(len) = 1/(len - 1) for len 2..={}, rounded {} from the exact rational into {} \
             ({} on overflow, flagging dt); dt(1) = 0",
            cfg.max_len,
            cfg.rounding,
            dp.format(RegId::Dt),
            cfg.overflow
        ),
    }
}
