//! One format per register, and the `--frac F` shorthand that sizes them all.

use super::registers::{Guard, MinFrac, RegId, NAMES, NREG, REGISTERS};
use super::ConfigError;
use crate::fixed_point::Format;
use serde::de::{self, MapAccess, Visitor};
use serde::ser::SerializeStruct;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::ops::{Index, IndexMut};

/// The format of every register, indexed by [`RegId`]. In TOML, a `[formats]` table keyed by
/// register name, in table order; every register must be given (in a design point's TOML, only
/// those it computes: `config/from_toml.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Formats([Format; NREG]);

/// Extra fraction bits W needs over N for spans up to `max_len`: ceil(log2(max_len - 1)), since
/// an error in W0 grows with k (SPEC §4). D needs twice as many (its error grows with k²).
pub fn auto_guard_w(max_len: u32) -> u32 {
    let steps = max_len.saturating_sub(1).max(1);
    32 - (steps - 1).leading_zeros()
}

impl Index<RegId> for Formats {
    type Output = Format;
    fn index(&self, r: RegId) -> &Format {
        &self.0[r.index()]
    }
}

impl IndexMut<RegId> for Formats {
    fn index_mut(&mut self, r: RegId) -> &mut Format {
        &mut self.0[r.index()]
    }
}

impl Formats {
    pub fn get(&self, r: RegId) -> Format {
        self[r]
    }

    pub fn set(&mut self, r: RegId, f: Format) {
        self[r] = f;
    }

    /// Every register's format, in table order.
    pub fn all(&self) -> &[Format; NREG] {
        &self.0
    }

    /// The `--frac F` shorthand: every register gets `F` fraction bits and the integer bits
    /// its value range needs ([`super::registers::FracRule`] in the register table); W and N get
    /// `guard_w` extra fraction bits and D gets `guard_d` (default: [`auto_guard_w`] and twice
    /// that). N is the accumulator of W, so it carries W's fraction bits: N += W is then exact
    /// but for overflow, which is what makes forward differencing converge.
    ///
    /// With F = 14 and max_len 256: in, r, h s16f14; coef s15f14; S, G, P s17f14; Q s16f14;
    /// dt, t u15f14; A s18f14; W s25f22; D s33f30; N s24f22; the rsqrt unit's rs_x u17f14,
    /// rs_xy2 u16f14, rs_y0, rs_y2, rs_y u15f14; nlerp's per-pixel unit ny_x, ny_y0, ny_y2,
    /// ny_y u23f22, ny_xy2 u24f22 and its output ny u25f22.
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
        let mut formats = [Format::unsigned(1, 0); NREG];
        for (slot, reg) in formats.iter_mut().zip(&REGISTERS) {
            let rule = reg.frac;
            let extra = match rule.guard {
                Guard::None => 0,
                Guard::W => gw,
                Guard::D => gd,
            };
            let fr = frac as i32 + extra as i32;
            *slot = Format::new(rule.signed, fr as u32 + rule.int_bits, fr).map_err(|e| {
                ConfigError::Format {
                    reg: reg.name.to_string(),
                    source: e,
                }
            })?;
        }
        let mut formats = Formats(formats);
        formats.fit_minimums(max_len)?;
        Ok(formats)
    }

    /// Give every register with a [`MinFrac`] floor (dt: the step of the longest span, see
    /// `config::dt`) at least the fraction bits its floor asks for a unit of `max_len`
    /// pixels, keeping its integer bits; a register with enough is unchanged.
    pub fn fit_minimums(&mut self, max_len: u32) -> Result<(), ConfigError> {
        for reg in &REGISTERS {
            let need = match reg.frac.min_frac {
                MinFrac::None => continue,
                MinFrac::StepOfLongestSpan => super::dt_frac_for_any_rounding(max_len) as i32,
            };
            let f = &mut self.0[reg.id.index()];
            if f.frac() < need {
                let int_bits = f.width() as i32 - f.frac();
                *f = Format::new(f.is_signed(), (need + int_bits) as u32, need).map_err(|e| {
                    ConfigError::Format {
                        reg: reg.name.to_string(),
                        source: e,
                    }
                })?;
            }
        }
        Ok(())
    }
}

