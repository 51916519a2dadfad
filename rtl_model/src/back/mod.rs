//! Hardware back ends: Verilog-2001 of a design point and its self-checking testbench, emitted
//! from the same description the model runs (the register formats, the setup schedule, the
//! intermediate sizes of [`crate::config::intermediates`], the ROM contents the model computes).
//!
//! This module returns text; writing it to files, and running simulators on it, belongs to the
//! caller.

mod bank;
mod method;
mod net;
mod readme;
pub mod rsqrt;
mod stage_iter;
mod stage_setup;
mod testbench;
mod verilog;

pub use readme::{readme, LINT_WAIVERS};
pub use testbench::{testbench, TB_MAX_PIXELS, TB_MAX_SPANS};
pub use verilog::{verilog, verilog_mutant, Mutation};

use crate::config::{HMethod, RTL_MAX_WIDTH};
use crate::Datapath;

/// The top module of the RTL: the unit's ports; it instantiates the stages and holds no logic.
pub const TOP: &str = "spanshade_dp";
/// The setup stage's module: input latch, setup schedule, setup bank (= shadow bank).
pub const SETUP: &str = "spanshade_setup";
/// The iteration stage's module: iteration bank, per-pixel arithmetic, the outputs.
pub const ITER: &str = "spanshade_iter";
/// The rsqrt unit's module (`--h rsqrt:S,I`), instantiated in the top as `u_rsqrt` beside the
/// setup stage it serves.
pub const RSQRT: &str = "spanshade_rsqrt";
pub const RSQRT_INSTANCE: &str = "u_rsqrt";
/// Instance names in the top (the testbench reads the setup bank as `dut.u_setup.s_<word>`).
pub const SETUP_INSTANCE: &str = "u_setup";
pub const ITER_INSTANCE: &str = "u_iter";

/// One module of the RTL, one file each.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Module {
    /// Its file name (`NAME.v`).
    pub file: &'static str,
    /// Its Verilog module name.
    pub name: &'static str,
    /// The part of the datapath it holds, for area reports: `setup`, `iteration`, or `top`
    /// (the top only connects the stages).
    pub stage: &'static str,
    pub text: String,
}

/// A module of the layout, before its text: file, name, stage and what it holds (for the
/// generated README).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModuleInfo {
    pub file: &'static str,
    pub name: &'static str,
    pub stage: &'static str,
    pub what: &'static str,
}

/// The modules of `dp`'s RTL, top last: their files, names and stages (stable: area reports
/// name them).
pub fn layout(dp: &Datapath) -> Vec<ModuleInfo> {
    let mut v = Vec::new();
    if rsqrt_h(dp.config()).is_some() {
        v.push(ModuleInfo {
            file: "spanshade_rsqrt.v",
            name: RSQRT,
            stage: "setup",
            what: "the setup stage's reciprocal square root unit (rtl_model::units::rsqrt; h of \
                   rsqrt:S,I): one clock of \
                   it, combinational (normaliser, seed ROM, one Newton step, output shift); its \
                   registers rs_* are the setup bank's; instantiated in the top as `u_rsqrt`, wired to \
                   the setup stage's `rsq_*` ports",
        });
    }
    v.extend([
        ModuleInfo {
            file: "spanshade_setup.v",
            name: SETUP,
            stage: "setup",
            what: "the input latch, the setup step counter, the setup bank `s_*` (which is also \
                   the shadow bank), the dt ROM and the coefficient constants, every setup step's \
                   arithmetic, `in_ready`",
        },
        ModuleInfo {
            file: "spanshade_iter.v",
            name: ITER,
            stage: "iteration",
            what: "the iteration bank `it_*`, the pixel counter, the per-pixel arithmetic, \
                   `load` (taking the shadow bank) and the unit's outputs",
        },
        ModuleInfo {
            file: "spanshade_dp.v",
            name: TOP,
            stage: "top",
            what: "the unit's ports; instantiates `spanshade_setup` (`u_setup`), \
                   `spanshade_iter` (`u_iter`) and any unit module (`u_rsqrt`) and connects \
                   them; no logic",
        },
    ]);
    v
}

/// The quadratic's rsqrt h, which the `spanshade_rsqrt` module builds (the recurrence's setup
/// unit is its own emitter's, `back/method/rsqrt.rs`).
pub(crate) fn rsqrt_h(cfg: &crate::DatapathConfig) -> Option<crate::units::Rsqrt> {
    match cfg.method {
        crate::config::Method::Quadratic => cfg.h.rsqrt(),
        _ => None,
    }
}

