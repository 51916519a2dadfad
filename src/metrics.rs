//! Per-pixel error metrics against slerp (SPEC §6).

use crate::reference::vec3::{angle_deg, norm, sub};
use crate::reference::V3;

/// The errors of one pixel's normal `n` against the reference `r` (a unit vector).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PixelError {
    /// |N - N_ref|: also the worst-case diffuse shading error over all light directions.
    pub vec: f64,
    /// Angle between N and N_ref, degrees.
    pub ang_deg: f64,
    /// | |N| - 1 | (the datapath does not renormalise).
    pub len: f64,
}

impl PixelError {
    pub fn of(n: V3, r: V3) -> PixelError {
        PixelError {
            vec: norm(sub(n, r)),
            ang_deg: angle_deg(n, r),
            len: (norm(n) - 1.0).abs(),
        }
    }

    /// The vector error in 8-bit display levels.
    pub fn lsb8(&self) -> f64 {
        255.0 * self.vec
    }
}
