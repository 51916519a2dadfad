//! The optimizer's report: one row per register the design pays for, and a summary.

use serde::Serialize;

/// One register of the answer beside the uniform answer.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct RegisterRow {
    pub register: String,
    /// Whether the search sized it (else its format is fixed by the base design).
    pub free: bool,
    pub format: String,
    /// Its format in the cheapest uniform design that meets the target.
    pub uniform_format: String,
    /// Uniform width minus this width (negative: wider than uniform).
    pub bits_saved: i64,
    /// The target's metric with this register alone restored to its uniform format (empty
    /// where the formats are equal).
    pub restored_error: Option<f64>,
    /// How much of the answer's error above the floor restoring it removes, in percent.
    pub error_share_pct: Option<f64>,
}

/// The answer as a whole.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    pub target: String,
    /// quadratic, nlerp or recurrence.
    pub method: String,
    /// The quadratic's h and iteration (empty for the methods that have none).
    pub h: Option<String>,
    pub iter: Option<String>,
    /// nlerp's and the recurrence's rsqrt unit, `S,I` (empty for the quadratic).
    pub rsqrt: Option<String>,
    pub rounding: String,
    pub overflow: String,
    pub cost_model: String,
    pub cost: u64,
    /// The cheapest uniform design that meets the target: its --frac and cost.
    pub uniform_frac: u32,
    pub uniform_cost: u64,
    /// Cost saved against it, percent.
    pub saving_pct: f64,
    /// The design the search started from: the narrowest uniform --frac on the error floor,
    /// with integer bits from ranges.
    pub floor_frac: u32,
    pub start_cost: u64,
    /// The float algorithm's error (nothing quantized), in the target's metric.
    pub floor_error: f64,
    pub search_max_lsb8: f64,
    pub search_max_ang_deg: f64,
    pub validation_max_lsb8: f64,
    pub validation_max_ang_deg: f64,
    /// The analytic bound on 255·err_vec (empty where not finite).
    pub bound_lsb8: Option<f64>,
    pub steps: u32,
    /// Look-ahead exchanges taken, `+REG/-REG`.
    pub exchanges: String,
    /// Registers given a bit back to pass validation, in order.
    pub repairs: String,
    pub evaluated: u64,
    pub search_workload: String,
    pub validation_workload: String,
}
