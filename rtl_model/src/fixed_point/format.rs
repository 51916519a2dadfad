//! The fixed-point format: signedness, width and fraction bits, and its text form `s16f14`.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Widths a format may have, in bits.
pub const WIDTH_RANGE: std::ops::RangeInclusive<u32> = 1..=64;
/// Fraction bit counts a format may have.
pub const FRAC_RANGE: std::ops::RangeInclusive<i32> = -64..=127;

/// A fixed-point format: value = raw · 2^-frac, raw a `width`-bit integer.
///
/// ```
/// use rtl_model::fixed_point::Format;
/// let f: Format = "s16f14".parse().unwrap();
/// assert_eq!((f.min_raw(), f.max_raw()), (-32768, 32767));
/// assert_eq!((f.min_value(), f.lsb()), (-2.0, 1.0 / 16384.0));
/// assert_eq!(f.to_string(), "s16f14");
/// assert_eq!("u8f-2".parse::<Format>().unwrap().max_value(), 1020.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Format {
    signed: bool,
    width: u8,
    frac: i16,
}

/// Why a format could not be built or parsed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FormatError {
    #[error("width {0} is out of range: a format has 1 to 64 bits")]
    Width(i64),
    #[error("{0} fraction bits is out of range: a format has -64 to 127 fraction bits")]
    Frac(i64),
    #[error(
        "`{0}` is not a fixed-point format: expected s<W>f<F> or u<W>f<F>, e.g. s16f14, u12f0"
    )]
    Syntax(String),
}

impl Format {
    /// A format, or an error if the width or the fraction count is out of range.
    pub fn new(signed: bool, width: u32, frac: i32) -> Result<Self, FormatError> {
        if !WIDTH_RANGE.contains(&width) {
            return Err(FormatError::Width(width.into()));
        }
        if !FRAC_RANGE.contains(&frac) {
            return Err(FormatError::Frac(frac.into()));
        }
        Ok(Format {
            signed,
            width: width as u8,
            frac: frac as i16,
        })
    }

    /// A signed format; panics on an out-of-range argument (for constants in code and tests).
    pub fn signed(width: u32, frac: i32) -> Self {
        Self::new(true, width, frac).expect("valid signed format")
    }

    /// An unsigned format; panics on an out-of-range argument (for constants in code and tests).
    pub fn unsigned(width: u32, frac: i32) -> Self {
        Self::new(false, width, frac).expect("valid unsigned format")
    }

    pub fn is_signed(self) -> bool {
        self.signed
    }
    pub fn width(self) -> u32 {
        self.width as u32
    }
    pub fn frac(self) -> i32 {
        self.frac as i32
    }
    /// Integer bits, `W - F` (the `I` of `ac_fixed<W, I, S>`), sign bit included.
    pub fn int_bits(self) -> i32 {
        self.width() as i32 - self.frac()
    }
    /// The same format with another width.
    pub fn with_width(self, width: u32) -> Result<Self, FormatError> {
        Self::new(self.signed, width, self.frac())
    }
    /// The same format with another fraction count.
    pub fn with_frac(self, frac: i32) -> Result<Self, FormatError> {
        Self::new(self.signed, self.width(), frac)
    }

    /// Smallest raw integer.
    pub fn min_raw(self) -> i128 {
        if self.signed {
            -(1i128 << (self.width - 1))
        } else {
            0
        }
    }
    /// Largest raw integer.
    pub fn max_raw(self) -> i128 {
        if self.signed {
            (1i128 << (self.width - 1)) - 1
        } else {
            (1i128 << self.width) - 1
        }
    }
    /// Weight of the least significant bit, `2^-F`.
    pub fn lsb(self) -> f64 {
        (-(self.frac() as f64)).exp2()
    }
    pub fn min_value(self) -> f64 {
        self.min_raw() as f64 * self.lsb()
    }
    pub fn max_value(self) -> f64 {
        self.max_raw() as f64 * self.lsb()
    }
    /// Bits of magnitude an exact intermediate needs for any value of this format (sign excluded).
    pub fn magnitude_bits(self) -> u32 {
        self.width() - self.signed as u32
    }
    /// The `width`-bit two's-complement pattern of `raw`, as an unsigned integer.
    pub fn bit_pattern(self, raw: i128) -> u128 {
        (raw as u128) & (u128::MAX >> (128 - self.width()))
    }
    /// The raw integer whose `width`-bit pattern is `bits` (the inverse of [`Format::bit_pattern`]).
    pub fn from_bit_pattern(self, bits: u128) -> i128 {
        let w = self.width();
        let bits = bits & (u128::MAX >> (128 - w));
        if self.signed && (bits >> (w - 1)) & 1 == 1 {
            (bits as i128) - (1i128 << w)
        } else {
            bits as i128
        }
    }
    /// Number of hex digits that hold a word of this format.
    pub fn hex_digits(self) -> usize {
        self.width().div_ceil(4) as usize
    }
    /// The word's bit pattern as exactly [`Format::hex_digits`] lowercase hex digits (the form
    /// `$readmemh` reads), e.g. `e000` for -0.5 in s16f14.
    pub fn hex(self, raw: i128) -> String {
        format!("{:0w$x}", self.bit_pattern(raw), w = self.hex_digits())
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = if self.signed { 's' } else { 'u' };
        write!(f, "{s}{}f{}", self.width, self.frac)
    }
}

