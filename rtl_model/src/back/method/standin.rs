//! SIMULATION-ONLY stand-in of the model's ideal 1/sqrt (`datapath/rsqrt_use.rs`: the f64
//! 1/sqrt(x) of x's exact value, rounded into the destination), in Verilog `real` arithmetic,
//! so that everything around it co-simulates bit-exactly until the methods take the modelled
//! rsqrt unit. It is not hardware: `check_buildable` refuses the methods while it is used.

use super::Emitter;
use crate::back::net::{Net, Nets, Quantized};
use crate::config::RegId;
use crate::fixed_point::Rounding;
use std::fmt::Write;

/// `q_dst(1/sqrt(x))` for `x > 0` (the caller handles `x <= 0`), saturating.
pub(super) fn rsqrt(
    e: &impl Emitter,
    nets: &mut Nets,
    name: &str,
    x: &Net,
    dst: RegId,
) -> Quantized {
    let f = e.fmt(dst);
    let w = f.width();
    let max = f.max_raw();
    let round = match e.dp().config().rounding {
        Rounding::Trunc => String::new(),
        Rounding::Nearest => format!("if ({name}_rf >= 0.5) {name}_rs = {name}_rs + 1.0;"),
        Rounding::Even => format!(
            "if ({name}_rf > 0.5 || ({name}_rf == 0.5 && ({name}_rs - 2.0 * $floor({name}_rs / 2.0)) == 1.0)) {name}_rs = {name}_rs + 1.0;"
        ),
    };
    writeln!(
        nets.text,
        "    reg [{wm}:0] {name}_sq;  // STAND-IN (simulation only): ideal 1/sqrt\n    \
         reg {name}_so;\n    real {name}_rx, {name}_ry, {name}_rs, {name}_rf;\n    \
         always @(*) begin\n        {name}_rx = {x};\n        \
         {name}_rx = {name}_rx / (2.0 ** ({xf}));\n        \
         {name}_sq = {w}'d0; {name}_so = 1'b0;\n        \
         if ({name}_rx > 0.0) begin\n            \
         {name}_ry = (1.0 / $sqrt({name}_rx)) * (2.0 ** ({df}));\n            \
         {name}_rs = $floor({name}_ry);\n            {name}_rf = {name}_ry - {name}_rs;\n            \
         {round}\n            \
         if ({name}_rs > {max}.0) begin {name}_sq = {w}'d{max}; {name}_so = 1'b1; end\n            \
         else {name}_sq = {name}_rs;\n        end\n    end",
        wm = w - 1,
        x = x.name,
        xf = x.size.frac,
        df = f.frac(),
    )
    .expect("string");
    Quantized {
        bits: format!("{name}_sq"),
        ovf: format!("{name}_so"),
    }
}
