//! `rtl_model`: a cycle-level, bit-accurate model of the span-shading datapath of the paper's
//! forward-difference Phong shading, on run-time fixed-point formats.
//!
//! * [`fixed_point`]: formats as data (`s16f14`), exact intermediates, and the one place where
//!   precision is lost (rounding, then wrap or saturate, with every overflow reported). The
//!   numeric semantics are written down there once.
//! * [`config`]: a design point — a format per register, the rounding and overflow modes, the h
//!   and iteration methods, the maximum span length — validated, and loadable from TOML.
//! * [`datapath`]: the setup and iteration stages. Its page is the specification: the order of
//!   operations, every rounding point, the timing and the handshake, from which RTL can be
//!   written. One implementation, two drivers: the clocked [`datapath::Simulator`] (a pure
//!   next-state function, committed on each edge, with observers) and the batch driver
//!   [`Datapath::run_span`] for sweeps.
//! * [`units`]: shared hardware units (the reciprocal square root: seed ROM + Newton–Raphson).
//!
//! ```
//! use rtl_model::{Datapath, DatapathConfig};
//! let dp = Datapath::new(DatapathConfig::default()).unwrap();
//! let span = dp.span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 3).unwrap();
//! let mut out = Vec::new();
//! let overflows = dp.run_span(&span, &mut out);
//! assert_eq!(overflows.total(), 0);
//! // pixel 0 is Nl exactly: 1.0 in N's format s24f22 is 2^22
//! assert_eq!(out[0], [1 << 22, 0, 0]);
//! // pixel 2 is Np to within a few LSBs of N
//! assert!((out[2][1] - (1 << 22)).abs() < 8 && out[2][0].abs() < 8);
//! ```

pub mod back;
pub mod config;
pub mod datapath;
pub mod fit;
pub mod fixed_point;
pub mod units;

pub use config::DatapathConfig;
pub use datapath::Datapath;

/// A strum variant list (`VARIANTS`) as an array of `COUNT` (the enums' `ALL` have always been
/// arrays).
pub(crate) const fn variants<T: Copy, const N: usize>(all: &[T]) -> [T; N] {
    match all.first_chunk() {
        Some(a) => *a,
        None => panic!("COUNT is the number of VARIANTS"),
    }
}
