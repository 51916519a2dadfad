//! Which datapath computes the span's normals: the paper's quadratic, or one of the methods it
//! competes with (issue #15 part 3). `--iter` stays the quadratic's choice of iteration.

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

impl Method {
    pub const ALL: [Method; 3] = [Method::Quadratic, Method::Nlerp, Method::Recurrence];

    pub fn name(self) -> &'static str {
        match self {
            Method::Quadratic => "quadratic",
            Method::Nlerp => "nlerp",
            Method::Recurrence => "recurrence",
        }
    }

    /// The default is left out of TOML, so that a quadratic design point's file (and its
    /// digest in golden sets) is what it was before methods existed.
    pub fn is_quadratic(&self) -> bool {
        *self == Method::Quadratic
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
