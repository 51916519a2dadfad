//! Rounding and overflow modes, with their text forms (`trunc`, `nearest`, `even`; `wrap`, `sat`).
//! The names, `Display`, `FromStr` (any case) and the variant lists are strum's, from the
//! variants' lowercase names; serde spells them the same.

use serde::{Deserialize, Serialize};
use strum::{EnumCount, VariantArray};

/// How bits below the destination LSB are dropped.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    Serialize,
    Deserialize,
    Default,
    strum::Display,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::VariantArray,
    strum::EnumCount,
)]
#[serde(rename_all = "lowercase")]
#[strum(
    serialize_all = "lowercase",
    ascii_case_insensitive,
    parse_err_ty = ModeError,
    parse_err_fn = ModeError::rounding
)]
pub enum Rounding {
    /// Toward −∞: drop the bits (`AC_TRN`).
    Trunc,
    /// To nearest, ties toward +∞: add half an LSB, then drop (`AC_RND`).
    #[default]
    Nearest,
    /// To nearest, ties to the even raw value (`AC_RND_CONV`).
    Even,
}

/// What happens to a value outside the destination range. Either way, the overflow is reported.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    Serialize,
    Deserialize,
    Default,
    strum::Display,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::VariantArray,
    strum::EnumCount,
)]
#[serde(rename_all = "lowercase")]
#[strum(
    serialize_all = "lowercase",
    ascii_case_insensitive,
    parse_err_ty = ModeError,
    parse_err_fn = ModeError::overflow
)]
pub enum OverflowMode {
    /// Keep the low W bits (two's complement, `AC_WRAP`).
    Wrap,
    /// Clamp to the range (`AC_SAT`).
    #[default]
    Sat,
}

impl Rounding {
    pub const ALL: [Rounding; Rounding::COUNT] = crate::variants(Rounding::VARIANTS);
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl OverflowMode {
    pub const ALL: [OverflowMode; OverflowMode::COUNT] = crate::variants(OverflowMode::VARIANTS);
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// A mode name that is not one of the known ones.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {kind} `{given}`: expected one of {expected}")]
pub struct ModeError {
    pub kind: &'static str,
    pub given: String,
    pub expected: String,
}

impl ModeError {
    fn new(kind: &'static str, given: &str, names: &[&'static str]) -> ModeError {
        ModeError {
            kind,
            given: given.to_string(),
            expected: names.join(", "),
        }
    }

    fn rounding(given: &str) -> ModeError {
        let names: Vec<&str> = Rounding::ALL.iter().map(|r| r.name()).collect();
        ModeError::new("rounding", given, &names)
    }

    fn overflow(given: &str) -> ModeError {
        let names: Vec<&str> = OverflowMode::ALL.iter().map(|r| r.name()).collect();
        ModeError::new("overflow mode", given, &names)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spellings and messages the CLI, TOML and reports have always used.
    #[test]
    fn names_parse_and_errors_are_as_before() {
        assert_eq!(
            Rounding::ALL
                .iter()
                .map(|r| r.to_string())
                .collect::<Vec<_>>(),
            ["trunc", "nearest", "even"]
        );
        assert_eq!(OverflowMode::Sat.name(), "sat");
        assert_eq!("EVEN".parse::<Rounding>(), Ok(Rounding::Even));
        assert_eq!("Wrap".parse::<OverflowMode>(), Ok(OverflowMode::Wrap));
        assert_eq!(
            "up".parse::<Rounding>().unwrap_err().to_string(),
            "unknown rounding `up`: expected one of trunc, nearest, even"
        );
        assert_eq!(
            "clip".parse::<OverflowMode>().unwrap_err().to_string(),
            "unknown overflow mode `clip`: expected one of wrap, sat"
        );
    }
}
