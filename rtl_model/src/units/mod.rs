//! Shared hardware units: blocks that more than one stage (or method) instantiates, each a
//! pure, bit-accurate function of its input words and the design point's formats and modes.
//!
//! * [`rsqrt`]: y ≈ 1/sqrt(x) by a seed ROM and Newton–Raphson steps (the `rsqrt:S,I` h method
//!   of the setup stage; per-pixel normalisation for methods that need it).

pub mod rsqrt;

pub use rsqrt::{Rsqrt, RsqrtRegs, RsqrtUnit, ITERS_RANGE, SEED_BITS_RANGE};
