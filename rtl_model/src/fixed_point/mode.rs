//! Rounding and overflow modes, with their text forms (`trunc`, `nearest`, `even`; `wrap`, `sat`).

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// How bits below the destination LSB are dropped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum OverflowMode {
    /// Keep the low W bits (two's complement, `AC_WRAP`).
    Wrap,
    /// Clamp to the range (`AC_SAT`).
    #[default]
    Sat,
}

impl Rounding {
    pub const ALL: [Rounding; 3] = [Rounding::Trunc, Rounding::Nearest, Rounding::Even];
    pub fn name(self) -> &'static str {
        match self {
            Rounding::Trunc => "trunc",
            Rounding::Nearest => "nearest",
            Rounding::Even => "even",
        }
    }
}

impl OverflowMode {
    pub const ALL: [OverflowMode; 2] = [OverflowMode::Wrap, OverflowMode::Sat];
    pub fn name(self) -> &'static str {
        match self {
            OverflowMode::Wrap => "wrap",
            OverflowMode::Sat => "sat",
        }
    }
}

/// A mode name that is not one of the known ones.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {kind} `{given}`: expected one of {expected}")]
pub struct ModeError {
    pub kind: &'static str,
    pub given: String,
    pub expected: &'static str,
}

impl FromStr for Rounding {
    type Err = ModeError;
    fn from_str(s: &str) -> Result<Self, ModeError> {
        Rounding::ALL
            .into_iter()
            .find(|r| r.name() == s.trim().to_ascii_lowercase())
            .ok_or_else(|| ModeError {
                kind: "rounding",
                given: s.to_string(),
                expected: "trunc, nearest, even",
            })
    }
}

impl FromStr for OverflowMode {
    type Err = ModeError;
    fn from_str(s: &str) -> Result<Self, ModeError> {
        OverflowMode::ALL
            .into_iter()
            .find(|r| r.name() == s.trim().to_ascii_lowercase())
            .ok_or_else(|| ModeError {
                kind: "overflow mode",
                given: s.to_string(),
                expected: "wrap, sat",
            })
    }
}

impl fmt::Display for Rounding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for OverflowMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
