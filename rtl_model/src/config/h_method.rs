//! How the setup stage gets h = 1/sqrt(2(1 + r)): the ideal value, or a polynomial in r.

use crate::fit::{FittedH, MAX_DEGREE};
use crate::units::rsqrt::{Rsqrt, ITERS_RANGE, SEED_BITS_RANGE};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The paper's 2nd-order Chebyshev fit on r ∈ [0, 1], ascending powers (c0, c1, c2).
pub const CHEB2: [f64; 3] = [0.705, -0.306, 0.103];
/// The paper's 3rd-order Chebyshev fit on r ∈ [0, 1], ascending powers (c0 .. c3).
pub const CHEB3: [f64; 4] = [0.707, -0.341, 0.193, -0.059];

/// The h method. Text forms: `exact`, `cheb2`, `cheb3`, `poly:c0,c1,...` (ascending powers), or
/// `rsqrt:S,I` (the modelled reciprocal square root unit), or a fitted
/// `minimaxN@DEG[+exact1]` (see [`crate::fit`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum HMethod {
    /// The ideal 1/sqrt(2(1 + r)) of the quantized r, quantized into h's format.
    Exact,
    Cheb2,
    Cheb3,
    /// User coefficients, ascending powers of r (for example a minimax fit).
    Poly(Vec<f64>),
    /// 1/sqrt(2(1 + r)) by the rsqrt unit (`crate::units::rsqrt`): a seed ROM of `seed_bits`
    /// address bits, then `iters` Newton–Raphson steps.
    Rsqrt {
        seed_bits: u32,
        iters: u32,
    },
    /// A minimax fit made for the design point: float coefficients here, coefficient words
    /// from the lattice search for the point's formats ([`crate::fit::lattice`]).
    Fitted(FittedH),
}

/// Coefficients a polynomial h may have (degree 1 ..= [`MAX_DEGREE`]).
pub const POLY_LEN: std::ops::RangeInclusive<usize> = 2..=MAX_DEGREE + 1;

impl HMethod {
    /// The polynomial's coefficients in ascending powers, or `None` for `exact`.
    pub fn coefficients(&self) -> Option<&[f64]> {
        match self {
            HMethod::Exact => None,
            HMethod::Cheb2 => Some(&CHEB2),
            HMethod::Cheb3 => Some(&CHEB3),
            HMethod::Poly(c) => Some(c),
            HMethod::Fitted(f) => Some(&f.coefficients),
            HMethod::Rsqrt { .. } => None,
        }
    }

    /// The rsqrt unit's parameters, for `rsqrt:S,I`.
    pub fn rsqrt(&self) -> Option<Rsqrt> {
        match *self {
            HMethod::Rsqrt { seed_bits, iters } => Some(Rsqrt { seed_bits, iters }),
            _ => None,
        }
    }

    /// Clocks the setup stage spends on h: one per Horner step; `exact` takes one; the rsqrt
    /// unit one for its seed and one per Newton step.
    pub fn steps(&self) -> usize {
        if let Some(u) = self.rsqrt() {
            return 1 + u.iters as usize;
        }
        self.coefficients().map_or(1, |c| c.len() - 1).max(1)
    }

    /// h of r in f64: the float algorithm's h.
    pub fn eval_f64(&self, r: f64) -> f64 {
        if let Some(u) = self.rsqrt() {
            return u.eval_f64(2.0 * (1.0 + r));
        }
        match self.coefficients() {
            None => 1.0 / (2.0 * (1.0 + r)).sqrt(),
            Some(c) => c.iter().rev().fold(0.0, |acc, &ck| acc * r + ck),
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HMethodError {
    #[error(
        "unknown h method `{0}`: expected exact, cheb2, cheb3, poly:c0,c1,... (ascending powers), \
         minimaxN@DEG[+exact1] or rsqrt:SEED_BITS,ITERS"
    )]
    Unknown(String),
    #[error(
        "h method `{0}`: rsqrt takes SEED_BITS,ITERS, seed bits {s0} to {s1} and Newton steps \
         {i0} to {i1} (e.g. rsqrt:6,1)",
        s0 = SEED_BITS_RANGE.start(), s1 = SEED_BITS_RANGE.end(),
        i0 = ITERS_RANGE.start(), i1 = ITERS_RANGE.end()
    )]
    BadRsqrt(String),
    #[error("h method `{0}`: a polynomial needs 2 to 9 finite coefficients (degree 1 to 8)")]
    BadPoly(String),
    #[error("h method {0}")]
    Fit(String),
}

