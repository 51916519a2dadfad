//! The batch driver: whole spans, the same arithmetic as the cycle driver, no pipeline control.

use super::{Datapath, SetupRegs, SpanInput, SpanOverflow, Vec3Raw};

impl Datapath {
    /// Run one span: setup, then every pixel. The `len` emitted normals (raw in N's format) are
    /// appended to `out`; returns the span's overflow accounting.
    pub fn run_span(&self, input: &SpanInput, out: &mut Vec<Vec3Raw>) -> SpanOverflow {
        let s = self.run_setup(input, 0);
        let mut it = self.load(&s);
        out.push(it.n);
        for _ in 1..input.len {
            self.advance(&mut it);
            out.push(it.n);
        }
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
