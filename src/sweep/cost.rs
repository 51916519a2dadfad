//! The cost of a design point in bits: one currency for all of its hardware, counted from the
//! same descriptions the RTL is built from, so a new register, operator or ROM is costed by
//! the row or entry that declares it:
//! * **register bits**: every register the RTL holds, from the register table's banks
//!   ([`rtl_bank`]: the setup stage's bank, which is also the shadow bank, and the iteration
//!   stage's), each name × words × width; plus the control registers (span lengths, pixel
//!   counter, setup step, overflow flags, the two valid bits);
//! * **arithmetic bits** of every operator in [`intermediates`], per span (the setup stage) and
//!   per pixel (the iteration stage) alike: an adder counts its wider aligned operand's width,
//!   a w1×w2 multiplier its w1·w2 partial-product bits (an array multiplier is about that many
//!   full adders), a barrel shifter its rows × width 2:1 muxes (the rsqrt unit's normaliser
//!   and output shift);
//! * **ROM bits** of every table in [`roms`] (the dt reciprocal ROM, the h coefficients, the
//!   rsqrt unit's seed ROM).
//!
//! Rounding increments and saturation muxes are not counted (a few bits per register). The
//! `exact` h method has no hardware (no ROM, no h steps): its bits are the rest of the unit's.
//! A real synthesis is `--cost gates|lut` (`crate::area`).

use rtl_model::config::registers::{rtl_bank, Bank};
use rtl_model::config::{intermediates, roms, DatapathConfig, Op, REGISTERS};
use rtl_model::Datapath;

/// The bits of a design point, by kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Bits {
    pub registers: u64,
    /// The setup stage's operators (shared by a whole span).
    pub setup_arith: u64,
    /// The iteration stage's operators (one result per pixel).
    pub pixel_arith: u64,
    pub rom: u64,
}

impl Bits {
    pub fn total(&self) -> u64 {
        self.registers + self.setup_arith + self.pixel_arith + self.rom
    }
}

/// Bits of an unsigned counter holding 0 ..= n (as the RTL sizes them).
fn bits_for(n: u32) -> u64 {
    (32 - n.leading_zeros()).max(1) as u64
}

/// The register bits of one stage module of the RTL.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct StageRegisters {
    /// `rtl_model::back`'s stage name: `setup` (module `spanshade_setup`) or `iteration`
    /// (`spanshade_iter`).
    pub stage: &'static str,
    /// The stage's bank from the register table (each name × words × width) and its control
    /// registers (`setup`: s_len, the step counter, shadow_full; `iteration`: it_len, the
    /// pixel counter it_i, it_busy).
    pub data: u64,
    /// Its overflow-flag word's bits that can be set: one per register of the table but those
    /// of a unit the design has not (constant 0).
    pub flags: u64,
    /// The flag word as declared: one bit per register of the table (`NREG`).
    pub flag_word: u64,
}

/// The register bits of each stage module, setup then iteration (their sum is
/// [`Bits::registers`]).
pub fn stage_registers(cfg: &DatapathConfig) -> [StageRegisters; 2] {
    let bank_bits = |bank| -> u64 {
        rtl_bank(bank, cfg)
            .iter()
            .map(|(r, slot)| {
                (slot.names.len() * r.shape.words()) as u64 * cfg.formats[r.id].width() as u64
            })
            .sum()
    };
    let latency = Datapath::new(cfg.clone()).map_or(0, |d| d.setup_latency());
    let len = bits_for(cfg.max_len);
    let flags = REGISTERS
        .iter()
        .filter(|r| !r.uses.absent_unit(cfg))
        .count() as u64;
    let flag_word = REGISTERS.len() as u64;
    [
        StageRegisters {
            stage: "setup",
            data: bank_bits(Bank::Setup) + len + bits_for(latency) + 1,
            flags,
            flag_word,
        },
        StageRegisters {
            stage: "iteration",
            data: bank_bits(Bank::Iteration) + len + cfg.counter_bits() as u64 + 1,
            flags,
            flag_word,
        },
    ]
}

