//! The paper's claims (SPEC §3) beside this project's measurements, for `spanshade paper`:
//! the accuracy rows ([`claims`]) by dense sampling of the float algorithm
//! (`crate::reference::errors`), and the speed rows ([`speed`]) from the built-in timing.
//!
//! Every `measured` value is computed; only the `paper` column is quoted from the paper.

mod claims;
mod speed;

pub use claims::measure_claims;
pub use speed::{speed_rows, SPEED_NOTE};

use serde::Serialize;

/// The sampling grid of the measurements.
#[derive(Clone, Debug)]
pub struct Grid {
    /// Samples of r on [0, 1] for the h fits.
    pub r_samples: usize,
    /// Span angles ψ from 0 to `max_angle_deg`, inclusive.
    pub psi_samples: usize,
    pub max_angle_deg: f64,
    /// Samples of t on [0, 1], inclusive.
    pub t_samples: usize,
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            r_samples: 100_001,
            psi_samples: 901,
            max_angle_deg: 90.0,
            t_samples: 1001,
        }
    }
}

impl Grid {
    /// Two lines saying where the claims were sampled.
    pub fn describe(&self) -> String {
        format!(
            "grid: r in [0, 1] at {} points; t in [0, 1] at {} points;\n      psi in [0, {}] deg at {} points (step {} deg)",
            self.r_samples,
            self.t_samples,
            self.max_angle_deg,
            self.psi_samples,
            self.max_angle_deg / (self.psi_samples - 1) as f64,
        )
    }
}

#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ClaimRow {
    pub id: String,
    pub claim: String,
    /// The paper's figure, empty where it gives none.
    pub paper: String,
    pub measured: f64,
    /// Whether the measurement meets the paper's figure; `None` where the paper gives none.
    /// Spelled `yes`, `no` or blank only by the exporter.
    #[serde(serialize_with = "crate::output::flags::ser_yes_no_blank")]
    pub holds: Option<bool>,
}
