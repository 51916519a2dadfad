//! The search space: the fraction bits of the free registers. Everything else about a design
//! point (methods, modes, max_len, the fixed registers' formats) comes from the base design.
//!
//! **Integer bits come from ranges, not from the workload.** For fraction bits `F` a free
//! register gets the narrowest format of `F` fraction bits that holds every value the register
//! can take for any legal input of the unit — unit vectors in `in`, spans of 1 ..= max_len
//! pixels at angles up to the workload's ψmax (so r ∈ [cos ψmax, 1], the h method's range) —
//! as the analytic bound's range analysis ([`crate::sweep::bound::value_ranges`]) gives it,
//! and is unsigned where that range is never negative. The ranges include each register's
//! worst-case error, which depends on the fraction bits, so they are recomputed for every
//! point. The optimizer never moves integer bits on its own.
//!
//! **Registers the range analysis does not follow** — the rsqrt unit's (`rs_*`) and every
//! register of `nlerp` and `recurrence` but `in`, `r` and `dt` (the analysis follows the
//! quadratic's operations; its N range, say, is the quadratic's) — keep the integer bits (and
//! signedness) the register table's `--frac` rule gives them in the start design: the rule's
//! author sized them to hold the register's range. Only their fraction bits move; an overflow
//! on either workload voids a point as everywhere, so a too-narrow integer part cannot pass
//! unseen.

use super::cost::Coster;
use crate::sweep::bound::{value_ranges, FloatEnvelope, Range, Ranges};
use rtl_model::config::{DatapathConfig, RegId, NREG, REGISTERS};
use rtl_model::fixed_point::Format;
use std::sync::Arc;

/// Fraction bits per register, indexed by [`RegId::index`] (only the free ones are read).
pub type Fracs = [i32; NREG];

/// Fewest fraction bits a free register may have.
pub const MIN_FRAC: i32 = 0;

/// The space the search walks.
#[derive(Clone, Debug)]
pub struct Space {
    /// Methods, modes, max_len, and the formats of the registers that are not free.
    pub base: DatapathConfig,
    /// The registers whose fraction bits the search moves, in [`RegId::ALL`] order.
    pub free: Vec<RegId>,
    pub env: FloatEnvelope,
    pub max_angle_deg: f64,
    pub coster: Arc<Coster>,
}

/// Every register's fraction bits in `cfg`.
pub fn fracs_of(cfg: &DatapathConfig) -> Fracs {
    let mut f = [0; NREG];
    for r in RegId::ALL {
        f[r.index()] = cfg.formats.get(r).frac();
    }
    f
}

/// The narrowest format with `frac` fraction bits that holds `range`.
pub fn narrowest(range: Range, frac: i32) -> Option<Format> {
    let signed = !range.nonneg;
    (1..=64).find_map(|w| Format::new(signed, w, frac).ok().filter(|f| range.fits(*f)))
}

impl Space {
    /// The design point with these fraction bits in the free registers and their integer bits
    /// from the ranges; `None` if it cannot be built (a range unbounded, a width past 64 bits,
    /// an intermediate past the model's 128 bits, or another validation failure).
    pub fn design(&self, fracs: &Fracs) -> Option<DatapathConfig> {
        let mut cfg = self.base.clone();
        // A provisional format per free register: the range analysis reads fraction bits only.
        for &r in &self.free {
            let fr = fracs[r.index()];
            if fr < MIN_FRAC {
                return None;
            }
            cfg.formats
                .set(r, Format::new(true, (fr + 8).clamp(1, 64) as u32, fr).ok()?);
        }
        let ranges = value_ranges(&cfg, &self.env, self.max_angle_deg, cfg.max_len);
        for &r in &self.free {
            let fr = fracs[r.index()];
            let f = match analysed_range(&cfg, &ranges, r) {
                Some(range) => narrowest(range, fr)?,
                None => with_table_int_bits(self.base.formats.get(r), fr)?,
            };
            cfg.formats.set(r, f);
        }
        cfg.validate().ok()?;
        Some(cfg)
    }

    pub fn cost_of(&self, cfg: &DatapathConfig) -> anyhow::Result<u64> {
        self.coster.cost(cfg)
    }
}

/// The range of `r` from the analysis where it follows what the design point computes in
/// `r` (see the module docs); `None` where the table's integer bits are kept instead.
pub fn analysed_range(cfg: &DatapathConfig, ranges: &Ranges, r: RegId) -> Option<Range> {
    let shared = matches!(r, RegId::In | RegId::R | RegId::Dt);
    (cfg.method.is_quadratic() || shared)
        .then(|| ranges.get(r))
        .flatten()
}

/// `start`'s integer bits and signedness with `frac` fraction bits.
pub fn with_table_int_bits(start: Format, frac: i32) -> Option<Format> {
    let w = u32::try_from(start.int_bits() + frac)
        .ok()
        .filter(|w| (1..=64).contains(w))?;
    Format::new(start.is_signed(), w, frac).ok()
}

/// The registers a design point uses (the register table's `uses`) whose width changes the
/// cost: under `fdiff` not t and A, under `horner` not W and D, under `exact` not coef; under
/// `nlerp` and `recurrence` their own registers (and `in`, `dt`, `N`).
pub fn sized_registers(cfg: &DatapathConfig, coster: &Coster) -> anyhow::Result<Vec<RegId>> {
    let base = coster.structural(cfg);
    let mut out = Vec::new();
    for r in REGISTERS
        .iter()
        .filter(|reg| reg.uses.by(cfg))
        .map(|reg| reg.id)
    {
        let f = cfg.formats.get(r);
        let w = if f.width() < 64 {
            f.width() + 1
        } else {
            f.width() - 1
        };
        let mut c = cfg.clone();
        match f.with_width(w) {
            Ok(g) => c.formats.set(r, g),
            Err(_) => continue,
        }
        if coster.structural(&c) != base {
            out.push(r);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_narrowest_format_holds_the_range_and_one_bit_less_does_not() {
        let r = Range {
            max_abs: 0.99,
            nonneg: false,
        };
        assert_eq!(narrowest(r, 4).unwrap().to_string(), "s6f4");
        let r = Range {
            max_abs: 0.9,
            nonneg: true,
        };
        assert_eq!(narrowest(r, 4).unwrap().to_string(), "u4f4");
        let r = Range {
            max_abs: f64::INFINITY,
            nonneg: false,
        };
        assert_eq!(narrowest(r, 4), None);
    }
}
