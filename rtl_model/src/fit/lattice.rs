//! The best coefficient words near the rounded minimax (in the spirit of Sollya's
//! `fpminimax`), judged by the datapath itself: every candidate is evaluated with
//! [`Datapath::horner_h`], the setup stage's own Horner steps with their rounding into `h`, at
//! every `r` word of the interval, against the ideal h of that word. The reported error is
//! therefore what the datapath computes, not a float estimate.
//!
//! The search (deterministic; the same key gives the same words on any thread):
//! 1. **rounded**: each float coefficient to nearest-even in `coef`, as the datapath rounds a
//!    `poly:` (a coefficient that overflows `coef`: [`FitError::CoefTooNarrow`]);
//! 2. **box rounds**: every offset in `[-K, K]` per free coefficient around the current best
//!    (K the largest of 1..=3 with `(2K+1)^dims <= BOX_BUDGET`), re-centred on the best
//!    while it improves (at most [`ROUNDS`] rounds), every word within [`MAX_OFFSET`] LSBs of
//!    the rounded one. A candidate is dropped at the first r whose error reaches the best so
//!    far; r values that were worst for the best are tried first, so most fall at once.
//!    With `exact1`, c0 is not free: `c0 = 1/2 - (c1 + .. + cn)` in `coef` words, and a
//!    candidate counts only if the datapath's h at r = 1 is exactly 1/2.
//!
//! The search scores candidates on at most [`SEARCH_POINTS`] r words (all of them when the
//! interval has fewer, else an even stride plus the ends); the result and the rounded
//! coefficients are then measured on at most [`FINAL_POINTS`] (all of them for r up to 21
//! fraction bits on [0, 1]), and where the search's subset misled it, the rounded words are
//! kept: the lattice result is never worse than rounding.

use super::remez::h_ideal;
use super::{FitError, FitSpec, FittedH};
use crate::config::{DatapathConfig, HMethod, RegId};
use crate::fixed_point::{pow2, Format, Fx, OverflowMode, Rounding};
use crate::Datapath;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// No coefficient word moves further than this from its rounded value (so a fitted h's words
/// stay within `MAX_OFFSET + 1/2` LSBs of its float coefficients).
pub const MAX_OFFSET: i128 = 8;
const BOX_BUDGET: usize = 4_000;
pub const ROUNDS: usize = 4;
pub const SEARCH_POINTS: usize = 1 << 16;
pub const FINAL_POINTS: usize = 1 << 22;
/// r values tried first (the best candidate's worst ones).
const HOT: usize = 64;

/// Coefficient words measured on the r grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    /// Raw words in `coef`, ascending powers.
    pub raw: Vec<i128>,
    /// max |h_datapath(r) - h(r)| over the r words measured.
    pub max_err: f64,
    /// The r where it is largest.
    pub worst_r: f64,
    /// r words at which a Horner step overflowed h.
    pub h_overflows: u64,
    /// Whether the datapath's h(1) is exactly 1/2 (false where 1 is outside the r grid).
    pub exact_at_1: bool,
}

/// The search's result.
#[derive(Clone, Debug, PartialEq)]
pub struct LatticeFit {
    pub rounded: Measured,
    pub lattice: Measured,
    /// Candidates scored (beyond the rounded one).
    pub candidates: u64,
    /// Box rounds run.
    pub rounds: usize,
    /// The box half-width K.
    pub k: i128,
    /// r words in the interval, and how many the final measurement used.
    pub r_words: u64,
    pub r_measured: u64,
}

/// The r words of [lo, 1] in r's format (every `stride`-th, and the last) with their ideal h.
struct RGrid {
    r: Vec<i128>,
    ideal: Vec<f64>,
    r_lsb: f64,
    h_lsb: f64,
    words: u64,
}

