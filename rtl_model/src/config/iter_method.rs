//! How the iteration stage produces each pixel's normal.

use serde::{Deserialize, Serialize};
use strum::{EnumCount, VariantArray};

/// Its name, `Display`, `FromStr` (any case) and variant list are strum's, from the variants'
/// lowercase names; serde spells them the same.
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
    parse_err_ty = UnknownIterMethod,
    parse_err_fn = UnknownIterMethod::of
)]
pub enum IterMethod {
    /// Forward differences: N += W; W += D (two vector additions per pixel).
    #[default]
    Fdiff,
    /// Horner: t = i·Δt; A = G·t + P; N = A·t + Q (two multiplies per component, no accumulation).
    Horner,
}

impl IterMethod {
    pub const ALL: [IterMethod; IterMethod::COUNT] = crate::variants(IterMethod::VARIANTS);
    pub fn name(self) -> &'static str {
        self.into()
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown iteration method `{0}`: expected fdiff or horner")]
pub struct UnknownIterMethod(pub String);

impl UnknownIterMethod {
    fn of(given: &str) -> UnknownIterMethod {
        UnknownIterMethod(given.to_string())
    }
}