impl FromStr for HMethod {
    type Err = HMethodError;
    fn from_str(s: &str) -> Result<Self, HMethodError> {
        let t = s.trim();
        match t.to_ascii_lowercase().as_str() {
            "exact" => return Ok(HMethod::Exact),
            "cheb2" => return Ok(HMethod::Cheb2),
            "cheb3" => return Ok(HMethod::Cheb3),
            l if l.starts_with("minimax") => {
                return t
                    .parse::<FittedH>()
                    .map(HMethod::Fitted)
                    .map_err(|e| HMethodError::Fit(e.to_string()))
            }
            _ => {}
        }
        if let Some(args) = t.strip_prefix("rsqrt:") {
            let u: Rsqrt = args
                .parse()
                .map_err(|_| HMethodError::BadRsqrt(s.to_string()))?;
            return Ok(HMethod::Rsqrt {
                seed_bits: u.seed_bits,
                iters: u.iters,
            });
        }
        let Some(list) = t.strip_prefix("poly:") else {
            return Err(HMethodError::Unknown(s.to_string()));
        };
        let coeffs: Result<Vec<f64>, _> =
            list.split(',').map(|c| c.trim().parse::<f64>()).collect();
        match coeffs {
            Ok(c) if POLY_LEN.contains(&c.len()) && c.iter().all(|v| v.is_finite()) => {
                Ok(HMethod::Poly(c))
            }
            _ => Err(HMethodError::BadPoly(s.to_string())),
        }
    }
}

impl fmt::Display for HMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HMethod::Exact => f.write_str("exact"),
            HMethod::Cheb2 => f.write_str("cheb2"),
            HMethod::Cheb3 => f.write_str("cheb3"),
            HMethod::Poly(c) => {
                let list: Vec<String> = c.iter().map(|v| v.to_string()).collect();
                write!(f, "poly:{}", list.join(","))
            }
            HMethod::Fitted(fit) => write!(f, "{fit}"),
            HMethod::Rsqrt { seed_bits, iters } => write!(f, "rsqrt:{seed_bits},{iters}"),
        }
    }
}

impl TryFrom<String> for HMethod {
    type Error = HMethodError;
    fn try_from(s: String) -> Result<Self, HMethodError> {
        s.parse()
    }
}

impl From<HMethod> for String {
    fn from(h: HMethod) -> String {
        h.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_forms_round_trip() {
        for h in [
            HMethod::Exact,
            HMethod::Cheb2,
            HMethod::Cheb3,
            HMethod::Poly(vec![0.7, -0.3, 0.1]),
            HMethod::Rsqrt {
                seed_bits: 6,
                iters: 1,
            },
        ] {
            assert_eq!(h.to_string().parse::<HMethod>().unwrap(), h);
        }
        let fitted: HMethod = "minimax3@60+exact1".parse().unwrap();
        assert_eq!(fitted.to_string().parse::<HMethod>().unwrap(), fitted);
        assert_eq!(fitted.steps(), 3);
        assert!("minimax9@60"
            .parse::<HMethod>()
            .unwrap_err()
            .to_string()
            .contains("degree 9"));
        assert!("poly:1,2,3,4,5,6,7,8,9".parse::<HMethod>().is_ok());
        assert!("poly:1,2,3,4,5,6,7,8,9,10".parse::<HMethod>().is_err());
        assert!("cheb4".parse::<HMethod>().is_err());
        assert!("poly:1".parse::<HMethod>().is_err());
        assert!("poly:1,x".parse::<HMethod>().is_err());
        for bad in [
            "rsqrt:",
            "rsqrt:6",
            "rsqrt:1,1",
            "rsqrt:13,1",
            "rsqrt:6,5",
            "rsqrt:6,x",
        ] {
            let e = bad.parse::<HMethod>().unwrap_err();
            assert!(matches!(e, HMethodError::BadRsqrt(_)), "{bad}");
            assert!(e.to_string().contains("seed bits 2 to 12"), "{e}");
        }
        assert_eq!(
            " rsqrt: 8 , 2".parse::<HMethod>().unwrap().rsqrt(),
            Some(Rsqrt {
                seed_bits: 8,
                iters: 2
            })
        );
        assert_eq!("rsqrt:6,0".parse::<HMethod>().unwrap().steps(), 1);
        assert_eq!("rsqrt:6,3".parse::<HMethod>().unwrap().steps(), 4);
    }

    #[test]
    fn polynomials_are_close_to_h_at_their_ends() {
        assert!((HMethod::Cheb3.eval_f64(1.0) - 0.5).abs() < 1e-3);
        assert!((HMethod::Cheb2.eval_f64(0.0) - 0.5f64.sqrt()).abs() < 3e-3);
        assert_eq!(HMethod::Exact.eval_f64(1.0), 0.5);
        let rs = HMethod::Rsqrt {
            seed_bits: 8,
            iters: 2,
        };
        for r in [-0.4, 0.0, 0.3, 0.99, 1.0] {
            assert!(
                (rs.eval_f64(r) - HMethod::Exact.eval_f64(r)).abs() < 1e-9,
                "{r}"
            );
        }
    }
}
