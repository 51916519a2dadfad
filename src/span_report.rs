//! One span through the datapath, every pixel beside slerp and the float algorithm: the rows
//! `spanshade span` prints (its setup registers, its overflows, its pixels).

use crate::metrics::PixelError;
use crate::reference::{slerp, FloatMethod};
use crate::workload::{t_of, SpanF64};
use anyhow::anyhow;
use rtl_model::config::registers::{in_listing_order, Golden};
use rtl_model::config::RegId;
use rtl_model::datapath::{SetupRegs, SpanOverflow};
use rtl_model::fixed_point::{Format, Fx};
use rtl_model::Datapath;
use serde::Serialize;

#[derive(Serialize, Debug, Clone)]
pub struct PixelRow {
    pub i: u32,
    pub t: f64,
    pub n_x: f64,
    pub n_y: f64,
    pub n_z: f64,
    pub raw_x: String,
    pub raw_y: String,
    pub raw_z: String,
    pub ref_x: f64,
    pub ref_y: f64,
    pub ref_z: f64,
    pub err_vec: f64,
    pub err_ang_deg: f64,
    pub err_len: f64,
}

#[derive(Serialize, Debug, Clone)]
pub struct RegRow {
    pub register: String,
    pub format: String,
    pub hex: String,
    pub value: f64,
}

#[derive(Serialize, Debug, Clone)]
pub struct OverflowRow {
    pub register: String,
    pub count: u32,
    pub first_cycle: u32,
}

/// The result of one span, ready to print.
pub struct SpanReport {
    pub setup: Vec<RegRow>,
    pub overflows: Vec<OverflowRow>,
    pub pixels: Vec<PixelRow>,
    /// NaN for an antiparallel span, where there is no reference to measure against.
    pub max_err_vec: f64,
    pub floor_max_err_vec: f64,
    /// Nl = -Np: slerp is undefined (every great circle joins them), so no error is measured.
    pub antiparallel: bool,
    /// Pixels whose N is the zero vector (all three raw words 0): no direction to shade with.
    pub zero_n_pixels: Vec<u32>,
}

impl SpanReport {
    /// What the summary must say beside the errors: an antiparallel span, zero-N pixels.
    pub fn degenerate_summary(&self) -> String {
        let mut s = String::new();
        if self.antiparallel {
            s += "; antiparallel span (Nl = -Np): slerp is undefined, no error is measured";
        }
        if !self.zero_n_pixels.is_empty() {
            let list: Vec<String> = self.zero_n_pixels.iter().map(|i| i.to_string()).collect();
            s += &format!(
                "; {} pixel(s) with N = 0 (no direction): i = {}",
                self.zero_n_pixels.len(),
                list.join(", ")
            );
        }
        s
    }

    /// `REG=count` for every register that overflowed, or `none`.
    pub fn overflow_summary(&self) -> String {
        if self.overflows.is_empty() {
            return "none".to_string();
        }
        let parts: Vec<String> = self
            .overflows
            .iter()
            .map(|o| format!("{}={}", o.register, o.count))
            .collect();
        parts.join(" ")
    }
}

pub fn hex(fmt: Format, raw: i128) -> String {
    format!("0x{}", fmt.hex(raw))
}

fn value(fmt: Format, raw: i128) -> f64 {
    Fx::from_raw(raw, fmt).map(Fx::to_f64).unwrap_or(f64::NAN)
}

/// The setup registers as golden sets record them (the table's `Golden::Setup` rows), in
/// listing order, where the design point computes them (no rsqrt unit: no rs_ rows).
fn setup_rows(dp: &Datapath, s: &SetupRegs) -> Vec<RegRow> {
    let mut rows = Vec::new();
    let cfg = dp.config();
    for reg in in_listing_order().filter(|r| r.uses.computed(cfg)) {
        let Golden::Setup { name, .. } = reg.golden else {
            continue;
        };
        let f = dp.format(reg.id);
        let words = s
            .words(reg.id)
            .expect("a golden setup register is a setup register");
        for (register, &raw) in reg.component_names(name).into_iter().zip(words) {
            rows.push(RegRow {
                register,
                format: f.to_string(),
                hex: hex(f, raw),
                value: value(f, raw),
            });
        }
    }
    rows
}

/// Every register that overflowed, in table order.
pub fn overflow_rows(o: &SpanOverflow) -> Vec<OverflowRow> {
    RegId::ALL
        .iter()
        .filter_map(|&r| {
            o.first_cycle(r).map(|c| OverflowRow {
                register: r.name().into(),
                count: o.count(r),
                first_cycle: c,
            })
        })
        .collect()
}

/// Run `span` through the datapath and compare each pixel with slerp and with the float
/// algorithm (nothing quantized).
pub fn run_one(dp: &Datapath, span: &SpanF64) -> anyhow::Result<SpanReport> {
    let input = dp
        .span_from_f64(span.nl, span.np, span.len.into())
        .map_err(|e| anyhow!("--len: {e}"))?;
    let setup = dp.run_setup(&input, 0);
    let mut out = Vec::new();
    let ovf = dp.run_span(&input, &mut out);
    let nf = dp.format(RegId::N);
    let mut floor = Vec::new();
    FloatMethod::of(dp.config()).pixels(span.nl, span.np, out.len(), &mut floor);
    let mut pixels = Vec::with_capacity(out.len());
    let (mut max_err, mut floor_max) = (0.0f64, 0.0f64);
    // ψ = 180°: slerp's sin ψ is 0 and its fallback (normalised lerp) has the zero vector at
    // t = 1/2; an error of 0 there would claim a match where nothing can be compared.
    let antiparallel = 1.0 + crate::reference::vec3::dot(span.nl, span.np) <= 1e-9;
    let mut zero_n_pixels = Vec::new();
    for ((i, raw), float) in (0u32..).zip(&out).zip(&floor) {
        let t = t_of(i, span.len);
        let n = raw.map(|r| value(nf, r));
        if raw.iter().all(|&w| w == 0) {
            zero_n_pixels.push(i);
        }
        let r = slerp(span.nl, span.np, t);
        let e = if antiparallel {
            PixelError {
                vec: f64::NAN,
                ang_deg: f64::NAN,
                len: PixelError::of(n, r).len,
            }
        } else {
            PixelError::of(n, r)
        };
        max_err = max_err.max(e.vec);
        floor_max = floor_max.max(PixelError::of(*float, r).vec);
        pixels.push(PixelRow {
            i,
            t,
            n_x: n[0],
            n_y: n[1],
            n_z: n[2],
            raw_x: hex(nf, raw[0]),
            raw_y: hex(nf, raw[1]),
            raw_z: hex(nf, raw[2]),
            ref_x: r[0],
            ref_y: r[1],
            ref_z: r[2],
            err_vec: e.vec,
            err_ang_deg: e.ang_deg,
            err_len: e.len,
        });
    }
    Ok(SpanReport {
        setup: setup_rows(dp, &setup),
        overflows: overflow_rows(&ovf),
        pixels,
        max_err_vec: if antiparallel { f64::NAN } else { max_err },
        floor_max_err_vec: if antiparallel { f64::NAN } else { floor_max },
        antiparallel,
        zero_n_pixels,
    })
}
