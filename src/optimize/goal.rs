//! What a design point must do: meet the target without a single overflow.

use crate::sweep::evaluate::Stats;
use crate::sweep::row::Target;

/// The target's metric of these statistics (8-bit levels or degrees).
pub fn metric(t: Target, s: &Stats) -> f64 {
    match t {
        Target::Lsb8(_) => s.max_err_lsb8(),
        Target::AngDeg(_) => s.max_err_ang_deg,
    }
}

/// The target's limit, in its metric's unit.
pub fn limit(t: Target) -> f64 {
    match t {
        Target::Lsb8(x) | Target::AngDeg(x) => x,
    }
}

/// The metric's unit, for messages.
pub fn unit(t: Target) -> &'static str {
    match t {
        Target::Lsb8(_) => "8-bit levels",
        Target::AngDeg(_) => "deg",
    }
}

/// Meets the target and never overflowed: an overflow voids the measurement, even saturated.
pub fn meets(t: Target, s: &Stats) -> bool {
    t.met_by(s) && s.overflow.total() == 0
}