impl RGrid {
    fn new(cfg: &DatapathConfig, lo: f64, cap: usize) -> Result<RGrid, FitError> {
        let rf = cfg.formats[RegId::R];
        let scale = pow2(rf.frac());
        let first = ((lo * scale) - 1e-9).ceil().max(rf.min_raw() as f64) as i128;
        let last = (scale + 1e-9).floor().min(rf.max_raw() as f64) as i128;
        if first > last {
            return Err(FitError::NoPoints {
                fmt: rf.to_string(),
                lo,
            });
        }
        let words = (last - first + 1) as u64;
        let stride = words.div_ceil(cap as u64).max(1) as i128;
        let mut r: Vec<i128> = (0..)
            .map(|i| first + i * stride)
            .take_while(|&x| x <= last)
            .collect();
        if *r.last().expect("first <= last") != last {
            r.push(last);
        }
        let r_lsb = rf.lsb();
        let ideal = r.iter().map(|&x| h_ideal(x as f64 * r_lsb)).collect();
        Ok(RGrid {
            r,
            ideal,
            r_lsb,
            h_lsb: cfg.formats[RegId::H].lsb(),
            words,
        })
    }

    /// The error at point `i`, infinite where h overflowed.
    #[inline]
    fn err(&self, dp: &Datapath, c: &[i128], i: usize) -> f64 {
        let (h, o) = dp.horner_h(c, self.r[i]);
        if o {
            return f64::INFINITY;
        }
        (h as f64 * self.h_lsb - self.ideal[i]).abs()
    }

    /// max error if it stays below `bound`, else `None`. The hot points go first; a point
    /// that rejects a candidate moves to the front of them (the next candidates, neighbours
    /// of this one, mostly fail there too).
    fn score(&self, dp: &Datapath, c: &[i128], hot: &mut Vec<usize>, bound: f64) -> Option<f64> {
        for j in 0..hot.len() {
            if self.err(dp, c, hot[j]) >= bound {
                let i = hot.remove(j);
                hot.insert(0, i);
                return None;
            }
        }
        let mut m = 0.0f64;
        for i in 0..self.r.len() {
            let e = self.err(dp, c, i);
            if e >= bound {
                hot.insert(0, i);
                hot.truncate(HOT);
                return None;
            }
            m = m.max(e);
        }
        Some(m)
    }

    /// The `HOT` points of largest error of `c` (ties by position).
    fn worst(&self, dp: &Datapath, c: &[i128]) -> Vec<usize> {
        let mut e: Vec<(f64, usize)> = (0..self.r.len()).map(|i| (self.err(dp, c, i), i)).collect();
        e.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        e.into_iter().take(HOT).map(|(_, i)| i).collect()
    }

    /// The full measurement of `c` (overflowed values counted, their error included).
    fn measure(&self, dp: &Datapath, c: &[i128], one: Option<&One>) -> Measured {
        let (mut max_err, mut worst_r, mut h_overflows) = (0.0f64, 0.0, 0);
        for (i, &r) in self.r.iter().enumerate() {
            let (h, o) = dp.horner_h(c, r);
            h_overflows += o as u64;
            let e = (h as f64 * self.h_lsb - self.ideal[i]).abs();
            if e > max_err {
                max_err = e;
                worst_r = r as f64 * self.r_lsb;
            }
        }
        let exact_at_1 = match one {
            Some(one) => one.holds(dp, c),
            None => One::words(dp).is_some_and(|one| one.holds(dp, c)),
        };
        Measured {
            raw: c.to_vec(),
            max_err,
            worst_r,
            h_overflows,
            exact_at_1,
        }
    }
}

/// The words of 1 in r, 1/2 in h and 1/2 in coef.
struct One {
    r: i128,
    h: i128,
    coef: i128,
}

impl One {
    fn words(dp: &Datapath) -> Option<One> {
        let word = |reg: RegId, v: f64| -> Option<i128> {
            let f = dp.format(reg);
            let (x, o) = Fx::from_f64(v, f, OverflowMode::Sat).ok()?;
            (!o && x.to_f64() == v).then(|| x.raw())
        };
        Some(One {
            r: word(RegId::R, 1.0)?,
            h: word(RegId::H, 0.5)?,
            coef: word(RegId::Coef, 0.5)?,
        })
    }

