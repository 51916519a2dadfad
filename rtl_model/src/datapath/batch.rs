//! The batch driver: whole spans, the same arithmetic as the cycle driver, no pipeline control.

use super::{Datapath, SetupRegs, SpanInput, SpanOverflow, Vec3Raw};

impl Datapath {
    /// Run one span: setup, then every pixel. The `len` emitted normals (raw in N's format) are
    /// appended to `out`; returns the span's overflow accounting.
    pub fn run_span(&self, input: &SpanInput, out: &mut Vec<Vec3Raw>) -> SpanOverflow {
        self.run_span_with(input, |n| out.push(*n))
    }

    /// Run one span, handing each emitted normal (raw in N's format) to `emit` in pixel order.
    #[inline]
    pub fn run_span_with(&self, input: &SpanInput, mut emit: impl FnMut(&Vec3Raw)) -> SpanOverflow {
        let s = self.run_setup(input, 0);
        let mut it = self.load(&s);
        emit(&it.n);
        self.advance_by(&mut it, input.len - 1, emit);
        it.ovf
    }

    /// The setup stage alone: the span's setup registers after its last setup step.
    pub fn run_setup(&self, input: &SpanInput, span: u64) -> SetupRegs {
        let mut s = SetupRegs::accept(input, span);
        for k in 0..self.schedule().len() {
            self.setup_step(k, &mut s);
        }
        s
    }
}