impl FromStr for Format {
    type Err = FormatError;
    fn from_str(text: &str) -> Result<Self, FormatError> {
        let syntax = || FormatError::Syntax(text.to_string());
        let t = text.trim();
        let signed = match t.chars().next() {
            Some('s') | Some('S') => true,
            Some('u') | Some('U') => false,
            _ => return Err(syntax()),
        };
        let rest = &t[1..];
        let (w, f) = rest.split_once(['f', 'F']).ok_or_else(syntax)?;
        let is_int = |s: &str, neg_ok: bool| {
            let digits = if neg_ok {
                s.strip_prefix('-').unwrap_or(s)
            } else {
                s
            };
            !digits.is_empty() && digits.len() <= 12 && digits.bytes().all(|b| b.is_ascii_digit())
        };
        if !is_int(w, false) || !is_int(f, true) {
            return Err(syntax());
        }
        let w: i64 = w.parse().map_err(|_| syntax())?;
        let f: i64 = f.parse().map_err(|_| syntax())?;
        if !(1..=64).contains(&w) {
            return Err(FormatError::Width(w));
        }
        if !(-64..=127).contains(&f) {
            return Err(FormatError::Frac(f));
        }
        Format::new(signed, w as u32, f as i32)
    }
}

impl TryFrom<String> for Format {
    type Error = FormatError;
    fn try_from(s: String) -> Result<Self, FormatError> {
        s.parse()
    }
}

impl From<Format> for String {
    fn from(f: Format) -> String {
        f.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_rejects_each_bad_form_with_its_reason() {
        assert_eq!("s0f3".parse::<Format>(), Err(FormatError::Width(0)));
        assert_eq!("s65f0".parse::<Format>(), Err(FormatError::Width(65)));
        assert_eq!("s16f999".parse::<Format>(), Err(FormatError::Frac(999)));
        assert_eq!("s16f-65".parse::<Format>(), Err(FormatError::Frac(-65)));
        for bad in [
            "x16f4", "", "s", "s16", "sf4", "s16f", "s-16f4", "s16f4x", "s1_6f4",
        ] {
            assert!(
                matches!(bad.parse::<Format>(), Err(FormatError::Syntax(_))),
                "{bad}"
            );
        }
    }

    #[test]
    fn text_form_round_trips_over_every_width_and_some_fracs() {
        for signed in [true, false] {
            for w in 1..=64 {
                for f in [-64, -1, 0, 1, 14, w as i32, 127] {
                    let fmt = Format::new(signed, w, f).unwrap();
                    assert_eq!(fmt.to_string().parse::<Format>().unwrap(), fmt);
                }
            }
        }
    }

    #[test]
    fn ranges_of_extreme_formats() {
        let u64f0 = Format::unsigned(64, 0);
        assert_eq!(u64f0.max_raw(), u64::MAX as i128);
        let s1 = Format::signed(1, 0);
        assert_eq!((s1.min_raw(), s1.max_raw()), (-1, 0));
        let f = Format::signed(4, 6);
        assert_eq!((f.min_value(), f.max_value()), (-8.0 / 64.0, 7.0 / 64.0));
        assert_eq!(f.from_bit_pattern(f.bit_pattern(-3)), -3);
        assert_eq!(f.bit_pattern(-1), 0xf);
    }
}
