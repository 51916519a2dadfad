//! `random`: span angle uniform in [0, ψmax], random orientation, length uniform in [2, Lmax].

use super::{random_pair, Prng, SpanF64, Workload};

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
        // The pinned generator (prng.rs): the same spans on every platform, every run and every
        // release of the crates, drawn one after another (a stream of any length needs no memory).
        let mut rng = Prng::seed_from_u64(self.seed);
        Box::new((0..self.spans).map(move |_| {
            let psi = rng.f64_inclusive(0.0, self.max_angle_deg);
            let len = rng.u32_inclusive(2, self.max_len);
            let (nl, np) = random_pair(&mut rng, psi);
            SpanF64 { nl, np, len }
        }))
    }
    fn span_count(&self) -> Option<u64> {
        Some(self.spans as u64)
    }
}
