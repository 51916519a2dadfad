//! One rendered frame at one design point: a depth pass decides which span owns each pixel,
//! then every span that owns a pixel runs through the datapath (the batch driver, bit-exact to
//! the clocked one) and through slerp, and both normals are shaded.
//!
//! Deterministic at any thread count: the depth pass is sequential in span order (first
//! triangle wins a tie), and the shading pass works row by row, each row's spans in order,
//! each pixel written only by its owner.

use super::shade::Shader;
use crate::mesh::raster::Raster;
use crate::reference::{slerp, FloatMethod};
use crate::workload::t_of;
use anyhow::anyhow;
use rayon::prelude::*;
use rtl_model::config::RegId;
use rtl_model::datapath::SpanOverflow;
use rtl_model::Datapath;

/// The background of the shaded images (not counted in any statistic).
pub const BACKGROUND: [u8; 3] = [28, 30, 36];

/// Pixel statistics of a frame, in 8-bit levels (the largest of the R, G, B differences).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Pixels some triangle covers.
    pub covered: u64,
    /// Covered pixels whose fixed-point colour differs from the reference.
    pub differing: u64,
    pub max_levels: u8,
    pub mean_levels: f64,
    /// 99.9th percentile (nearest rank) over the covered pixels.
    pub p999_levels: u8,
    /// The error floor: the same statistics for the float quadratic (the paper's algorithm with
    /// nothing quantized, same h and iteration method). Where the fixed-point numbers are near
    /// these, more bits stop helping.
    pub floor_differing: u64,
    pub floor_max_levels: u8,
    pub floor_mean_levels: f64,
    /// Spans the rasterizer made, and those that own a pixel and so ran.
    pub spans: u64,
    pub spans_run: u64,
    /// Normals the datapath emitted (every pixel of every span run).
    pub pixels_run: u64,
    /// Overflows of the spans run, per register; `in_overflows`: input components that did
    /// not fit the `in` format.
    pub overflow: SpanOverflow,
    pub in_overflows: u64,
}

/// RGB images (row-major, 3 bytes a pixel) and the per-pixel error; `None` where uncovered.
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub fixed: Vec<u8>,
    pub reference: Vec<u8>,
    pub error: Vec<Option<u8>>,
    pub stats: FrameStats,
}

/// Which span (index + 1; 0 = none) owns each pixel: the nearest, the first on a tie.
pub fn visibility(r: &Raster) -> Vec<u32> {
    let n = r.width as usize * r.height as usize;
    let mut depth = vec![0.0f64; n];
    let mut owner = vec![0u32; n];
    for (k, s) in r.spans.iter().enumerate() {
        let row = s.y as usize * r.width as usize + s.x0 as usize;
        for i in 0..s.len {
            let z = s.inv_depth(i);
            let p = row + i as usize;
            // Larger 1/depth is nearer; the buffer starts at 0 (infinitely far).
            if z > depth[p] {
                depth[p] = z;
                owner[p] = k as u32 + 1;
            }
        }
    }
    owner
}

struct RowStats {
    hist: [u64; 256],
    floor_hist: [u64; 256],
    spans_run: u64,
    pixels_run: u64,
    overflow: SpanOverflow,
    in_overflows: u64,
}

impl Default for RowStats {
    fn default() -> Self {
        RowStats {
            hist: [0; 256],
            floor_hist: [0; 256],
            spans_run: 0,
            pixels_run: 0,
            overflow: SpanOverflow::default(),
            in_overflows: 0,
        }
    }
}

