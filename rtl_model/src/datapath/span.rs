//! One span as the datapath receives it: raw input normals and a length.

use super::Datapath;
use crate::config::RegId;
use crate::fixed_point::Fx;

pub type Vec3Raw = [i128; 3];

/// The inputs of one span, raw in the `in` format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct SpanInput {
    pub nl: Vec3Raw,
    pub np: Vec3Raw,
    pub len: u32,
    /// Components that overflowed `in` when this span was quantized from floats.
    pub in_overflows: u8,
}

/// Why a span cannot be fed to the datapath.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpanError {
    #[error("span length {len} is out of range: this design point takes 1 to {max} pixels")]
    Len { len: u64, max: u32 },
    #[error("input {what} has a component that is not a finite number")]
    NotFinite { what: &'static str },
    #[error("input raw value {raw} does not fit the `in` format {fmt}")]
    Raw { raw: i128, fmt: String },
}

impl Datapath {
    pub fn check_len(&self, len: u64) -> Result<u32, SpanError> {
        if len == 0 || len > self.config().max_len as u64 {
            return Err(SpanError::Len {
                len,
                max: self.config().max_len,
            });
        }
        Ok(len as u32)
    }

    /// Whether a span built by hand is one this design point takes: its length in 1 ..=
    /// max_len and its raw inputs in the `in` format (what `span_from_raw` checks).
    pub fn check_input(&self, input: &SpanInput) -> Result<(), SpanError> {
        self.span_from_raw(input.nl, input.np, input.len as u64)
            .map(drop)
    }

    /// A span from float normals, each component rounded to nearest-even into `in` (an
    /// out-of-range component takes the overflow mode's value and is counted).
    pub fn span_from_f64(
        &self,
        nl: [f64; 3],
        np: [f64; 3],
        len: u64,
    ) -> Result<SpanInput, SpanError> {
        let len = self.check_len(len)?;
        let fmt = self.config().formats[RegId::In];
        let mut overflows = 0u8;
        let mut quant = |v: [f64; 3], what: &'static str| -> Result<Vec3Raw, SpanError> {
            let mut out = [0i128; 3];
            for k in 0..3 {
                let (x, o) = Fx::from_f64(v[k], fmt, self.config().overflow)
                    .map_err(|_| SpanError::NotFinite { what })?;
                out[k] = x.raw();
                overflows += o as u8;
            }
            Ok(out)
        };
        let nl = quant(nl, "Nl")?;
        let np = quant(np, "Np")?;
        Ok(SpanInput {
            nl,
            np,
            len,
            in_overflows: overflows,
        })
    }

    /// A span from raw input words (as read from golden vectors).
    pub fn span_from_raw(
        &self,
        nl: Vec3Raw,
        np: Vec3Raw,
        len: u64,
    ) -> Result<SpanInput, SpanError> {
        let len = self.check_len(len)?;
        let fmt = self.config().formats[RegId::In];
        for &raw in nl.iter().chain(np.iter()) {
            if Fx::from_raw(raw, fmt).is_none() {
                return Err(SpanError::Raw {
                    raw,
                    fmt: fmt.to_string(),
                });
            }
        }
        Ok(SpanInput {
            nl,
            np,
            len,
            in_overflows: 0,
        })
    }
}
