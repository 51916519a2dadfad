//! Running a design point (or the float algorithm) over chunks of a workload, against the float
//! reference (slerp of the float inputs), which each chunk computes once for every design point
//! that runs over it.

pub use super::accum::Stats;
use super::accum::{Accum, GroupAccum, GROUP};
use crate::metrics::PixelError;
use crate::reference::{slerp, FloatMethod, V3};
use crate::workload::{t_of, SpanF64, Workload};
use rayon::prelude::*;
use rtl_model::config::RegId;
use rtl_model::Datapath;

/// [`GROUP`] consecutive spans (fewer at the workload's end) and the reference of each of
/// their pixels, span after span.
pub struct Group {
    spans: Vec<SpanF64>,
    refs: Vec<V3>,
}

/// Consecutive spans of a workload, in groups, with their reference.
pub struct Chunk {
    groups: Vec<Group>,
}

impl Chunk {
    /// `spans` must start at a group boundary of the workload (a multiple of [`GROUP`] spans
    /// from its first span), so that the groups, and with them the order of the sums, are the
    /// same whatever the chunk size.
    pub fn new(spans: &[SpanF64]) -> Chunk {
        let groups = spans
            .par_chunks(GROUP)
            .map(|g| {
                let mut refs = Vec::with_capacity(g.iter().map(|s| s.len as usize).sum());
                for s in g {
                    refs.extend((0..s.len).map(|i| slerp(s.nl, s.np, t_of(i, s.len))));
                }
                Group {
                    spans: g.to_vec(),
                    refs,
                }
            })
            .collect();
        Chunk { groups }
    }

    pub fn spans(&self) -> usize {
        self.groups.iter().map(|g| g.spans.len()).sum()
    }

    pub fn pixels(&self) -> usize {
        self.groups.iter().map(|g| g.refs.len()).sum()
    }
}

/// The spans of `w` in chunks of `chunk_spans` (rounded up to a multiple of [`GROUP`]), each
/// with its reference: the workload is never held whole.
pub fn chunks(w: &dyn Workload, chunk_spans: usize) -> impl Iterator<Item = Chunk> + '_ {
    let size = chunk_spans.max(1).div_ceil(GROUP) * GROUP;
    let mut stream = w.stream();
    let mut buf = Vec::with_capacity(size);
    std::iter::from_fn(move || {
        buf.clear();
        buf.extend(stream.by_ref().take(size));
        (!buf.is_empty()).then(|| Chunk::new(&buf))
    })
}

/// What runs over the spans: a design point, or the float algorithm (the error floor).
pub enum Evaluator {
    Point(Box<Datapath>),
    Float(FloatMethod),
}

impl Evaluator {
    /// One group's accumulator (`out` is scratch space for a span's normals).
    fn group(&self, g: &Group, out: &mut Vec<V3>) -> GroupAccum {
        let mut acc = GroupAccum::default();
        let mut base = 0;
        for s in &g.spans {
            out.clear();
            match self {
                Evaluator::Point(dp) => {
                    let lsb = dp.format(RegId::N).lsb();
                    let input = dp
                        .span_from_f64(s.nl, s.np, s.len as u64)
                        .expect("workload spans fit the design point (checked by the sweep)");
                    let o = dp.run_span_with(&input, |raw| out.push(raw.map(|r| r as f64 * lsb)));
                    acc.overflow.merge(&o);
                }
                Evaluator::Float(m) => m.pixels(s.nl, s.np, s.len as usize, out),
            }
            for (i, n) in out.iter().enumerate() {
                acc.zero_n += (*n == [0.0; 3]) as u64;
                acc.add(PixelError::of(*n, g.refs[base + i]));
            }
            base += s.len as usize;
        }
        acc
    }

    /// Run over one chunk, its groups in parallel, and add them to `acc` in order.
    pub fn run_chunk(&self, c: &Chunk, acc: &mut Accum) {
        let parts: Vec<GroupAccum> = c
            .groups
            .par_iter()
            .map_init(Vec::new, |out, g| self.group(g, out))
            .collect();
        for p in &parts {
            acc.merge_group(p);
        }
    }
}

/// A workload held in memory with its reference, chunk by chunk, for callers that run many
/// design points over it one at a time (the optimizer). Its memory grows with the workload;
/// the sweep streams instead ([`super::engine`]).
pub struct Prepared {
    pub chunks: Vec<Chunk>,
    pub max_angle_deg: f64,
    pub max_len: u32,
    pub description: String,
}

impl Prepared {
    pub fn new(w: &dyn Workload) -> Prepared {
        Prepared {
            chunks: chunks(w, super::engine::DEFAULT_CHUNK_SPANS).collect(),
            max_angle_deg: w.max_angle_deg(),
            max_len: w.max_len(),
            description: w.describe(),
        }
    }

    pub fn pixels(&self) -> usize {
        self.chunks.iter().map(Chunk::pixels).sum()
    }
}

/// The design point's statistics over the workload.
pub fn evaluate(dp: &Datapath, w: &Prepared) -> Stats {
    over_workload(&Evaluator::Point(Box::new(dp.clone())), w)
}

/// The float algorithm's statistics (nothing quantized; for the quadratic the same h and
/// iteration): the error floor.
pub fn evaluate_float(m: &FloatMethod, w: &Prepared) -> Stats {
    over_workload(&Evaluator::Float(m.clone()), w)
}

fn over_workload(e: &Evaluator, w: &Prepared) -> Stats {
    let mut acc = Accum::default();
    for c in &w.chunks {
        e.run_chunk(c, &mut acc);
    }
    acc.finish()
}
