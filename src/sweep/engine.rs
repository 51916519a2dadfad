//! The sweep engine: design points in blocks, the workload streamed through each block in
//! chunks.
//!
//! Memory is bounded by the chunk (its spans and their reference) and the block (one
//! accumulator per design point), never by the workload or the whole sweep: a block's results
//! are handed out, in design-point order, as soon as the block is done (the block is the
//! reorder buffer), and the caller decides what to keep. Time is linear in design points × pixels.
//!
//! The float reference is computed once per chunk and shared by every design point of the
//! block; a workload small enough ([`CACHE_PIXELS`]) is kept, reference and all, for the
//! following blocks, a larger one is streamed again for each block.

use super::accum::Accum;
use super::axes::Point;
use super::bound::{bound_err_vec, FloatEnvelope};
use super::evaluate::{chunks, Chunk, Evaluator, Stats};
use super::row::PointResult;
use crate::reference::FloatMethod;
use anyhow::anyhow;
use rayon::prelude::*;
use rtl_model::config::HMethod;
use rtl_model::Datapath;

/// Spans per chunk by default.
pub const DEFAULT_CHUNK_SPANS: usize = 4096;
/// Design points per block while the workload is cached (the first block too): small, so that
/// results come out steadily.
pub const CACHED_BLOCK_POINTS: usize = 16;
/// Design points per block when the workload is streamed again for each block: large, so that
/// its reference is computed once per this many points.
pub const STREAMED_BLOCK_POINTS: usize = 256;
/// A workload of at most this many pixels is kept for the next blocks (about 60 MB).
pub const CACHE_PIXELS: usize = 2 << 20;

/// How the engine slices the work. Neither changes a result (tested).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EngineOptions {
    /// Spans per chunk (rounded up to a multiple of the summation group).
    pub chunk_spans: usize,
    /// Design points evaluated together over one pass of the workload [default: as the
    /// `*_BLOCK_POINTS` constants say].
    pub block_points: Option<usize>,
    /// Keep a workload of at most this many pixels for the following blocks.
    pub cache_pixels: usize,
}

impl Default for EngineOptions {
    fn default() -> Self {
        EngineOptions {
            chunk_spans: DEFAULT_CHUNK_SPANS,
            block_points: None,
            cache_pixels: CACHE_PIXELS,
        }
    }
}

/// Run every design point over the workload. `on_block` receives each block's results in
/// design-point order, block after block; `on_progress` the design-point·spans done so far.
pub fn run(
    points: &[Point],
    w: &dyn crate::workload::Workload,
    opts: EngineOptions,
    on_progress: &(dyn Fn(u64) + Sync),
    on_block: &mut dyn FnMut(Vec<PointResult>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    // The float algorithm (the floor) depends only on the method (and the quadratic's h and
    // iteration), the envelope only on h: each
    // computed once, the floors in the first block's pass.
    let keys: Vec<FloatMethod> = distinct(points.iter().map(|p| FloatMethod::of(&p.cfg)));
    let hs: Vec<HMethod> = distinct(points.iter().map(|p| p.cfg.h.clone()));
    let max_angle = w.max_angle_deg();
    let max_len = w.max_len();
    let envs: Vec<FloatEnvelope> = hs
        .par_iter()
        .map(|h| FloatEnvelope::new(h, max_angle))
        .collect();
    let block_size = |cached: bool| match opts.block_points {
        Some(n) => n.max(1),
        None if cached => CACHED_BLOCK_POINTS,
        None => STREAMED_BLOCK_POINTS,
    };
    let mut cache: Vec<Chunk> = Vec::new();
    let mut cached = points.len() > block_size(true);
    let mut floors: Vec<Stats> = Vec::new();
    let mut done: u64 = 0;
    let mut start = 0;
    for b in 0.. {
        if start == points.len() {
            break;
        }
        let pts = &points[start..(start + block_size(cached)).min(points.len())];
        start += pts.len();
        let mut evals: Vec<(Evaluator, Accum)> = pts
            .iter()
            .map(|p| {
                Datapath::new(p.cfg.clone())
                    .map(|dp| (Evaluator::Point(Box::new(dp)), Accum::default()))
                    .map_err(|e| anyhow!("design point {} ({}): {e}", p.index, p.label))
            })
            .collect::<anyhow::Result<_>>()?;
        if b == 0 {
            evals.extend(
                keys.iter()
                    .map(|m| (Evaluator::Float(m.clone()), Accum::default())),
            );
        }
        let mut pass = |c: &Chunk, evals: &mut Vec<(Evaluator, Accum)>| {
            evals
                .par_iter_mut()
                .for_each(|(e, acc)| e.run_chunk(c, acc));
            done += (pts.len() * c.spans()) as u64;
            on_progress(done);
        };
        if b == 0 || !cached {
            let mut pixels = 0usize;
            for c in chunks(w, opts.chunk_spans) {
                pass(&c, &mut evals);
                if b == 0 && cached {
                    pixels += c.pixels();
                    if pixels <= opts.cache_pixels {
                        cache.push(c);
                    } else {
                        cached = false;
                        cache = Vec::new();
                    }
                }
            }
        } else {
            for c in &cache {
                pass(c, &mut evals);
            }
        }
        if b == 0 {
            floors = evals
                .split_off(pts.len())
                .iter()
                .map(|(_, a)| a.finish())
                .collect();
        }
        let results = pts
            .iter()
            .zip(&evals)
            .map(|(p, (_, acc))| {
                let key = FloatMethod::of(&p.cfg);
                let floor = &floors[keys.iter().position(|k| *k == key).expect("key listed")];
                let env = &envs[hs.iter().position(|h| *h == p.cfg.h).expect("h listed")];
                PointResult {
                    point: p.clone(),
                    floor: floor.clone(),
                    bound_err_vec: bound_err_vec(&p.cfg, env, max_angle, max_len),
                    cost_bits: super::cost::cost_bits(&p.cfg),
                    synth: None,
                    stats: acc.finish(),
                }
            })
            .collect();
        on_block(results)?;
    }
    Ok(())
}

/// The distinct items in first-seen order.
fn distinct<T: PartialEq>(items: impl Iterator<Item = T>) -> Vec<T> {
    let mut v = Vec::new();
    for x in items {
        if !v.contains(&x) {
            v.push(x);
        }
    }
    v
}
