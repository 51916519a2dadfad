//! Overflow accounting: per register, per span, the count and the first cycle.

use crate::config::{RegId, NREG};

/// The overflows of one span (or, merged, of many).
///
/// Cycles count from the edge that accepted the span (cycle 0: the inputs are latched, and a
/// non-representable input overflows `in`), in the unstalled schedule: setup step k at cycle k,
/// pixel i at cycle `setup_latency + 1 + i`. Both drivers report the same cycles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpanOverflow {
    count: [u32; NREG],
    first: [u32; NREG],
}

impl Default for SpanOverflow {
    fn default() -> Self {
        SpanOverflow {
            count: [0; NREG],
            first: [0; NREG],
        }
    }
}

impl SpanOverflow {
    #[inline]
    pub fn record(&mut self, reg: RegId, cycle: u32) {
        let i = reg.index();
        if self.count[i] == 0 {
            self.first[i] = cycle;
        }
        self.count[i] = self.count[i].saturating_add(1);
    }

    /// Record `flag` (the overflow flag of a quantization) against `reg`.
    #[inline]
    pub fn note(&mut self, reg: RegId, cycle: u32, flag: bool) {
        if flag {
            self.record(reg, cycle);
        }
    }

    pub fn count(&self, reg: RegId) -> u32 {
        self.count[reg.index()]
    }

    /// The span-relative cycle of the first overflow of `reg`, if any.
    pub fn first_cycle(&self, reg: RegId) -> Option<u32> {
        (self.count(reg) > 0).then_some(self.first[reg.index()])
    }

    pub fn total(&self) -> u64 {
        self.count.iter().map(|&c| c as u64).sum()
    }

    /// Counts added; first cycles the earliest.
    pub fn merge(&mut self, other: &SpanOverflow) {
        for r in RegId::ALL {
            if let Some(c) = other.first_cycle(r) {
                let i = r.index();
                self.first[i] = if self.count[i] == 0 {
                    c
                } else {
                    self.first[i].min(c)
                };
                self.count[i] = self.count[i].saturating_add(other.count[i]);
            }
        }
    }

    /// `REG=count` for every register that overflowed, e.g. `W=3 D=12`; empty if none did.
    pub fn summary(&self) -> String {
        RegId::ALL
            .iter()
            .filter(|r| self.count(**r) > 0)
            .map(|r| format!("{}={}", r.name(), self.count(*r)))
            .collect::<Vec<_>>()
            .join(" ")
    }
}