    fn holds(&self, dp: &Datapath, c: &[i128]) -> bool {
        dp.horner_h(c, self.r) == (self.h, false)
    }
}

fn too_narrow(f: Format, index: usize, value: f64) -> FitError {
    let need = value.abs().max(f.lsb()).log2().floor() as i32 + 2; // magnitude bits + sign
    FitError::CoefTooNarrow {
        fmt: f.to_string(),
        index,
        value,
        min: f.min_value(),
        max: f.max_value(),
        wider: (f.frac() + need).max(f.width() as i32 + 1) as u32,
        frac: f.frac(),
    }
}

/// The evaluator: this design point with a placeholder polynomial of the fit's degree.
fn evaluator(cfg: &DatapathConfig, degree: usize) -> Result<Datapath, FitError> {
    let probe = DatapathConfig {
        h: HMethod::Poly(vec![0.0; degree + 1]),
        ..cfg.clone()
    };
    Datapath::new(probe).map_err(|e| FitError::Design(e.to_string()))
}

/// Round `c` into `coef` as the datapath does (nearest-even); an overflow is an error.
pub fn round_words(c: &[f64], cfg: &DatapathConfig) -> Result<Vec<i128>, FitError> {
    let f = cfg.formats[RegId::Coef];
    c.iter()
        .enumerate()
        .map(|(i, &v)| match Fx::from_f64(v, f, cfg.overflow) {
            Ok((x, false)) => Ok(x.raw()),
            _ => Err(too_narrow(f, i, v)),
        })
        .collect()
}

/// Measure coefficient words (e.g. a paper polynomial rounded into `coef`) on the interval of
/// `spec`, as [`search`] measures its results.
pub fn measure(spec: &FitSpec, raw: &[i128], cfg: &DatapathConfig) -> Result<Measured, FitError> {
    let dp = evaluator(cfg, raw.len() - 1)?;
    let grid = RGrid::new(cfg, spec.r_lo(), FINAL_POINTS)?;
    Ok(grid.measure(&dp, raw, None))
}

/// Every offset vector in `[-k, k]^dims`, in lexicographic order.
fn offsets(dims: usize, k: i128) -> impl Iterator<Item = Vec<i128>> {
    let side = (2 * k + 1) as usize;
    let total = side.pow(dims as u32);
    (0..total).map(move |mut n| {
        let mut v = vec![0; dims];
        for d in v.iter_mut().rev() {
            *d = (n % side) as i128 - k;
            n /= side;
        }
        v
    })
}

