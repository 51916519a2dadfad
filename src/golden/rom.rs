//! The ROM contents a hardware implementation builds in, recorded in the manifest so that RTL
//! can be written from the set alone.

use rtl_model::config::RegId;
use rtl_model::units::RsqrtUnit;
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
    /// The setup stage's rsqrt unit's seed ROM (`rsqrt:S,I` h, the recurrence's 1/sinψ);
    /// absent where the design point has no such unit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rsqrt_seed: Option<SeedRom>,
    /// nlerp's per-pixel rsqrt unit's seed ROM.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ny_seed: Option<SeedRom>,
}

/// A seed ROM of the rsqrt unit (`rtl_model::units::rsqrt`): entry `first_index + k` is
/// `words[k]`, 2/(sqrt(a) + sqrt(b)) on its interval of m rounded into `format`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeedRom {
    /// The unit's S,I.
    pub unit: String,
    /// The register its words are in (`rs_y0` or `ny_y0`) and its format.
    pub register: String,
    pub format: String,
    /// The first address (2^(S-2): m >= 1), then one word per address up to 2^S - 1.
    pub first_index: u32,
    pub words: Vec<String>,
    /// How many entries overflowed `format` (reading one flags the register).
    pub overflows: u32,
}

fn seed_rom(dp: &Datapath, unit: Option<&RsqrtUnit>, reg: RegId) -> Option<SeedRom> {
    let unit = unit?;
    let f = dp.format(reg);
    Some(SeedRom {
        unit: unit.spec().to_string(),
        register: reg.name().to_string(),
        format: f.to_string(),
        first_index: unit.spec().first_index(),
        words: unit.rom().iter().map(|&(w, _)| f.hex(w)).collect(),
        overflows: unit.rom().iter().filter(|e| e.1).count() as u32,
    })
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
        rsqrt_seed: seed_rom(dp, dp.rsqrt_unit(), RegId::RsY0),
        ny_seed: seed_rom(dp, dp.pixel_rsqrt_unit(), RegId::NyY0),
    }
}
