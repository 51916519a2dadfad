//! The exact intermediates of nlerp and the recurrence (see `crate::datapath`'s nlerp and
//! recurrence pages), sized by the same rules as the quadratic's ([`Sized`]), each with the
//! operator that forms it (what the bits cost model counts).

use super::widths::{rsqrt_unit, Intermediate, List, Sized, PIXEL, PIXEL_RSQRT_OPS, RSQRT_OPS};
use super::{ConfigError, DatapathConfig, Method, RegId};
use crate::units::RsqrtRows;

fn sz(cfg: &DatapathConfig, r: RegId) -> Sized {
    Sized::of(cfg.formats[r])
}

/// The intermediates of a non-quadratic design point (empty for the quadratic).
pub fn intermediates(cfg: &DatapathConfig) -> Vec<Intermediate> {
    let mut l = List(Vec::new());
    let inp = sz(cfg, RegId::In);
    let dt = sz(cfg, RegId::Dt);
    match cfg.method {
        Method::Quadratic => {}
        Method::Nlerp => {
            let d = l.add("dd", "Dl", "Np - Nl", inp, inp, 3);
            l.mul("dle", "Dl", "(Np - Nl)·dt (Dl exact)", d, dt, 3);
            let lv = sz(cfg, RegId::Lerp);
            l.add("lde", PIXEL, "L + Dl (L exact)", lv, sz(cfg, RegId::Dl), 3);
            let sq = l.mul("lsq", PIXEL, "L.c² (each component)", lv, lv, 3);
            let two = l.add("ls2", PIXEL, "L.x² + L.y²", sq, sq, 1);
            l.add("me", PIXEL, "|L|² (ny_x exact)", two, sq, 1);
            // the per-pixel rsqrt unit (rows ny_*), its Newton steps unrolled
            let u = cfg.pixel_rsqrt().expect("nlerp has its per-pixel unit");
            rsqrt_unit(&mut l, u, RsqrtRows::PIXEL, &cfg.formats, PIXEL);
            let ny = sz(cfg, RegId::Ny);
            l.mul("nye", PIXEL, "L·ny (N exact)", lv, ny, 3);
        }
        Method::Recurrence => {
            l.r_dot_product(inp);
            let r = sz(cfg, RegId::R);
            let rr = l.mul("rr", "sin2", "r·r", r, r, 1);
            l.add(
                "s2e",
                "sin2",
                "1 - r·r (sin2 exact)",
                Sized::constant(1, 0),
                rr,
                1,
            );
            let rn = l.mul("rnl", "sin2", "r·Nl", r, inp, 3);
            l.add("ve", "sin2", "Np - r·Nl (V exact)", inp, rn, 3);
            // 1/sinψ by the setup rsqrt unit (rows rs_*), iterative: one Newton datapath
            let u = cfg
                .setup_rsqrt()
                .expect("the recurrence has the setup unit");
            rsqrt_unit(&mut l, u, RsqrtRows::SETUP, &cfg.formats, "isin");
            let (s2, isin) = (sz(cfg, RegId::Sin2), sz(cfg, RegId::Isin));
            l.mul("spe", "sinp", "sin2·isin (sinp exact)", s2, isin, 1);
            let (cx, cy, cz) = (sz(cfg, RegId::Cx), sz(cfg, RegId::Cy), sz(cfg, RegId::Cz));
            let n = crate::datapath::cordic_iters(cfg) as i32;
            // y·2^-i has i more fraction bits (a shift, no hardware); the widest is the last
            // iteration's. One x, y, z adder set serves both CORDIC passes.
            l.add(
                "cxe",
                "cordic",
                "x ± y·2^-i",
                cx,
                cy.scale_pow2(-(n - 1)),
                1,
            );
            l.add(
                "cye",
                "cordic",
                "y ± x·2^-i",
                cy,
                cx.scale_pow2(-(n - 1)),
                1,
            );
            l.add("cze", "cordic", "z ± atan(2^-i)", cz, cz, 1);
            l.mul("the", "th", "z·dt (th exact)", cz, dt, 1);
            l.mul(
                "ke",
                "k",
                "sin·isin (k exact)",
                sz(cfg, RegId::Sin),
                isin,
                1,
            );
            let cn = l.mul("cnl", "N1", "cos·Nl", sz(cfg, RegId::Cos), inp, 3);
            let kv = l.mul(
                "kv",
                "N1",
                "k·V",
                sz(cfg, RegId::Ratio),
                sz(cfg, RegId::VecV),
                3,
            );
            l.add("n1e", "N1", "cos·Nl + k·V (N1 exact)", cn, kv, 3);
            let rn = sz(cfg, RegId::Rn);
            let two_c = sz(cfg, RegId::Cos).scale_pow2(1);
            let cr = l.mul("crn", PIXEL, "2c·Rn", two_c, rn, 3);
            l.add("rne", PIXEL, "2c·Rn(k+1) - Rn(k) (Rn exact)", cr, rn, 3);
        }
    }
    l.0
}

/// Every intermediate fits the model's 128-bit words.
pub fn check(cfg: &DatapathConfig) -> Result<(), ConfigError> {
    for i in intermediates(cfg) {
        if i.size.width > 128 {
            // the message names the operation; the list's strings are the static ones above
            let op = STATIC_EXPRS
                .iter()
                .chain(RSQRT_OPS.iter())
                .chain(PIXEL_RSQRT_OPS.iter())
                .find(|e| **e == i.expr)
                .copied()
                .unwrap_or("an nlerp or recurrence intermediate");
            return Err(ConfigError::TooWide {
                op,
                bits: i.size.width,
            });
        }
    }
    Ok(())
}

const STATIC_EXPRS: &[&str] = &[
    "(Np - Nl)·dt (Dl exact)",
    "L + Dl (L exact)",
    "L.c² (each component)",
    "|L|² (ny_x exact)",
    "L·ny (N exact)",
    "r exact: the whole dot product",
    "1 - r·r (sin2 exact)",
    "Np - r·Nl (V exact)",
    "sin2·isin (sinp exact)",
    "x ± y·2^-i",
    "y ± x·2^-i",
    "z ± atan(2^-i)",
    "z·dt (th exact)",
    "sin·isin (k exact)",
    "cos·Nl + k·V (N1 exact)",
    "2c·Rn",
    "2c·Rn(k+1) - Rn(k) (Rn exact)",
];