/// The lattice search for the float coefficients `float` of `spec` at design point `cfg`.
pub fn search(spec: &FitSpec, float: &[f64], cfg: &DatapathConfig) -> Result<LatticeFit, FitError> {
    let n = spec.degree;
    let fmt = cfg.formats[RegId::Coef];
    let rounded = round_words(float, cfg)?;
    let dp = evaluator(cfg, n)?;
    let full = RGrid::new(cfg, spec.r_lo(), FINAL_POINTS)?;
    let grid = RGrid::new(cfg, spec.r_lo(), SEARCH_POINTS)?;
    let one = if spec.exact_at_1 {
        Some(One::words(&dp).ok_or_else(|| {
            FitError::ExactAt1(format!(
                "r ({}) to hold 1 and h ({}) and coef ({fmt}) to hold 1/2",
                dp.format(RegId::R),
                dp.format(RegId::H)
            ))
        })?)
    } else {
        None
    };
    let constrain = |c: &mut [i128]| {
        if let Some(one) = &one {
            c[0] = one.coef - c[1..].iter().sum::<i128>();
        }
    };
    let admissible = |c: &[i128]| {
        c.iter().zip(&rounded).all(|(&x, &r0)| {
            (x - r0).abs() <= MAX_OFFSET && (fmt.min_raw()..=fmt.max_raw()).contains(&x)
        }) && one.as_ref().is_none_or(|o| o.holds(&dp, c))
    };
    let free: Vec<usize> = if spec.exact_at_1 {
        (1..=n).collect()
    } else {
        (0..=n).collect()
    };
    let k = (1..=3i128)
        .rev()
        .find(|&k| ((2 * k + 1) as usize).pow(free.len() as u32) <= BOX_BUDGET)
        .unwrap_or(1);
    let mut best = rounded.clone();
    constrain(&mut best);
    let mut hot: Vec<usize> = Vec::new();
    let mut best_err = if admissible(&best) {
        grid.score(&dp, &best, &mut hot, f64::INFINITY)
            .unwrap_or(f64::INFINITY)
    } else {
        f64::INFINITY
    };
    if best_err.is_finite() {
        hot = grid.worst(&dp, &best);
    }
    let (mut candidates, mut rounds) = (0u64, 0);
    let mut cand = vec![0i128; n + 1];
    for _ in 0..ROUNDS {
        rounds += 1;
        let centre = best.clone();
        let mut improved = false;
        for off in offsets(free.len(), k) {
            if off.iter().all(|&d| d == 0) {
                continue;
            }
            cand.copy_from_slice(&centre);
            for (&i, d) in free.iter().zip(&off) {
                cand[i] += d;
            }
            constrain(&mut cand);
            if !admissible(&cand) {
                continue;
            }
            candidates += 1;
            if let Some(e) = grid.score(&dp, &cand, &mut hot, best_err) {
                best.copy_from_slice(&cand);
                best_err = e;
                hot = grid.worst(&dp, &best);
                improved = true;
            }
        }
        if !improved {
            break;
        }
    }
    if !best_err.is_finite() {
        return Err(FitError::ExactAt1(format!(
            "coefficient words within {MAX_OFFSET} LSBs of the rounded ones whose Horner \
             steps give h(1) = 1/2 exactly in h {}; none do (give h at least coef's fraction bits)",
            dp.format(RegId::H)
        )));
    }
    let rounded_m = full.measure(&dp, &rounded, one.as_ref());
    let mut lattice_m = full.measure(&dp, &best, one.as_ref());
    let rounded_ok = rounded_m.h_overflows == 0 && (one.is_none() || rounded_m.exact_at_1);
    if rounded_ok && lattice_m.max_err > rounded_m.max_err {
        lattice_m = rounded_m.clone();
    }
    Ok(LatticeFit {
        rounded: rounded_m,
        lattice: lattice_m,
        candidates,
        rounds,
        k,
        r_words: full.words,
        r_measured: full.r.len() as u64,
    })
}

/// The largest distance between a polynomial h's coefficient words at `cfg` and its float
/// coefficients (what the static error bound must allow for): at most half an LSB of `coef`
/// for a rounded polynomial, the measured distance for a fitted one. `None` for `exact` h.
pub fn coef_word_error(cfg: &DatapathConfig) -> Option<f64> {
    let c = cfg.h.coefficients()?;
    let lsb = cfg.formats[RegId::Coef].lsb();
    let words = match &cfg.h {
        HMethod::Fitted(f) => coefficient_words(f, cfg).ok(),
        _ => None,
    };
    Some(match words {
        Some(w) => w
            .iter()
            .zip(c)
            .map(|(&w, &c)| (w as f64 * lsb - c).abs())
            .fold(0.0, f64::max),
        None => lsb / 2.0,
    })
}

/// What the lattice search depends on: the fit, and the formats and modes of the h steps.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct Key {
    degree: usize,
    angle_bits: u64,
    exact_at_1: bool,
    coef: Format,
    r: Format,
    h: Format,
    rounding: Rounding,
    overflow: OverflowMode,
}

type Cache = Mutex<HashMap<Key, Result<Arc<[i128]>, FitError>>>;
static CACHE: OnceLock<Cache> = OnceLock::new();

