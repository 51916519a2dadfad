//! One format per register, and the `--frac F` shorthand that sizes them all.

use super::{ConfigError, RegId};
use crate::fixed_point::Format;
use serde::{Deserialize, Serialize};

/// The format of every register. In TOML, a `[formats]` table keyed by register name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Formats {
    #[serde(rename = "in")]
    pub input: Format,
    pub r: Format,
    pub h: Format,
    pub coef: Format,
    #[serde(rename = "S")]
    pub s: Format,
    #[serde(rename = "G")]
    pub g: Format,
    #[serde(rename = "P")]
    pub p: Format,
    #[serde(rename = "Q")]
    pub q: Format,
    pub dt: Format,
    #[serde(rename = "W")]
    pub w: Format,
    #[serde(rename = "D")]
    pub d: Format,
    #[serde(rename = "N")]
    pub n: Format,
    pub t: Format,
    #[serde(rename = "A")]
    pub a: Format,
}

/// Extra fraction bits W needs over N for spans up to `max_len`: ceil(log2(max_len - 1)), since
/// an error in W0 grows with k (SPEC §4). D needs twice as many (its error grows with k²).
pub fn auto_guard_w(max_len: u32) -> u32 {
    let steps = max_len.saturating_sub(1).max(1);
    32 - (steps - 1).leading_zeros()
}

impl Formats {
    pub fn get(&self, r: RegId) -> Format {
        *self.slot(r)
    }

    pub fn set(&mut self, r: RegId, f: Format) {
        *self.slot_mut(r) = f;
    }

    fn slot(&self, r: RegId) -> &Format {
        match r {
            RegId::In => &self.input,
            RegId::R => &self.r,
            RegId::H => &self.h,
            RegId::Coef => &self.coef,
            RegId::S => &self.s,
            RegId::G => &self.g,
            RegId::P => &self.p,
            RegId::Q => &self.q,
            RegId::Dt => &self.dt,
            RegId::W => &self.w,
            RegId::D => &self.d,
            RegId::N => &self.n,
            RegId::T => &self.t,
            RegId::A => &self.a,
        }
    }

    fn slot_mut(&mut self, r: RegId) -> &mut Format {
        match r {
            RegId::In => &mut self.input,
            RegId::R => &mut self.r,
            RegId::H => &mut self.h,
            RegId::Coef => &mut self.coef,
            RegId::S => &mut self.s,
            RegId::G => &mut self.g,
            RegId::P => &mut self.p,
            RegId::Q => &mut self.q,
            RegId::Dt => &mut self.dt,
            RegId::W => &mut self.w,
            RegId::D => &mut self.d,
            RegId::N => &mut self.n,
            RegId::T => &mut self.t,
            RegId::A => &mut self.a,
        }
    }

    /// The `--frac F` shorthand: every register gets `F` fraction bits and the integer bits its
    /// value range needs (SPEC §4, with ψ up to 90° and some margin beyond); W and N get
    /// `guard_w` extra fraction bits and D gets `guard_d` (default: [`auto_guard_w`] and twice
    /// that). N is the accumulator of W, so it carries W's fraction bits: N += W is then exact
    /// but for overflow, which is what makes forward differencing converge.
    ///
    /// | register | format | range |
    /// |---|---|---|
    /// | in, r, h, Q | s(F+2)fF | [-2, 2) (h is signed: Horner's partial sums are negative) |
    /// | dt, t | u(F+1)fF | [0, 2) |
    /// | coef | s(F+1)fF | [-1, 1) |
    /// | S, G, P | s(F+3)fF | [-4, 4) |
    /// | A | s(F+4)fF | [-8, 8) |
    /// | W | s(F+gw+3)f(F+gw) | [-4, 4) |
    /// | D | s(F+gd+3)f(F+gd) | [-4, 4) |
    /// | N | s(F+gw+2)f(F+gw) | [-2, 2) |
    pub fn from_frac(
        frac: u32,
        guard_w: Option<u32>,
        guard_d: Option<u32>,
        max_len: u32,
    ) -> Result<Formats, ConfigError> {
        if !(1..=60).contains(&frac) {
            return Err(ConfigError::Frac(frac.into()));
        }
        let gw = guard_w.unwrap_or_else(|| auto_guard_w(max_len));
        let gd = guard_d.unwrap_or(2 * gw);
        let f = frac as i32;
        let mk = |reg: RegId, signed: bool, int_bits: i32, extra: u32| {
            let fr = f + extra as i32;
            Format::new(signed, (fr + int_bits) as u32, fr).map_err(|e| ConfigError::Format {
                reg: reg.name().to_string(),
                source: e,
            })
        };
        Ok(Formats {
            input: mk(RegId::In, true, 2, 0)?,
            r: mk(RegId::R, true, 2, 0)?,
            h: mk(RegId::H, true, 2, 0)?,
            coef: mk(RegId::Coef, true, 1, 0)?,
            s: mk(RegId::S, true, 3, 0)?,
            g: mk(RegId::G, true, 3, 0)?,
            p: mk(RegId::P, true, 3, 0)?,
            q: mk(RegId::Q, true, 2, 0)?,
            dt: mk(RegId::Dt, false, 1, 0)?,
            w: mk(RegId::W, true, 3, gw)?,
            d: mk(RegId::D, true, 3, gd)?,
            n: mk(RegId::N, true, 2, gw)?,
            t: mk(RegId::T, false, 1, 0)?,
            a: mk(RegId::A, true, 4, 0)?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guard_bits_follow_the_maximum_length() {
        assert_eq!(auto_guard_w(2), 0);
        assert_eq!(auto_guard_w(3), 1);
        assert_eq!(auto_guard_w(256), 8);
        assert_eq!(auto_guard_w(257), 8);
        assert_eq!(auto_guard_w(258), 9);
    }

    #[test]
    fn frac_14_gives_the_engineers_formats() {
        let f = Formats::from_frac(14, None, None, 256).unwrap();
        assert_eq!(f.input.to_string(), "s16f14");
        assert_eq!(f.w.to_string(), "s25f22");
        assert_eq!(f.d.to_string(), "s33f30");
        assert_eq!(f.n.to_string(), "s24f22");
        for r in RegId::ALL {
            let mut g = f;
            g.set(r, "u3f1".parse().unwrap());
            assert_eq!(g.get(r).to_string(), "u3f1");
        }
    }

    #[test]
    fn too_many_bits_name_the_register() {
        let e = Formats::from_frac(50, None, None, 256).unwrap_err();
        assert!(e.to_string().contains("register D"), "{e}");
        assert!(Formats::from_frac(0, None, None, 256).is_err());
    }
}
