//! The answer to the sweep's question, in words: the error floor, the Pareto front, and the
//! cheapest design point that meets the target.

use super::pareto::cheapest;
use super::row::{SweepRow, Target};
use crate::output::human_f64;
use rtl_model::config::RegId;

/// The answer lines printed under the sweep's table (or to stderr with CSV and JSON).
pub fn answer(rows: &[SweepRow], target: Option<Target>, workload: &str) -> String {
    let mut s = format!("\nworkload: {workload}\n");
    let floor = rows
        .iter()
        .map(|r| r.floor_max_err_vec)
        .fold(f64::INFINITY, f64::min);
    if floor.is_finite() {
        s += &format!(
            "error floor (float algorithm, nothing quantized): max err_vec {} ({} 8-bit levels) at best\n",
            human_f64(floor),
            human_f64(255.0 * floor)
        );
    }
    let front: Vec<&str> = rows
        .iter()
        .filter(|r| r.pareto)
        .map(|r| r.config.as_str())
        .collect();
    s += &format!("Pareto front (cost vs max err_vec): {}\n", front.join(" "));
    if let Some(t) = target {
        let pts: Vec<(u64, f64)> = rows.iter().map(|r| (r.cost(), r.max_err_vec)).collect();
        let meets: Vec<bool> = rows.iter().map(|r| r.meets_target == Some(true)).collect();
        match cheapest(&pts, &meets) {
            Some(i) => {
                let r = &rows[i];
                s += &format!(
                    "cheapest meeting the target ({}): {} ({}), {} {}, max err_vec {} = {} levels, max angle {} deg; N {}, W {}, D {}\n",
                    t.describe(),
                    r.config,
                    r.label,
                    r.cost(),
                    r.cost_unit(),
                    human_f64(r.max_err_vec),
                    human_f64(r.max_err_lsb8),
                    human_f64(r.max_err_ang_deg),
                    r.formats[RegId::N],
                    r.formats[RegId::W],
                    r.formats[RegId::D]
                );
            }
            None => s += &format!("no design point meets the target ({})\n", t.describe()),
        }
    }
    s
}
