//! Shared hardware units: blocks that more than one stage (or method) instantiates, each a
//! pure, bit-accurate function of its input words and the design point's formats and modes.
//!
//! * [`rsqrt`]: y ≈ 1/sqrt(x) by a seed ROM and Newton–Raphson steps: in the setup stage for
//!   `--h rsqrt:S,I` and the recurrence's 1/sinψ (rows `rs_*`), per pixel for nlerp's
//!   normalisation (rows `ny_*`).

pub mod rsqrt;

pub use rsqrt::{BadRsqrt, Rsqrt, RsqrtRegs, RsqrtRows, RsqrtUnit, ITERS_RANGE, SEED_BITS_RANGE};
