//! How the iteration stage produces each pixel's normal.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum IterMethod {
    /// Forward differences: N += W; W += D (two vector additions per pixel).
    #[default]
    Fdiff,
    /// Horner: t = i·Δt; A = G·t + P; N = A·t + Q (two multiplies per component, no accumulation).
    Horner,
}

impl IterMethod {
    pub const ALL: [IterMethod; 2] = [IterMethod::Fdiff, IterMethod::Horner];
    pub fn name(self) -> &'static str {
        match self {
            IterMethod::Fdiff => "fdiff",
            IterMethod::Horner => "horner",
        }
    }
}

impl fmt::Display for IterMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown iteration method `{0}`: expected fdiff or horner")]
pub struct UnknownIterMethod(pub String);

impl FromStr for IterMethod {
    type Err = UnknownIterMethod;
    fn from_str(s: &str) -> Result<Self, UnknownIterMethod> {
        IterMethod::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| UnknownIterMethod(s.to_string()))
    }
}