/// Every module of `dp`'s RTL, top last.
pub fn modules(dp: &Datapath) -> Result<Vec<Module>, RtlError> {
    verilog::stage_modules(dp, None)
}

/// [`modules`] with one fault in them (the mutation check).
pub fn modules_mutant(dp: &Datapath, m: Mutation) -> Result<Vec<Module>, RtlError> {
    verilog::stage_modules(dp, Some(m))
}

/// The largest `max_len` the RTL takes: the dt ROM is a case table with one entry per length.
pub const RTL_MAX_LEN: u32 = 1 << 16;

/// Why a design point has no RTL.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RtlError {
    #[error(
        "h method `exact` has no hardware (an f64 square root and divide): \
         use a hardware method, --h cheb2, --h cheb3 or --h poly:c0,c1,..."
    )]
    ExactH,
    #[error(
        "intermediate `{expr}` ({stage}) needs {width} bits, more than the RTL's limit of \
         {RTL_MAX_WIDTH}: narrow those registers or bring their binary points closer"
    )]
    TooWide {
        expr: String,
        stage: &'static str,
        width: u32,
    },
    #[error(
        "max_len {0} is too long for the RTL: its dt ROM is a case table of max_len entries, \
         at most {RTL_MAX_LEN}"
    )]
    MaxLen(u32),
}

/// Whether `dp` can be built: a hardware h method, every intermediate within the width limit,
/// a dt ROM of reasonable size.
pub fn check_buildable(dp: &Datapath) -> Result<(), RtlError> {
    let cfg = dp.config();
    let quadratic = cfg.method == crate::config::Method::Quadratic;
    // h is the quadratic's alone (the other methods carry it unused)
    if quadratic && cfg.h == HMethod::Exact {
        return Err(RtlError::ExactH);
    }
    if cfg.max_len > RTL_MAX_LEN {
        return Err(RtlError::MaxLen(cfg.max_len));
    }
    for i in crate::config::intermediates(cfg) {
        if i.size.width > RTL_MAX_WIDTH {
            return Err(RtlError::TooWide {
                expr: i.expr,
                stage: i.stage,
                width: i.size.width,
            });
        }
    }
    Ok(())
}

/// Lowercase hex of a SHA-256-free digest input: the canonical text of the design point (its
/// TOML), which the golden manifest's `design_sha256` hashes. The hash itself is the caller's
/// (this crate has no hashing dependency); the testbench takes it as a parameter.
pub fn design_text(dp: &Datapath) -> String {
    dp.config().to_toml_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::intermediates;
    use crate::DatapathConfig;

    /// Every intermediate of the widths table is a wire of exactly that width in the RTL.
    #[test]
    fn the_rtl_sizes_every_intermediate_by_the_widths_table() {
        for (h, iter) in [
            ("cheb2", "fdiff"),
            ("cheb3", "horner"),
            ("poly:0.7,-0.3", "fdiff"),
            ("rsqrt:6,2", "fdiff"),
            ("rsqrt:3,0", "horner"),
        ] {
            let cfg = DatapathConfig {
                h: h.parse().unwrap(),
                iter: iter.parse().unwrap(),
                ..DatapathConfig::default()
            };
            let dp = Datapath::new(cfg.clone()).unwrap();
            let v = verilog(&dp).unwrap();
            let table = intermediates(&cfg);
            assert!(table.len() >= 14);
            for i in table {
                if i.key == "rsqo" {
                    // the output shifter: the table sizes it by its input word (rs_y, a
                    // variable binary point); the RTL holds the shifted word at a fixed one
                    continue;
                }
                let decl = |n: &str| format!("wire signed [{}:0] {n} = ", i.size.width - 1);
                let found = v.contains(&decl(&i.key)) || v.contains(&decl(&format!("{}_x", i.key)));
                assert!(
                    found,
                    "{h} {iter}: no {}-bit wire {} ({})",
                    i.size.width, i.key, i.expr
                );
            }
        }
    }

    #[test]
    fn exact_h_and_huge_roms_are_refused_by_name() {
        let dp = Datapath::new(DatapathConfig {
            h: crate::config::HMethod::Exact,
            ..DatapathConfig::default()
        })
        .unwrap();
        let e = verilog(&dp).unwrap_err().to_string();
        assert!(
            e.contains("exact") && e.contains("cheb2") && e.contains("cheb3"),
            "{e}"
        );
        let dp = Datapath::new(DatapathConfig::from_frac(14, None, None, RTL_MAX_LEN + 1).unwrap())
            .unwrap();
        assert_eq!(verilog(&dp), Err(RtlError::MaxLen(RTL_MAX_LEN + 1)));
    }
}
