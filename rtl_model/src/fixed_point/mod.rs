//! Run-time fixed-point arithmetic: formats are data, so a word-width sweep is a loop.
//!
//! # Numeric semantics
//!
//! A [`Format`] is a signedness, a total width `W` (1 ..= 64 bits) and a number of fraction bits
//! `F` (-64 ..= 127). A value of that format is a raw integer `raw` and stands for `raw · 2^-F`;
//! the LSB weighs `2^-F`. A signed format holds raw integers in `[-2^(W-1), 2^(W-1) - 1]` (two's
//! complement), so its range is `[-2^(W-1-F), 2^(W-1-F) - 2^-F]`; an unsigned format holds
//! `[0, 2^W - 1]`, so its range is `[0, 2^(W-F) - 2^-F]`. `F` may exceed `W` (every bit is a
//! fraction bit, and some leading fraction bits are implied zeros or sign copies) or be negative
//! (the LSB weighs more than one), exactly as Algorithmic C's `ac_fixed<W, I, S>` with `I = W - F`.
//! The text form is `s16f14` (signed, 16 bits, 14 fraction bits: range `[-2, 2)`, LSB `2^-14`) or
//! `u12f0`; a negative fraction count is written `s8f-2`.
//!
//! Arithmetic never rounds in the middle of an operation. Add, subtract, negate, multiply and
//! shifts by a constant produce an [`Exact`] intermediate: an `i128` mantissa with its own
//! fraction count, holding the mathematically exact result (the fraction count of a sum is the
//! larger of the two, that of a product is the sum of the two, and a shift only moves the binary
//! point). The intermediate operations are `checked`: they return `None` when the exact result does
//! not fit 128 bits, which happens only for extreme format pairs (two `u64` multiplied, or two
//! operands whose binary points lie more than ~64 bits apart); the datapath's constructor rejects
//! designs that could reach that.
//!
//! Precision is lost only in [`Exact::quantize`], which puts an exact value into a destination
//! format in two steps:
//!
//! 1. **Rounding** drops the bits below the destination LSB, by [`Rounding`]:
//!    * `trunc` rounds toward −∞ (drop the bits; `AC_TRN`; what `fixed` does in `mul`);
//!    * `nearest` rounds to the nearest, ties toward +∞ (add half an LSB, then drop; `AC_RND`);
//!    * `even` rounds to the nearest, ties to the even raw value (`AC_RND_CONV`).
//!
//!    When the destination has at least as many fraction bits as the intermediate, no bits are
//!    dropped and the mode does not matter.
//! 2. **Overflow** handles a rounded value outside the destination range, by [`OverflowMode`]:
//!    * `wrap` keeps the low `W` bits (two's complement; `AC_WRAP`, `fixed`'s `wrapping_*`);
//!    * `sat` clamps to the nearest end of the range (`AC_SAT`, `fixed`'s `saturating_*`).
//!
//!    Either way the overflow is reported: [`Exact::quantize`] returns it as a flag beside the
//!    value, so a caller counts it. No overflow is silent.
//!
//! Conversion from `f64` ([`Fx::from_f64`]) is exact before step 2 when the value is representable,
//! and otherwise rounds to the nearest with ties to even, as `fixed`'s `from_num` does for floats,
//! whatever rounding mode the caller uses elsewhere; a NaN or an infinity is an error, not a value.
//! Conversion to `f64` ([`Fx::to_f64`]) is exact whenever the raw value has at most 53 significant
//! bits (every format up to 53 bits wide), and otherwise rounds to nearest-even.
//!
//! ```
//! use rtl_model::fixed_point::{Format, Fx, Rounding, OverflowMode};
//! let f: Format = "s16f14".parse().unwrap();
//! let (x, ovf) = Fx::from_f64(0.7071, f, OverflowMode::Sat).unwrap();
//! assert_eq!((x.raw(), ovf), (11585, false)); // 0.7071 · 2^14 = 11585.1...
//! // x·x is exact at 28 fraction bits, then rounded back into s16f14:
//! let (sq, ovf) = x.checked_mul(x).unwrap().quantize(f, Rounding::Nearest, OverflowMode::Sat);
//! assert_eq!((sq.raw(), ovf), (8192, false)); // 11585² / 2^14 = 8191.9..., rounds to 8192 = 0.5
//! // 1.5 + 1.5 = 3 does not fit s16f14's range [-2, 2):
//! let (a, _) = Fx::from_f64(1.5, f, OverflowMode::Sat).unwrap();
//! let (s, ovf) = a.checked_add(a).unwrap().quantize(f, Rounding::Trunc, OverflowMode::Sat);
//! assert_eq!((s.raw(), ovf), (32767, true)); // saturated to the largest value, and flagged
//! let (w, ovf) = a.checked_add(a).unwrap().quantize(f, Rounding::Trunc, OverflowMode::Wrap);
//! assert_eq!((w.raw(), ovf), (-16384, true)); // 3 wraps to 3 - 4 = -1, and is flagged
//! ```

mod exact;
mod format;
mod mode;
mod quantize;
mod value;

pub use exact::Exact;
pub use format::{Format, FormatError};
pub use mode::{ModeError, OverflowMode, Rounding};
pub use quantize::{pow2, quantize_raw, reciprocal_raw};
pub use value::{FromF64Error, Fx};
