//! The datapath's registers, by name: what `--fmt REG=FMT` and `--vary REG.width=..` refer to.

use std::fmt;
use std::str::FromStr;

/// A register (or register group) that has its own format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RegId {
    /// The input normals Nl and Np (both 3-vectors).
    In,
    /// r = Nl·Np.
    R,
    /// h ≈ 1/sqrt(2(1 + r)).
    H,
    /// The polynomial coefficients of h (a ROM).
    Coef,
    /// S = Nl + Np (3-vector).
    S,
    /// The span's coefficients G, P, Q (3-vectors).
    G,
    P,
    Q,
    /// Δt = 1/(len - 1) (from a reciprocal ROM).
    Dt,
    /// The difference engine: W (first difference) and D (second difference), 3-vectors.
    W,
    D,
    /// The output accumulator N (3-vector).
    N,
    /// Horner iteration only: t = i·Δt and A = G·t + P.
    T,
    A,
}

pub const NREG: usize = 14;

impl RegId {
    pub const ALL: [RegId; NREG] = [
        RegId::In,
        RegId::R,
        RegId::H,
        RegId::Coef,
        RegId::S,
        RegId::G,
        RegId::P,
        RegId::Q,
        RegId::Dt,
        RegId::W,
        RegId::D,
        RegId::N,
        RegId::T,
        RegId::A,
    ];

    pub fn index(self) -> usize {
        self as usize
    }

    /// The canonical name, as in `--fmt` and in CSV columns (`fmt_W`).
    pub fn name(self) -> &'static str {
        match self {
            RegId::In => "in",
            RegId::R => "r",
            RegId::H => "h",
            RegId::Coef => "coef",
            RegId::S => "S",
            RegId::G => "G",
            RegId::P => "P",
            RegId::Q => "Q",
            RegId::Dt => "dt",
            RegId::W => "W",
            RegId::D => "D",
            RegId::N => "N",
            RegId::T => "t",
            RegId::A => "A",
        }
    }

    /// Scalars are one word; vectors are three (x, y, z).
    pub fn is_vector(self) -> bool {
        matches!(
            self,
            RegId::In
                | RegId::S
                | RegId::G
                | RegId::P
                | RegId::Q
                | RegId::W
                | RegId::D
                | RegId::N
                | RegId::A
        )
    }
}

impl fmt::Display for RegId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown register `{0}`: expected one of in, r, h, coef, S, G, P, Q, dt, W, D, N, t, A")]
pub struct UnknownRegister(pub String);

impl FromStr for RegId {
    type Err = UnknownRegister;
    /// Names are matched ignoring case (`w` is `W`).
    fn from_str(s: &str) -> Result<Self, UnknownRegister> {
        let t = s.trim();
        RegId::ALL
            .into_iter()
            .find(|r| r.name().eq_ignore_ascii_case(t))
            .ok_or_else(|| UnknownRegister(s.to_string()))
    }
}
