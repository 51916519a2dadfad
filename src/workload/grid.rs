//! `grid`: a ψ × len lattice, ψ from 0 to ψmax and len from 2 to Lmax, each evenly spaced, with
//! a seeded random orientation per span.

use super::{random_pair, SpanF64, Workload};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

#[derive(Clone, Debug)]
pub struct GridWorkload {
    pub seed: u64,
    /// About this many spans: a square lattice of ceil(sqrt(spans)) angles and lengths.
    pub spans: usize,
    pub max_angle_deg: f64,
    pub max_len: u32,
}

impl GridWorkload {
    fn sides(&self) -> (usize, usize) {
        let side = (self.spans as f64).sqrt().ceil().max(1.0) as usize;
        let lens = side.min((self.max_len - 1) as usize).max(1);
        (side, lens)
    }
}

impl Workload for GridWorkload {
    fn describe(&self) -> String {
        let (na, nl) = self.sides();
        format!(
            "grid: {na} angles in [0, {}] deg x {nl} lengths in [2, {}], seed {}",
            self.max_angle_deg, self.max_len, self.seed
        )
    }
    fn max_angle_deg(&self) -> f64 {
        self.max_angle_deg
    }
    fn max_len(&self) -> u32 {
        self.max_len
    }
    fn spans(&self) -> Vec<SpanF64> {
        self.stream().collect()
    }
    fn stream(&self) -> Box<dyn Iterator<Item = SpanF64> + Send + '_> {
        let (na, nl) = self.sides();
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        Box::new(
            (0..na)
                .flat_map(move |a| (0..nl).map(move |l| (a, l)))
                .map(move |(a, l)| {
                    let psi = if na > 1 {
                        self.max_angle_deg * a as f64 / (na - 1) as f64
                    } else {
                        self.max_angle_deg
                    };
                    let len = if nl > 1 {
                        2 + ((self.max_len - 2) as f64 * l as f64 / (nl - 1) as f64).round() as u32
                    } else {
                        self.max_len
                    };
                    let (n0, n1) = random_pair(&mut rng, psi);
                    SpanF64 {
                        nl: n0,
                        np: n1,
                        len,
                    }
                }),
        )
    }
    fn span_count(&self) -> Option<u64> {
        let (na, nl) = self.sides();
        Some((na * nl) as u64)
    }
}
