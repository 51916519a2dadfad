//! The exact intermediates of nlerp and the recurrence (see `crate::datapath`'s nlerp and
//! recurrence pages), sized by the same rules as the quadratic's ([`Sized`]).

use super::widths::{Intermediate, Sized};
use super::{ConfigError, DatapathConfig, RegId};

fn sz(cfg: &DatapathConfig, r: RegId) -> Sized {
    Sized::of(cfg.formats[r])
}

/// Each intermediate with a static description (the width check names it).
fn list(cfg: &DatapathConfig) -> Vec<(&'static str, &'static str, &'static str, Sized)> {
    let mut v = Vec::new();
    let inp = sz(cfg, RegId::In);
    let dt = sz(cfg, RegId::Dt);
    let mut put = |key, stage, expr, size: Sized| {
        v.push((key, stage, expr, size));
        size
    };
    match cfg.method {
        super::Method::Quadratic => {}
        super::Method::Nlerp => {
            let d = put("dd", "Dl", "Np - Nl", inp.plus(inp));
            put("dle", "Dl", "(Np - Nl)·dt (Dl exact)", d.times(dt));
            let l = sz(cfg, RegId::Lerp);
            put("lde", "pixel", "L + Dl", l.plus(sz(cfg, RegId::Dl)));
            let sq = put("lsq", "pixel", "L.c² (each component)", l.times(l));
            let two = put("ls2", "pixel", "L.x² + L.y²", sq.plus(sq));
            put("me", "pixel", "|L|² (m exact)", two.plus(sq));
            put(
                "nye",
                "pixel",
                "L·ny (N exact)",
                l.times(sz(cfg, RegId::Ny)),
            );
        }
        super::Method::Recurrence => {
            let prod = put("rp", "prep", "Nl.c·Np.c (each component)", inp.times(inp));
            let two = put("rs2", "prep", "Nl.x·Np.x + Nl.y·Np.y", prod.plus(prod));
            put(
                "rs3",
                "prep",
                "r exact: the whole dot product",
                two.plus(prod),
            );
            let r = sz(cfg, RegId::R);
            let rr = put("rr", "sin2", "r·r", r.times(r));
            put(
                "s2e",
                "sin2",
                "1 - r·r (sin2 exact)",
                Sized::constant(1, 0).plus(rr),
            );
            let rn = put("rnl", "sin2", "r·Nl", r.times(inp));
            put("ve", "sin2", "Np - r·Nl (V exact)", inp.plus(rn));
            put(
                "spe",
                "sinp",
                "sin2·isin (sinp exact)",
                sz(cfg, RegId::Sin2).times(sz(cfg, RegId::Isin)),
            );
            let (cx, cy, cz) = (sz(cfg, RegId::Cx), sz(cfg, RegId::Cy), sz(cfg, RegId::Cz));
            let n = super::super::datapath::cordic_iters(cfg) as i32;
            // y·2^-i has i more fraction bits; the widest is the last iteration's
            put(
                "cxe",
                "cordic",
                "x ± y·2^-i",
                cx.plus(cy.scale_pow2(-(n - 1))),
            );
            put(
                "cye",
                "cordic",
                "y ± x·2^-i",
                cy.plus(cx.scale_pow2(-(n - 1))),
            );
            put("cze", "cordic", "z ± atan(2^-i)", cz.plus(cz));
            put("the", "th", "z·dt (th exact)", cz.times(dt));
            put(
                "ke",
                "k",
                "sin·isin (k exact)",
                sz(cfg, RegId::Sin).times(sz(cfg, RegId::Isin)),
            );
            let cn = put("cnl", "N1", "cos·Nl", sz(cfg, RegId::Cos).times(inp));
            let kv = put(
                "kv",
                "N1",
                "k·V",
                sz(cfg, RegId::Ratio).times(sz(cfg, RegId::VecV)),
            );
            put("n1e", "N1", "cos·Nl + k·V (N1 exact)", cn.plus(kv));
            let rn = sz(cfg, RegId::Rn);
            let cr = put(
                "crn",
                "pixel",
                "2c·Rn",
                sz(cfg, RegId::Cos).scale_pow2(1).times(rn),
            );
            put("rne", "pixel", "2c·Rn(k+1) - Rn(k) (Rn exact)", cr.plus(rn));
        }
    }
    v
}

/// The intermediates of a non-quadratic design point (empty for the quadratic).
pub fn intermediates(cfg: &DatapathConfig) -> Vec<Intermediate> {
    list(cfg)
        .into_iter()
        .map(|(key, stage, expr, size)| Intermediate {
            key: key.to_string(),
            stage,
            expr: expr.to_string(),
            size,
        })
        .collect()
}

/// Every intermediate fits the model's 128-bit words.
pub fn check(cfg: &DatapathConfig) -> Result<(), ConfigError> {
    for (_, _, expr, size) in list(cfg) {
        if size.width > 128 {
            return Err(ConfigError::TooWide {
                op: expr,
                bits: size.width,
            });
        }
    }
    Ok(())
}
