//! The trace's signal list: which register each VCD variable shows, its scope, and its format.
//! It iterates the register table: every register with a trace group, in listing order.

use rtl_model::config::registers::{in_listing_order, Bank, TraceGroup};
use rtl_model::config::RegId;
use rtl_model::datapath::Regs;
use rtl_model::fixed_point::Format;
use rtl_model::Datapath;

pub use rtl_model::config::registers::AXES;

/// A fixed-point register (one component of it) in the trace.
#[derive(Clone, Debug)]
pub struct RegSignal {
    pub group: TraceGroup,
    pub scope: &'static str,
    pub name: String,
    pub reg: RegId,
    /// 0 for a scalar; 0, 1, 2 for x, y, z.
    pub component: usize,
    pub format: Format,
}

impl RegSignal {
    /// The VCD index range `[W-F-1:-F]`: bit k weighs 2^k, so the binary point is in the file.
    pub fn range(&self) -> (i32, i32) {
        let f = self.format.frac();
        (self.format.width() as i32 - f - 1, -f)
    }

    /// The raw value of this register after an edge, from its group's bank.
    pub fn raw(&self, r: &Regs) -> i128 {
        let words = match self.group.bank() {
            Bank::Setup => r.setup.words(self.reg),
            Bank::Iteration => r.iter.words(self.reg),
        };
        words.expect("a traced register is stored in its group's bank")[self.component]
    }
}

/// Every traced register the design point computes, by trace group (quadratic — setup: r, h, dt, S; rsqrt
/// unit: rs_x, rs_y0, rs_y2, rs_xy2, rs_y; coefficients: the shadow bank's G, P, Q; difference
/// engine: W, D; output: N; nlerp and the recurrence: their own rows), each group in listing
/// order.
pub fn register_signals(dp: &Datapath) -> Vec<RegSignal> {
    let mut v = Vec::new();
    let cfg = dp.config();
    for group in TraceGroup::ALL {
        // a register the design point does not compute (its row's `uses`) is not traced
        let rows = in_listing_order().filter(|r| r.trace == Some(group));
        for r in rows.filter(|r| r.uses.computed(cfg)) {
            for (component, name) in r.component_names(r.name).into_iter().enumerate() {
                v.push(RegSignal {
                    group,
                    scope: group.scope(),
                    name,
                    reg: r.id,
                    component,
                    format: dp.format(r.id),
                });
            }
        }
    }
    v
}

/// Bits of the `len` signal: enough for max_len.
pub fn len_bits(dp: &Datapath) -> u32 {
    32 - dp.config().max_len.leading_zeros()
}