/// The bits of `cfg`, by kind.
pub fn bits(cfg: &DatapathConfig) -> Bits {
    let mut b = Bits {
        registers: stage_registers(cfg).iter().map(|s| s.data + s.flags).sum(),
        ..Bits::default()
    };
    for i in intermediates(cfg) {
        let one = match i.op {
            Op::Mul { a, b } => a as u64 * b as u64,
            Op::Add { width } => width as u64,
            Op::Shift { width, stages } => width as u64 * stages as u64,
        };
        if i.per_pixel() {
            b.pixel_arith += one * i.copies as u64;
        } else {
            b.setup_arith += one * i.copies as u64;
        }
    }
    b.rom = roms(cfg).iter().map(|r| r.bits()).sum();
    b
}

/// The bits cost of `cfg` (the sum of [`bits`]).
pub fn cost_bits(cfg: &DatapathConfig) -> u64 {
    bits(cfg).total()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rtl_model::config::IterMethod;

    #[test]
    fn more_bits_cost_more_and_horner_costs_its_multipliers() {
        let a = DatapathConfig::from_frac(12, None, None, 256).unwrap();
        let b = DatapathConfig::from_frac(13, None, None, 256).unwrap();
        assert!(cost_bits(&b) > cost_bits(&a));
        let mut h = a.clone();
        h.iter = IterMethod::Horner;
        assert!(bits(&h).pixel_arith > 4 * bits(&a).pixel_arith);
    }

    /// The register bits are the RTL's: every `reg` the emitter declares (but the dt ROM's
    /// combinational `reg`), summed over its widths.
    #[test]
    fn register_bits_are_the_rtls_registers() {
        for (h, iter, frac) in [
            ("cheb2", "fdiff", 10),
            ("cheb3", "horner", 14),
            ("poly:0.7,-0.3", "fdiff", 6),
        ] {
            let mut cfg = DatapathConfig::from_frac(frac, None, None, 64).unwrap();
            cfg.max_len = 64;
            cfg.h = h.parse().unwrap();
            cfg.iter = iter.parse().unwrap();
            let dp = Datapath::new(cfg.clone()).unwrap();
            let mut rtl = 0u64;
            let stages = stage_registers(&cfg);
            for m in rtl_model::back::modules(&dp).unwrap() {
                let before = rtl;
                for line in m.text.lines() {
                    let l = line.trim();
                    let Some(decl) = l.strip_prefix("reg ") else {
                        continue;
                    };
                    if decl.contains("dt_rom") {
                        continue;
                    }
                    rtl += match decl.strip_prefix('[') {
                        Some(r) => {
                            let hi: u64 = r.split(':').next().unwrap().parse().unwrap();
                            hi + 1
                        }
                        None => 1,
                    };
                }
                // per stage module: its bank, its control registers, its flag word
                let declared = stages
                    .iter()
                    .find(|s| s.stage == m.stage)
                    .map_or(0, |s| s.data + s.flag_word);
                assert_eq!(rtl - before, declared, "{h} {iter} frac {frac}: {}", m.name);
            }
            // the RTL's two overflow-flag words have a bit for every register of the table;
            // those of a unit the design has not are constant 0, not counted
            let absent = rtl_model::config::REGISTERS
                .iter()
                .filter(|r| r.uses.absent_unit(&cfg))
                .count() as u64;
            assert_eq!(
                bits(&cfg).registers,
                rtl - 2 * absent,
                "{h} {iter} frac {frac}"
            );
        }
    }

    #[test]
    fn setup_hardware_and_roms_are_counted() {
        let cfg = DatapathConfig::from_frac(12, None, None, 256).unwrap();
        let b = bits(&cfg);
        assert!(
            b.setup_arith > b.pixel_arith,
            "{b:?}: the setup stage has the multipliers"
        );
        let dt = cfg.formats[rtl_model::config::RegId::Dt].width() as u64 + 1;
        let coef = cfg.h.coefficients().map_or(0, |c| c.len() as u64)
            * cfg.formats[rtl_model::config::RegId::Coef].width() as u64;
        assert_eq!(b.rom, 255 * dt + coef);
    }
}
