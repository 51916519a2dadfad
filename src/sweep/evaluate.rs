//! Running a design point (or the float algorithm) over a prepared workload, and its error
//! statistics against slerp.

use crate::metrics::PixelError;
use crate::reference::{Coefficients, V3};
use crate::workload::{Prepared, SpanF64};
use rayon::prelude::*;
use rtl_model::config::{HMethod, IterMethod, RegId};
use rtl_model::datapath::SpanOverflow;
use rtl_model::Datapath;

/// Spans per parallel work item. Fixed, so that the order of every floating-point sum (within a
/// chunk, then chunk by chunk) is the same at any thread count.
const CHUNK: usize = 32;

/// Error statistics of one design point over a workload.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    pub max_err_vec: f64,
    pub mean_err_vec: f64,
    pub rms_err_vec: f64,
    pub p999_err_vec: f64,
    pub max_err_ang_deg: f64,
    pub max_err_len: f64,
    pub pixels: u64,
    pub overflow: SpanOverflow,
}

impl Stats {
    pub fn max_err_lsb8(&self) -> f64 {
        255.0 * self.max_err_vec
    }
}

#[derive(Default)]
struct Partial {
    errs: Vec<f64>,
    sum: f64,
    sumsq: f64,
    max_ang: f64,
    max_len: f64,
    overflow: SpanOverflow,
}

impl Partial {
    fn add(&mut self, e: PixelError) {
        self.errs.push(e.vec);
        self.sum += e.vec;
        self.sumsq += e.vec * e.vec;
        self.max_ang = self.max_ang.max(e.ang_deg);
        self.max_len = self.max_len.max(e.len);
    }
}

fn finish(parts: Vec<Partial>) -> Stats {
    let mut all = Vec::with_capacity(parts.iter().map(|p| p.errs.len()).sum());
    let (mut sum, mut sumsq, mut max_ang, mut max_len) = (0.0, 0.0, 0.0f64, 0.0f64);
    let mut overflow = SpanOverflow::default();
    for p in parts {
        all.extend_from_slice(&p.errs);
        sum += p.sum;
        sumsq += p.sumsq;
        max_ang = max_ang.max(p.max_ang);
        max_len = max_len.max(p.max_len);
        overflow.merge(&p.overflow);
    }
    let n = all.len();
    if n == 0 {
        return Stats::default();
    }
    let max = all.iter().copied().fold(0.0, f64::max);
    // p99.9 by nearest rank: the smallest error with at least 99.9% of pixels at or below it.
    let rank = ((0.999 * n as f64).ceil() as usize).clamp(1, n) - 1;
    let (_, p999, _) = all.select_nth_unstable_by(rank, |a, b| a.total_cmp(b));
    Stats {
        max_err_vec: max,
        mean_err_vec: sum / n as f64,
        rms_err_vec: (sumsq / n as f64).sqrt(),
        p999_err_vec: *p999,
        max_err_ang_deg: max_ang,
        max_err_len: max_len,
        pixels: n as u64,
        overflow,
    }
}

/// Statistics of the normals `span_pixels` emits for every span of the workload (it appends a
/// span's normals to the vector and may add to the overflow accounting), against the shared
/// reference, chunk by chunk in parallel and merged in order.
fn over_workload<F>(w: &Prepared, span_pixels: F) -> Stats
where
    F: Fn(&SpanF64, &mut Vec<V3>, &mut SpanOverflow) + Sync,
{
    let parts: Vec<Partial> = w
        .spans
        .par_chunks(CHUNK)
        .enumerate()
        .map(|(c, chunk)| {
            let mut p = Partial::default();
            let mut out = Vec::with_capacity(w.max_len as usize);
            for (k, s) in chunk.iter().enumerate() {
                out.clear();
                span_pixels(s, &mut out, &mut p.overflow);
                let base = w.offsets[c * CHUNK + k];
                for (i, n) in out.iter().enumerate() {
                    p.add(PixelError::of(*n, w.refs[base + i]));
                }
            }
            p
        })
        .collect();
    finish(parts)
}

/// The design point's statistics over the workload.
pub fn evaluate(dp: &Datapath, w: &Prepared) -> Stats {
    let lsb = dp.format(RegId::N).lsb();
    over_workload(w, |s, out, overflow| {
        let input = dp
            .span_from_f64(s.nl, s.np, s.len as u64)
            .expect("workload spans fit the design point (checked by the sweep)");
        let o = dp.run_span_with(&input, |raw| out.push(raw.map(|r| r as f64 * lsb)));
        overflow.merge(&o);
    })
}

/// The float algorithm's statistics (same h and iteration, nothing quantized): the error floor.
pub fn evaluate_float(h: &HMethod, iter: IterMethod, w: &Prepared) -> Stats {
    over_workload(w, |s, out, _| {
        Coefficients::new(s.nl, s.np, h).pixels(iter, s.len as usize, out)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn p999_is_the_nearest_rank() {
        let mut p = Partial::default();
        for i in 1..=2000 {
            p.add(PixelError {
                vec: i as f64,
                ang_deg: 0.0,
                len: 0.0,
            });
        }
        let s = finish(vec![p]);
        assert_eq!(s.p999_err_vec, 1998.0);
        assert_eq!(s.max_err_vec, 2000.0);
        assert_eq!(s.mean_err_vec, 1000.5);
    }
}
