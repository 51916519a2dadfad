//! Which datapath computes the span's normals: the paper's quadratic, or one of the methods it
//! competes with (issue #15 part 3). `--iter` stays the quadratic's choice of iteration.

use super::DatapathConfig;
use crate::units::Rsqrt;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The paper's quadratic N(t) = G·t² + P·t + Q, with h from `--h` and `--iter`.
    #[default]
    Quadratic,
    /// Per pixel: L += Δ (linear interpolation of the end normals), N = L / |L| by the
    /// modelled reciprocal square root (the conventional Phong hardware).
    Nlerp,
    /// Slerp by the Chebyshev recurrence N(k+1) = 2c·N(k) − N(k−1), c = cos(ψ/(len − 1)),
    /// with c and sin(ψ/(len − 1)) computed in setup by CORDIC.
    Recurrence,
}

/// The rsqrt unit of nlerp and the recurrence where `--rsqrt` does not say.
pub const DEFAULT_RSQRT: Rsqrt = Rsqrt {
    seed_bits: 6,
    iters: 2,
};

impl Method {
    pub const ALL: [Method; 3] = [Method::Quadratic, Method::Nlerp, Method::Recurrence];

    pub fn name(self) -> &'static str {
        match self {
            Method::Quadratic => "quadratic",
            Method::Nlerp => "nlerp",
            Method::Recurrence => "recurrence",
        }
    }

    /// The rsqrt unit's `S,I` where `--rsqrt` does not say: 6,2 for both, whose error (about
    /// 2^-22 relative) is below the registers' up to `--frac` 20. One step (6,1) leaves about
    /// 3.5e-4 relative where m = |L|² or 1 − r² normalises to just above 1, the seed's worst
    /// interval, and nlerp's normals sit exactly there (|L| ≈ 1): 0.09 8-bit levels. `None`
    /// for the quadratic (its unit, if any, is its h: `--h rsqrt:S,I`).
    pub fn default_rsqrt(self) -> Option<Rsqrt> {
        match self {
            Method::Quadratic => None,
            Method::Nlerp | Method::Recurrence => Some(DEFAULT_RSQRT),
        }
    }

    /// The default is left out of TOML, so that a quadratic design point's file (and its
    /// digest in golden sets) is what it was before methods existed.
    pub fn is_quadratic(&self) -> bool {
        *self == Method::Quadratic
    }
}

/// Which rsqrt unit a design point has, where (see `crate::units::rsqrt`).
impl DatapathConfig {
    /// The method's own unit parameters (`rsqrt = "S,I"`, or the method's default); `None` for
    /// the quadratic.
    pub fn method_rsqrt(&self) -> Option<Rsqrt> {
        match self.method {
            Method::Quadratic => None,
            m => self.rsqrt.or(m.default_rsqrt()),
        }
    }

    /// The setup stage's unit (rows `rs_*`): the quadratic's `rsqrt:S,I` h, or the
    /// recurrence's 1/sinψ.
    pub fn setup_rsqrt(&self) -> Option<Rsqrt> {
        match self.method {
            Method::Quadratic => self.h.rsqrt(),
            Method::Recurrence => self.method_rsqrt(),
            Method::Nlerp => None,
        }
    }

    /// The per-pixel unit (rows `ny_*`): nlerp's normalisation.
    pub fn pixel_rsqrt(&self) -> Option<Rsqrt> {
        match self.method {
            Method::Nlerp => self.method_rsqrt(),
            _ => None,
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown method `{0}`: expected quadratic, nlerp or recurrence")]
pub struct UnknownMethod(pub String);

impl FromStr for Method {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, UnknownMethod> {
        Method::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| UnknownMethod(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_and_print() {
        for m in Method::ALL {
            assert_eq!(m.name().parse::<Method>().unwrap(), m);
            assert_eq!(m.to_string(), m.name());
        }
        assert_eq!(" NLERP ".parse::<Method>().unwrap(), Method::Nlerp);
        let e = "slerp".parse::<Method>().unwrap_err().to_string();
        assert!(e.contains("`slerp`") && e.contains("recurrence"), "{e}");
    }
}