impl Serialize for Formats {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Formats", NREG)?;
        for (name, f) in NAMES.iter().zip(&self.0) {
            st.serialize_field(name, f)?;
        }
        st.end()
    }
}

/// `[formats]` as written, any register left out (see `config/from_toml.rs` for which may be).
/// Unknown and repeated names are refused.
pub(super) struct PartialFormats(pub(super) [Option<Format>; NREG]);

impl<'de> Deserialize<'de> for PartialFormats {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<PartialFormats, D::Error> {
        struct PartialVisitor;
        impl<'de> Visitor<'de> for PartialVisitor {
            type Value = PartialFormats;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a table of register formats")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<PartialFormats, A::Error> {
                let mut got: [Option<Format>; NREG] = [None; NREG];
                while let Some(key) = map.next_key::<String>()? {
                    let i = NAMES
                        .iter()
                        .position(|n| *n == key)
                        .ok_or_else(|| de::Error::unknown_field(&key, &NAMES))?;
                    if got[i].is_some() {
                        return Err(de::Error::duplicate_field(NAMES[i]));
                    }
                    got[i] = Some(map.next_value()?);
                }
                Ok(PartialFormats(got))
            }
        }
        d.deserialize_struct("Formats", &NAMES, PartialVisitor)
    }
}

/// A `[formats]` table on its own: every register required.
impl<'de> Deserialize<'de> for Formats {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Formats, D::Error> {
        let got = PartialFormats::deserialize(d)?.0;
        let mut out = [Format::unsigned(1, 0); NREG];
        for (i, g) in got.into_iter().enumerate() {
            out[i] = g.ok_or_else(|| de::Error::missing_field(NAMES[i]))?;
        }
        Ok(Formats(out))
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
        let all: Vec<String> = f.all().iter().map(|x| x.to_string()).collect();
        assert_eq!(
            all.join(" "),
            "s16f14 s16f14 s16f14 s15f14 s17f14 s17f14 s17f14 s16f14 u15f14 s25f22 s33f30 \
             s24f22 u15f14 s18f14 u17f14 u15f14 u15f14 u16f14 u15f14 s16f14 s24f22 u26f14 \
             u23f22 s32f30 s32f30 s25f22 s25f22 s32f30 s24f22 s24f22 s25f22 s32f30 s24f22 \
             s32f30 u23f22 u23f22 u23f22 u24f22 u23f22 u25f22"
        );
        for r in RegId::ALL {
            let mut g = f;
            g.set(r, "u3f1".parse().unwrap());
            assert_eq!(g.get(r).to_string(), "u3f1");
            assert_eq!(g[r], g.get(r));
        }
    }

    #[test]
    fn too_many_bits_name_the_register() {
        let e = Formats::from_frac(50, None, None, 256).unwrap_err();
        assert!(e.to_string().contains("register D"), "{e}");
        assert!(Formats::from_frac(0, None, None, 256).is_err());
    }

    #[test]
    fn toml_keys_are_the_register_names_and_all_are_required() {
        #[derive(Serialize, Deserialize)]
        struct Doc {
            formats: Formats,
        }
        let f = Formats::from_frac(14, None, None, 256).unwrap();
        let text = toml::to_string(&Doc { formats: f }).unwrap();
        assert!(
            text.starts_with("[formats]\nin = \"s16f14\"\nr = \"s16f14\"\n"),
            "{text}"
        );
        assert!(text.contains("\nW = \"s25f22\"\n"), "{text}");
        let back: Doc = toml::from_str(&text).unwrap();
        assert_eq!(back.formats, f);
        let missing = text.replace("W = \"s25f22\"\n", "");
        let e = toml::from_str::<Doc>(&missing).err().unwrap().to_string();
        assert!(e.contains("missing field `W`"), "{e}");
        let twice = text.replace("W = \"s25f22\"\n", "W = \"s25f22\"\nW = \"s25f22\"\n");
        assert!(toml::from_str::<Doc>(&twice).is_err());
    }
}
