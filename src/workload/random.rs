//! `random`: span angle uniform in [0, ψmax], random orientation, length uniform in [2, Lmax].

use super::{random_pair, SpanF64, Workload};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[derive(Clone, Debug)]
pub struct RandomWorkload {
    pub seed: u64,
    pub spans: usize,
    pub max_angle_deg: f64,
    pub max_len: u32,
}

impl Workload for RandomWorkload {
    fn describe(&self) -> String {
        format!(
            "random: {} spans, psi uniform in [0, {}] deg, len uniform in [2, {}], seed {}",
            self.spans, self.max_angle_deg, self.max_len, self.seed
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
        // ChaCha8 with a u64 seed: the same spans on every platform and every run, drawn one
        // after another from one generator (so a stream of any length needs no memory).
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        Box::new((0..self.spans).map(move |_| {
            let psi = rng.gen_range(0.0..=self.max_angle_deg);
            let len = rng.gen_range(2..=self.max_len);
            let (nl, np) = random_pair(&mut rng, psi);
            SpanF64 { nl, np, len }
        }))
    }
    fn span_count(&self) -> Option<u64> {
        Some(self.spans as u64)
    }
}
