//! Statistics of a rasterizer's spans: how many, how long, how wide an angle (what decides
//! which word widths a mesh needs: the error grows with the angle cubed and with the length).

use super::raster::RasterSpan;
use crate::reference::vec3::angle_deg;
use serde::Serialize;

/// One bin of a histogram.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct HistRow {
    pub histogram: &'static str,
    pub bin: String,
    pub spans: u64,
    /// Percent of all spans.
    pub share_pct: f64,
    pub pixels: u64,
}

/// Upper bounds (exclusive) of the angle bins, degrees; the last bin takes the rest.
const ANGLE_EDGES: [f64; 10] = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 90.0];

fn rows(
    name: &'static str,
    labels: Vec<String>,
    counts: Vec<(u64, u64)>,
    total: u64,
) -> Vec<HistRow> {
    labels
        .into_iter()
        .zip(counts)
        .map(|(bin, (spans, pixels))| HistRow {
            histogram: name,
            bin,
            spans,
            share_pct: if total > 0 {
                100.0 * spans as f64 / total as f64
            } else {
                0.0
            },
            pixels,
        })
        .collect()
}

/// Span lengths in power-of-two bins: 1, 2, 3-4, 5-8, ... up to the longest span.
pub fn lengths(spans: &[RasterSpan]) -> Vec<HistRow> {
    let longest = spans.iter().map(|s| s.len).max().unwrap_or(1);
    let bin_of = |len: u32| (32 - (len - 1).leading_zeros()) as usize; // 1→0, 2→1, 3..4→2, ...
    let nbins = bin_of(longest) + 1;
    let mut counts = vec![(0u64, 0u64); nbins];
    for s in spans {
        let b = &mut counts[bin_of(s.len)];
        b.0 += 1;
        b.1 += s.len as u64;
    }
    let labels = (0..nbins)
        .map(|b| match b {
            0 => "1".to_string(),
            1 => "2".to_string(),
            _ => format!("{}-{}", (1u64 << (b - 1)) + 1, 1u64 << b),
        })
        .collect();
    rows("length", labels, counts, spans.len() as u64)
}

/// Angles between each span's end normals, degrees.
pub fn angles(spans: &[RasterSpan]) -> Vec<HistRow> {
    let mut counts = vec![(0u64, 0u64); ANGLE_EDGES.len() + 1];
    for s in spans {
        let a = angle_deg(s.nl, s.np);
        let b = ANGLE_EDGES.partition_point(|&e| e <= a);
        counts[b].0 += 1;
        counts[b].1 += s.len as u64;
    }
    let mut labels = Vec::new();
    let mut lo = 0.0;
    for e in ANGLE_EDGES {
        labels.push(format!("[{lo}, {e})"));
        lo = e;
    }
    labels.push(format!("[{lo}, 180]"));
    rows("angle_deg", labels, counts, spans.len() as u64)
}
