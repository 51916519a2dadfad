//! Designing h's polynomial for the unit (`spanshade fit-h`, and the fitted h methods
//! `minimaxN@DEG` of every command): the float minimax fit ([`remez`]), then the best
//! polynomial whose coefficients are words of `coef`, under the datapath's own Horner rounding
//! in `r` and `h` ([`lattice`]).
//!
//! A fitted method names what to fit, not coefficients: `minimax3@90` is "degree 3, minimax on
//! r ∈ [cos 90°, 1]", `minimax2@60+exact1` adds h(1) = 1/2. Its float coefficients (what the
//! float algorithm and the static bound use) are the Remez result, a pure function of the
//! name. Its **hardware** coefficients depend on the design point: [`crate::Datapath::new`]
//! runs the lattice search for the point's `coef`, `r`, `h` formats, rounding and overflow
//! modes (cached per such key), so a sweep over `--frac` gets, at every width, the best
//! coefficient words for that width. Where the search cannot run (a `coef` too narrow for the
//! coefficients, an `r` with no value in the interval, `exact1` where 1 or 1/2 is not
//! representable) the datapath rounds the float coefficients into `coef` to nearest-even, as
//! for any `poly:`, and counts their overflows.

pub mod lattice;
pub mod remez;

use std::fmt;
use std::str::FromStr;

/// The highest degree a fit (and a `poly:` h) may have.
pub const MAX_DEGREE: usize = 8;

/// What to fit: the degree, the interval r ∈ [cos ψmax, 1], and whether h(1) = 1/2 exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct FitSpec {
    pub degree: usize,
    pub angle_max_deg: f64,
    pub exact_at_1: bool,
}

/// Why a fit cannot be made. The messages name the quantity; commands add their flag.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    #[error("degree {0} cannot be fitted: the degree must be 1 to {MAX_DEGREE}")]
    Degree(i64),
    #[error(
        "angle {0} deg gives no interval to fit: r in [cos(psi_max), 1] needs 0 < psi_max < 180 \
         (at 0 it is the single point r = 1; at 180 h(-1) is infinite)"
    )]
    Angle(f64),
    #[error("the Remez exchange found no solution (a singular reference)")]
    NoSolution,
    #[error(
        "coef {fmt} is too narrow for the coefficients: c{index} = {value} does not fit its \
         range [{min}, {max}] (give coef more integer bits, e.g. s{wider}f{frac})"
    )]
    CoefTooNarrow {
        fmt: String,
        index: usize,
        value: f64,
        min: f64,
        max: f64,
        wider: u32,
        frac: i32,
    },
    #[error("r {fmt} has no value in [{lo}, 1]: give r more fraction bits")]
    NoPoints { fmt: String, lo: f64 },
    #[error("exact at 1 needs {0}")]
    ExactAt1(String),
    #[error("design point: {0}")]
    Design(String),
}

impl FitSpec {
    pub fn new(degree: usize, angle_max_deg: f64, exact_at_1: bool) -> Result<FitSpec, FitError> {
        if !(1..=MAX_DEGREE).contains(&degree) {
            return Err(FitError::Degree(degree as i64));
        }
        if !(angle_max_deg > 0.0 && angle_max_deg < 180.0) {
            return Err(FitError::Angle(angle_max_deg));
        }
        Ok(FitSpec {
            degree,
            angle_max_deg,
            exact_at_1,
        })
    }

    /// The low end of the interval, cos ψmax (snapped to a multiple of 1/2 within f64 noise,
    /// so that 90° gives exactly 0 and 60° exactly 1/2).
    pub fn r_lo(&self) -> f64 {
        let v = self.angle_max_deg.to_radians().cos();
        let s = (v * 2.0).round() / 2.0;
        if (v - s).abs() < 1e-15 {
            s
        } else {
            v
        }
    }

    /// The float minimax polynomial of this spec.
    pub fn minimax(&self) -> Result<remez::Minimax, FitError> {
        remez::minimax(self.degree, self.r_lo(), self.exact_at_1).ok_or(FitError::NoSolution)
    }
}

/// A fitted h method: the spec and its float minimax coefficients (ascending powers).
#[derive(Clone, Debug, PartialEq)]
pub struct FittedH {
    pub spec: FitSpec,
    pub coefficients: Vec<f64>,
}

impl FittedH {
    pub fn new(spec: FitSpec) -> Result<FittedH, FitError> {
        let m = spec.minimax()?;
        Ok(FittedH {
            spec,
            coefficients: m.coefficients,
        })
    }
}

/// `minimaxN@DEG[+exact1]` (`@DEG` may be left out: 90).
impl fmt::Display for FittedH {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "minimax{}@{}", self.spec.degree, self.spec.angle_max_deg)?;
        if self.spec.exact_at_1 {
            f.write_str("+exact1")?;
        }
        Ok(())
    }
}

/// Why a fitted method's name does not parse.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitNameError {
    #[error("`{0}` is not a fitted h method: expected minimaxN@DEG or minimaxN@DEG+exact1 (N = 1..8, 0 < DEG < 180), e.g. minimax3@90")]
    Syntax(String),
    #[error("`{0}`: {1}")]
    Fit(String, FitError),
}

impl FromStr for FittedH {
    type Err = FitNameError;
    fn from_str(s: &str) -> Result<FittedH, FitNameError> {
        let bad = || FitNameError::Syntax(s.to_string());
        let t = s.trim().to_ascii_lowercase();
        let rest = t.strip_prefix("minimax").ok_or_else(bad)?;
        let (rest, exact) = match rest.strip_suffix("+exact1") {
            Some(r) => (r, true),
            None => (rest, false),
        };
        let (deg, angle) = rest.split_once('@').unwrap_or((rest, "90"));
        let degree: usize = deg.parse().map_err(|_| bad())?;
        let angle: f64 = angle.parse().map_err(|_| bad())?;
        let spec =
            FitSpec::new(degree, angle, exact).map_err(|e| FitNameError::Fit(s.into(), e))?;
        FittedH::new(spec).map_err(|e| FitNameError::Fit(s.into(), e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_ones_say_why() {
        for name in ["minimax2@60", "minimax3@90+exact1", "minimax8@22.5"] {
            let f: FittedH = name.parse().unwrap();
            assert_eq!(f.to_string(), name);
            assert_eq!(f.to_string().parse::<FittedH>().unwrap(), f);
        }
        assert_eq!(
            "minimax3".parse::<FittedH>().unwrap().spec.angle_max_deg,
            90.0
        );
        for (bad, says) in [
            ("minimax0@90", "degree 0"),
            ("minimax9@90", "degree 9"),
            ("minimax2@0", "no interval"),
            ("minimax2@180", "no interval"),
            ("minimax2@x", "not a fitted"),
            ("maximin2@90", "not a fitted"),
        ] {
            let e = bad.parse::<FittedH>().unwrap_err().to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn the_interval_ends_are_exact_where_they_can_be() {
        assert_eq!(FitSpec::new(2, 90.0, false).unwrap().r_lo(), 0.0);
        assert_eq!(FitSpec::new(2, 60.0, false).unwrap().r_lo(), 0.5);
        assert_eq!(FitSpec::new(2, 120.0, false).unwrap().r_lo(), -0.5);
    }
}