/// The hardware coefficient words of a fitted h at design point `cfg` (the lattice result),
/// computed once per [`Key`] in this process. Pure: a cache hit and a miss give the same words.
pub fn coefficient_words(h: &FittedH, cfg: &DatapathConfig) -> Result<Arc<[i128]>, FitError> {
    let f = &cfg.formats;
    let key = Key {
        degree: h.spec.degree,
        angle_bits: h.spec.angle_max_deg.to_bits(),
        exact_at_1: h.spec.exact_at_1,
        coef: f[RegId::Coef],
        r: f[RegId::R],
        h: f[RegId::H],
        rounding: cfg.rounding,
        overflow: cfg.overflow,
    };
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(hit) = cache.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
        return hit.clone();
    }
    // computed outside the lock: two threads may both compute a key, with the same result
    let words = search(&h.spec, &h.coefficients, cfg).map(|fit| Arc::from(fit.lattice.raw));
    cache
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(key, words.clone());
    words
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{CHEB2, CHEB3};
    use crate::datapath::{SetupRegs, SpanInput};

    fn cfg_with(over: &[&str]) -> DatapathConfig {
        let mut c = DatapathConfig::default();
        for o in over {
            c.apply_override(o).unwrap();
        }
        c
    }

    fn fit(n: usize, deg: f64, x1: bool, cfg: &DatapathConfig) -> Result<LatticeFit, FitError> {
        let spec = FitSpec::new(n, deg, x1).unwrap();
        let f = FittedH::new(spec.clone()).unwrap();
        search(&spec, &f.coefficients, cfg)
    }

    #[test]
    fn the_lattice_is_never_worse_than_rounding_under_the_model() {
        let mut strictly_better = 0;
        for over in [vec![], vec!["coef=s10f8"], vec!["coef=s12f10", "h=s12f10"]] {
            let cfg = cfg_with(&over);
            for (n, deg) in [(1, 90.0), (2, 90.0), (3, 90.0), (2, 60.0), (3, 45.0)] {
                let r = fit(n, deg, false, &cfg).unwrap();
                assert!(
                    r.lattice.max_err <= r.rounded.max_err,
                    "{over:?} {n} {deg}: {r:?}"
                );
                assert_eq!(r.lattice.h_overflows, 0);
                strictly_better += (r.lattice.max_err < r.rounded.max_err) as u32;
                // every word stays within MAX_OFFSET of its rounded value
                assert!(r
                    .lattice
                    .raw
                    .iter()
                    .zip(&r.rounded.raw)
                    .all(|(a, b)| (a - b).abs() <= MAX_OFFSET));
            }
        }
        assert!(strictly_better >= 5, "{strictly_better}");
        // with coarse coefficients the search matters most: degree 3, coef s10f8
        let r = fit(3, 90.0, false, &cfg_with(&["coef=s10f8"])).unwrap();
        assert!(r.lattice.max_err < 0.2 * r.rounded.max_err, "{r:?}");
    }

    #[test]
    fn fitted_degrees_two_and_three_beat_the_papers_claims_at_the_default_formats() {
        let cfg = DatapathConfig::default();
        let spec = |n| FitSpec::new(n, 90.0, false).unwrap();
        let two = fit(2, 90.0, false, &cfg).unwrap();
        let three = fit(3, 90.0, false, &cfg).unwrap();
        // the paper: cheb2 <= 0.002, cheb3 <= 0.00038 on r in [0, 1]
        assert!(two.lattice.max_err < 0.002, "{}", two.lattice.max_err);
        assert!(three.lattice.max_err < 0.00038, "{}", three.lattice.max_err);
        // the rounded minimax of degree 3 alone does not: the search is what gets it there
        assert!(three.rounded.max_err > 0.00038, "{}", three.rounded.max_err);
        // the paper's own polynomials, in the same datapath, miss their claims
        let paper2 = measure(&spec(2), &round_words(&CHEB2, &cfg).unwrap(), &cfg).unwrap();
        let paper3 = measure(&spec(3), &round_words(&CHEB3, &cfg).unwrap(), &cfg).unwrap();
        assert!(
            paper2.max_err > 0.002 && paper3.max_err > 0.00038,
            "{paper2:?} {paper3:?}"
        );
        assert!(two.lattice.max_err < paper2.max_err && three.lattice.max_err < paper3.max_err);
        // all of r's 2^14 + 1 words of [0, 1] were measured
        assert_eq!((three.r_words, three.r_measured), (16385, 16385));
    }

    #[test]
    fn exact_at_one_holds_in_the_datapath() {
        let cfg = DatapathConfig {
            h: "minimax3@90+exact1".parse().unwrap(),
            ..DatapathConfig::default()
        };
        let r = fit(3, 90.0, true, &cfg).unwrap();
        assert!(r.lattice.exact_at_1);
        // parallel normals: r = 1, h = 1/2 exactly (2^13 in s16f14)
        let dp = Datapath::new(cfg).unwrap();
        assert_eq!(dp.coefficients().0, &r.lattice.raw[..]);
        let span = dp
            .span_from_f64([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], 4)
            .unwrap();
        let mut s = SetupRegs::accept(&span, 0);
        for k in 0..dp.schedule().len() {
            dp.setup_step(k, &mut s);
        }
        assert_eq!((s.r, s.h), (1 << 14, 1 << 13));
    }

    #[test]
    fn the_datapath_runs_the_searched_words_and_its_h_steps_are_horner_h() {
        let cfg = DatapathConfig {
            h: "minimax2@60".parse().unwrap(),
            ..cfg_with(&["coef=s10f8"])
        };
        let r = fit(2, 60.0, false, &cfg).unwrap();
        let dp = Datapath::new(cfg.clone()).unwrap();
        assert_eq!(dp.coefficients(), (&r.lattice.raw[..], 0));
        // a cache hit gives the same words
        let HMethod::Fitted(f) = &cfg.h else {
            panic!("a fitted h")
        };
        let again = coefficient_words(f, &cfg).unwrap();
        assert_eq!(&again[..], &r.lattice.raw[..]);
        for (nl, np) in [
            ([1.0, 0.0, 0.0], [0.6, 0.8, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, 0.8, 0.6]),
        ] {
            let span: SpanInput = dp.span_from_f64(nl, np, 5).unwrap();
            let mut s = SetupRegs::accept(&span, 0);
            for k in 0..dp.schedule().len() {
                dp.setup_step(k, &mut s);
            }
            assert_eq!(dp.horner_h(dp.coefficients().0, s.r), (s.h, false));
        }
        // the batch driver's fast setup paths run a fitted h as the poly of its words
        let lsb = cfg.formats[RegId::Coef].lsb();
        let poly = Datapath::new(DatapathConfig {
            h: HMethod::Poly(r.lattice.raw.iter().map(|&w| w as f64 * lsb).collect()),
            ..cfg.clone()
        })
        .unwrap();
        let span = dp
            .span_from_f64([1.0, 0.0, 0.0], [0.6, 0.8, 0.0], 40)
            .unwrap();
        let (mut a, mut b) = (Vec::new(), Vec::new());
        assert_eq!(dp.run_span(&span, &mut a), poly.run_span(&span, &mut b));
        assert_eq!(a, b);
    }

    #[test]
    fn a_coef_too_narrow_is_an_error_and_the_datapath_then_counts_its_overflows() {
        // at 150 deg the coefficients pass 1: s15f14 holds [-1, 1)
        let e = fit(8, 150.0, false, &DatapathConfig::default()).unwrap_err();
        assert!(matches!(e, FitError::CoefTooNarrow { .. }), "{e}");
        assert!(e.to_string().contains("coef s15f14 is too narrow"), "{e}");
        let e = fit(2, 90.0, false, &cfg_with(&["coef=u15f14"])).unwrap_err();
        assert!(e.to_string().contains("c1 = -0.3"), "{e}");
        let cfg = DatapathConfig {
            h: "minimax8@150".parse().unwrap(),
            ..DatapathConfig::default()
        };
        let dp = Datapath::new(cfg).unwrap();
        assert!(dp.coefficients().1 > 0);
    }
}
