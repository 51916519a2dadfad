//! Static check that every exact intermediate of the datapath fits the model's `i128`.
//!
//! It follows the order of operations documented in `crate::datapath` with magnitudes only:
//! a product needs the sum of its operands' magnitude bits, a sum one bit more than its larger
//! aligned operand.

use super::{ConfigError, DatapathConfig, IterMethod, RegId};
use crate::fixed_point::Format;

#[derive(Clone, Copy)]
struct Bits {
    mag: u32,
    frac: i32,
}

fn of(f: Format) -> Bits {
    Bits {
        mag: f.magnitude_bits(),
        frac: f.frac(),
    }
}

fn mul(a: Bits, b: Bits) -> Bits {
    Bits {
        mag: a.mag + b.mag,
        frac: a.frac + b.frac,
    }
}

fn add(a: Bits, b: Bits) -> Bits {
    let f = a.frac.max(b.frac);
    let ma = a.mag as i64 + (f - a.frac) as i64;
    let mb = b.mag as i64 + (f - b.frac) as i64;
    Bits {
        mag: (ma.max(mb) + 1).min(u32::MAX as i64) as u32,
        frac: f,
    }
}

fn fits(op: &'static str, b: Bits) -> Result<Bits, ConfigError> {
    if b.mag > 127 {
        Err(ConfigError::TooWide {
            op,
            bits: b.mag + 1,
        })
    } else {
        Ok(b)
    }
}

pub fn check(cfg: &DatapathConfig) -> Result<(), ConfigError> {
    let f = &cfg.formats;
    let (inp, r, h, coef, s, g, p, dt) = (
        of(f[RegId::In]),
        of(f[RegId::R]),
        of(f[RegId::H]),
        of(f[RegId::Coef]),
        of(f[RegId::S]),
        of(f[RegId::G]),
        of(f[RegId::P]),
        of(f[RegId::Dt]),
    );
    let prod = fits("r = Nl·Np", mul(inp, inp))?;
    // The dot product accumulates from an exact 0·2^0 (`Exact::new(0, 0)`): a product with a
    // negative fraction count is shifted up to 2^0 before it is added.
    let zero = Bits { mag: 0, frac: 0 };
    fits("r = Nl·Np", add(add(add(zero, prod), prod), prod))?;
    if cfg.h.coefficients().is_some() {
        fits("h = c·r + c (first Horner step)", add(mul(coef, r), coef))?;
        fits("h = h·r + c", add(mul(h, r), coef))?;
    }
    fits("S = Nl + Np", add(inp, inp))?;
    let four_h = Bits {
        mag: h.mag,
        frac: h.frac - 2,
    };
    let k = fits("2 - 4h", add(Bits { mag: 2, frac: 0 }, four_h))?;
    fits("G = (2 - 4h)·S", mul(k, s))?;
    fits("P = (Np - Nl) - G", add(add(inp, inp), g))?;
    let gdt = fits("G·dt", mul(g, dt))?;
    fits("W0 = (G·dt + P)·dt", mul(add(gdt, p), dt))?;
    fits("D = 2·G·dt·dt", mul(gdt, dt))?;
    match cfg.iter {
        IterMethod::Fdiff => {
            fits("N + W", add(of(f[RegId::N]), of(f[RegId::W])))?;
            fits("W + D", add(of(f[RegId::W]), of(f[RegId::D])))?;
        }
        IterMethod::Horner => {
            let counter = Bits {
                mag: cfg.counter_bits(),
                frac: 0,
            };
            fits("t = i·dt", mul(counter, dt))?;
            fits("A = G·t + P", add(mul(g, of(f[RegId::T])), p))?;
            fits(
                "N = A·t + Q",
                add(mul(of(f[RegId::A]), of(f[RegId::T])), of(f[RegId::Q])),
            )?;
        }
    }
    Ok(())
}
