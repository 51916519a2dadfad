//! The batch driver: whole spans, the same arithmetic as the cycle driver, no pipeline control.

use super::iterate::{FdiffLoop, Lanes};
use super::setup_narrow::NarrowSetup;
use super::{Datapath, SetupRegs, SpanInput, SpanOverflow, Vec3Raw};
use crate::config::IterMethod;

impl Datapath {
    /// Run one span: setup, then every pixel. The `len` emitted normals (raw in N's format) are
    /// appended to `out`; returns the span's overflow accounting.
    pub fn run_span(&self, input: &SpanInput, out: &mut Vec<Vec3Raw>) -> SpanOverflow {
        self.run_span_with(input, |n| out.push(*n))
    }

    /// [`run_span`](Self::run_span) on a span checked first ([`Datapath::check_input`]): the
    /// library's way to refuse what the CLI refuses, for inputs built by hand.
    pub fn try_run_span(
        &self,
        input: &SpanInput,
        out: &mut Vec<Vec3Raw>,
    ) -> Result<SpanOverflow, super::SpanError> {
        self.check_input(input)?;
        Ok(self.run_span(input, out))
    }

    /// Run one span, handing each emitted normal (raw in N's format) to `emit` in pixel order.
    /// The input is trusted (see [`try_run_span`](Self::try_run_span)); a span of length 0
    /// has no pixels.
    #[inline]
    pub fn run_span_with(&self, input: &SpanInput, mut emit: impl FnMut(&Vec3Raw)) -> SpanOverflow {
        if input.len == 0 {
            return SpanOverflow::default();
        }
        if let (Some(narrow), IterMethod::Fdiff, true) = (
            &self.narrow,
            self.config().iter,
            self.fdiff != FdiffLoop::Wide,
        ) {
            return self.run_span_narrow(narrow, input, emit);
        }
        let s = self.run_setup(input, 0);
        let mut it = self.load(&s);
        emit(&it.n);
        self.advance_by(&mut it, input.len - 1, emit);
        it.ovf
    }

    /// The whole span in `i64` locals: the narrow setup, then the narrow fdiff loop, with no
    /// register bank built in between (what short spans spend most of their time on).
    #[inline]
    fn run_span_narrow(
        &self,
        narrow: &NarrowSetup,
        input: &SpanInput,
        mut emit: impl FnMut(&Vec3Raw),
    ) -> SpanOverflow {
        let mut ovf = SpanOverflow::default();
        let x = narrow.run(self, input, &mut ovf);
        let cycle = self.pixel_cycle(0);
        let n = [
            narrow.pixel0(x.q[0], &mut ovf, cycle),
            narrow.pixel0(x.q[1], &mut ovf, cycle),
            narrow.pixel0(x.q[2], &mut ovf, cycle),
        ];
        emit(&n.map(|c| c as i128));
        let mut lanes = Lanes { n, w: x.w0, d: x.d };
        let mut i = 0;
        self.fdiff_lanes(&mut lanes, &mut i, &mut ovf, input.len - 1, emit);
        ovf
    }

    /// The setup stage alone: the span's setup registers after its last setup step. In plain
    /// `i64` (or `i128`) where the formats bound every intermediate (`setup_narrow.rs`), else
    /// by the cycle driver's steps.
    #[inline]
    pub fn run_setup(&self, input: &SpanInput, span: u64) -> SetupRegs {
        if let Some(narrow) = &self.narrow {
            return narrow.run_regs(self, input, span);
        }
        self.run_setup_steps(SetupRegs::accept(input, span))
    }

    /// The general setup: the cycle driver's steps, one after another, in `i128`.
    pub fn run_setup_general(&self, input: &SpanInput, span: u64) -> SetupRegs {
        self.run_setup_steps(SetupRegs::accept(input, span))
    }

    fn run_setup_steps(&self, mut s: SetupRegs) -> SetupRegs {
        for k in 0..self.schedule().len() {
            self.setup_step(k, &mut s);
        }
        s
    }
}
