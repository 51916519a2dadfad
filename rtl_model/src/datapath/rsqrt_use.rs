//! Where nlerp and the recurrence take a reciprocal square root.
//!
//! STAND-IN until the modelled unit (`crate::units::rsqrt`, seed ROM + Newton–Raphson) is
//! merged: the ideal 1/sqrt(x) of x's exact value in IEEE-754 double precision (two correctly
//! rounded operations, the same on every platform, as `exact` h), rounded into `dst` by the
//! design's rounding and overflow modes, overflow counted.

use super::{Datapath, SpanOverflow};
use crate::config::RegId;
use crate::fixed_point::{Exact, Fx};

impl Datapath {
    /// `q_dst(1/sqrt(x))`, or `None` where `x <= 0` (no finite value: the caller decides).
    pub(super) fn rsqrt(
        &self,
        dst: RegId,
        x: Exact,
        ovf: &mut SpanOverflow,
        cycle: u32,
    ) -> Option<i128> {
        let xf = x.to_f64();
        if xf <= 0.0 {
            return None;
        }
        let ideal = 1.0 / xf.sqrt();
        let fmt = self.format(dst);
        let (y, o) =
            Fx::from_f64_rounded(ideal, fmt, self.config().rounding, self.config().overflow)
                .expect("1/sqrt of a positive finite value is finite");
        ovf.note(dst, cycle, o);
        Some(y.raw())
    }
}