/// Shade `raster` with the datapath `dp` and with slerp.
pub fn render_frame(dp: &Datapath, raster: &Raster, shader: &Shader) -> anyhow::Result<Frame> {
    let (w, h) = (raster.width as usize, raster.height as usize);
    let owner = visibility(raster);
    // Spans by row, each row in span order (a counting sort).
    let mut row_start = vec![0usize; h + 1];
    for s in &raster.spans {
        row_start[s.y as usize + 1] += 1;
    }
    for y in 0..h {
        row_start[y + 1] += row_start[y];
    }
    let mut by_row = vec![0u32; raster.spans.len()];
    let mut fill = row_start.clone();
    for (k, s) in raster.spans.iter().enumerate() {
        by_row[fill[s.y as usize]] = k as u32;
        fill[s.y as usize] += 1;
    }
    // Check every span's length once, before the parallel pass (a clear error, not a panic).
    if let Some(s) = raster
        .spans
        .iter()
        .find(|s| dp.check_len(s.len as u64).is_err())
    {
        return Err(anyhow!(
            "a span of {} pixels is longer than the design point's max_len {}",
            s.len,
            dp.config().max_len
        ));
    }
    let lsb = dp.format(RegId::N).lsb();
    let cfg = dp.config();
    let mut fixed = vec![0u8; w * h * 3];
    let mut reference = vec![0u8; w * h * 3];
    let mut error = vec![None; w * h];
    let rows: Vec<anyhow::Result<RowStats>> = fixed
        .par_chunks_mut(w * 3)
        .zip(reference.par_chunks_mut(w * 3))
        .zip(error.par_chunks_mut(w))
        .enumerate()
        .map(|(y, ((fx_row, ref_row), err_row))| {
            let mut st = RowStats::default();
            let mut floor = Vec::new();
            for px in fx_row
                .chunks_exact_mut(3)
                .chain(ref_row.chunks_exact_mut(3))
            {
                px.copy_from_slice(&BACKGROUND);
            }
            let owners = &owner[y * w..(y + 1) * w];
            for &k in &by_row[row_start[y]..row_start[y + 1]] {
                let s = &raster.spans[k as usize];
                let tag = k + 1;
                let x0 = s.x0 as usize;
                let mine = &owners[x0..x0 + s.len as usize];
                if !mine.contains(&tag) {
                    continue;
                }
                let input = dp
                    .span_from_f64(s.nl, s.np, s.len as u64)
                    .map_err(|e| anyhow!("span at row {y}, column {x0}: {e}"))?;
                st.in_overflows += input.in_overflows as u64;
                st.spans_run += 1;
                st.pixels_run += s.len as u64;
                FloatMethod::of(cfg).pixels(s.nl, s.np, s.len as usize, &mut floor);
                let mut i = 0u32;
                let ovf = dp.run_span_with(&input, |raw| {
                    if mine[i as usize] == tag {
                        let n = raw.map(|r| r as f64 * lsb);
                        let nr = slerp(s.nl, s.np, t_of(i, s.len));
                        let (a, b) = (shader.shade(n), shader.shade(nr));
                        let x = x0 + i as usize;
                        fx_row[3 * x..3 * x + 3].copy_from_slice(&a);
                        ref_row[3 * x..3 * x + 3].copy_from_slice(&b);
                        let e = (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap_or(0);
                        err_row[x] = Some(e);
                        st.hist[e as usize] += 1;
                        let fl = shader.shade(floor[i as usize]);
                        let ef = (0..3).map(|c| fl[c].abs_diff(b[c])).max().unwrap_or(0);
                        st.floor_hist[ef as usize] += 1;
                    }
                    i += 1;
                });
                st.overflow.merge(&ovf);
            }
            Ok(st)
        })
        .collect();
    let mut hist = [0u64; 256];
    let mut floor_hist = [0u64; 256];
    let mut stats = FrameStats {
        spans: raster.spans.len() as u64,
        ..FrameStats::default()
    };
    for r in rows {
        let r = r?;
        for (a, b) in hist.iter_mut().zip(r.hist.iter()) {
            *a += b;
        }
        for (a, b) in floor_hist.iter_mut().zip(r.floor_hist.iter()) {
            *a += b;
        }
        stats.spans_run += r.spans_run;
        stats.pixels_run += r.pixels_run;
        stats.in_overflows += r.in_overflows;
        stats.overflow.merge(&r.overflow);
    }
    let floor = levels(&floor_hist);
    stats.floor_differing = floor.differing;
    stats.floor_max_levels = floor.max;
    stats.floor_mean_levels = floor.mean;
    let fixed_levels = levels(&hist);
    stats.covered = fixed_levels.n;
    stats.differing = fixed_levels.differing;
    stats.max_levels = fixed_levels.max;
    stats.mean_levels = fixed_levels.mean;
    stats.p999_levels = fixed_levels.p999;
    Ok(Frame {
        width: raster.width,
        height: raster.height,
        fixed,
        reference,
        error,
        stats,
    })
}

#[derive(Default)]
struct Levels {
    n: u64,
    differing: u64,
    max: u8,
    mean: f64,
    p999: u8,
}

/// Max, mean, p99.9 (nearest rank) and the count of non-zero errors from a histogram of levels.
fn levels(hist: &[u64; 256]) -> Levels {
    let n: u64 = hist.iter().sum();
    if n == 0 {
        return Levels::default();
    }
    let sum: u64 = hist.iter().enumerate().map(|(e, &c)| e as u64 * c).sum();
    let rank = ((0.999 * n as f64).ceil() as u64).clamp(1, n);
    let mut seen = 0;
    let mut p999 = 0;
    for (e, &c) in hist.iter().enumerate() {
        seen += c;
        if seen >= rank {
            p999 = e as u8;
            break;
        }
    }
    Levels {
        n,
        differing: n - hist[0],
        max: (0..256).rev().find(|&e| hist[e] > 0).unwrap_or(0) as u8,
        mean: sum as f64 / n as f64,
        p999,
    }
}
