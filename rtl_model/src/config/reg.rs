//! The datapath's registers, by name: what `--fmt REG=FMT` and `--vary REG.width=..` refer to.
//! The registers themselves are declared in [`super::registers`].

use super::registers::{RegId, NAMES};
use std::fmt;
use std::str::FromStr;

impl fmt::Display for RegId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown register `{0}`: expected one of {names}", names = NAMES.join(", "))]
pub struct UnknownRegister(pub String);

impl FromStr for RegId {
    type Err = UnknownRegister;
    /// Names are matched ignoring case (`w` is `W`).
    fn from_str(s: &str) -> Result<Self, UnknownRegister> {
        let t = s.trim();
        RegId::ALL
            .into_iter()
            .find(|r| r.name().eq_ignore_ascii_case(t))
            .ok_or_else(|| UnknownRegister(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_the_error_lists_them_all() {
        for r in RegId::ALL {
            assert_eq!(r.name().parse::<RegId>(), Ok(r));
            assert_eq!(r.name().to_uppercase().parse::<RegId>(), Ok(r));
        }
        let e = "Z".parse::<RegId>().unwrap_err().to_string();
        assert_eq!(
            e,
            "unknown register `Z`: expected one of in, r, h, coef, S, G, P, Q, dt, W, D, N, t, A, \
             rs_x, rs_y0, rs_y2, rs_xy2, rs_y, sin2, V, isin, sinp, cx, cy, cz, th, cos, sin, k, \
             Dl, N1, L, Rn, ny_x, ny_y0, ny_y2, ny_xy2, ny_y, ny"
        );
    }
}
