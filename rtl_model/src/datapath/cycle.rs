//! The cycle driver: a pure next-state function, committed on each clock edge, and observers
//! that see the registers after every edge (tracing is one; the design never knows).

use super::{Datapath, Regs, SpanInput, SpanOverflow};

/// The unit's inputs during one cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Inputs {
    /// Synchronous reset: the edge clears every register.
    pub rst: bool,
    pub in_valid: bool,
    /// The span offered when `in_valid` (ignored otherwise).
    pub span: SpanInput,
}

/// What the unit did on one edge (combinational signals sampled before it, events at it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Outputs {
    /// `in_ready` during the cycle before the edge.
    pub in_ready: bool,
    /// The offered span was accepted at this edge.
    pub accepted: bool,
    /// A span whose last pixel was in N before this edge: its number and overflow accounting.
    pub done: Option<(u64, SpanOverflow)>,
}

/// The registers after the next edge, from the registers and inputs before it. Pure.
pub fn next_state(dp: &Datapath, cur: &Regs, inp: &Inputs) -> (Regs, Outputs) {
    if inp.rst {
        return (Regs::default(), Outputs::default());
    }
    let mut next = *cur;
    let last_pixel = cur.busy && cur.iter.i + 1 >= cur.iter.len;
    let load = cur.shadow_full && (!cur.busy || last_pixel);
    let in_ready = cur.step == 0 && (!cur.shadow_full || load);
    let accepted = inp.in_valid && in_ready;

    // Iteration stage: reads the current shadow bank before the setup stage overwrites it.
    if load {
        next.iter = dp.load(&cur.setup);
        next.busy = true;
        next.out_valid = true;
    } else if cur.busy && !last_pixel {
        dp.advance(&mut next.iter);
        next.out_valid = true;
    } else {
        next.busy = false;
        next.out_valid = false;
    }
    next.shadow_full = cur.shadow_full && !load;

    // Setup stage.
    let l = dp.setup_latency() as u8;
    if cur.step == 0 {
        if accepted {
            next.setup.latch(&inp.span, cur.next_span);
            next.next_span = cur.next_span + 1;
            next.step = 1;
        }
    } else {
        dp.setup_step(cur.step as usize - 1, &mut next.setup);
        if cur.step == l {
            next.step = 0;
            next.shadow_full = true;
        } else {
            next.step = cur.step + 1;
        }
    }

    let done = last_pixel.then_some((cur.iter.span, cur.iter.ovf));
    (
        next,
        Outputs {
            in_ready,
            accepted,
            done,
        },
    )
}

/// Everything an observer may look at for one edge.
#[derive(Clone, Copy, Debug)]
pub struct CycleView<'a> {
    /// Number of the edge (0 for the first).
    pub cycle: u64,
    pub inputs: &'a Inputs,
    pub outputs: &'a Outputs,
    /// The registers after the edge.
    pub regs: &'a Regs,
}

/// Sees the registers after every edge. Closures are observers.
pub trait Observer {
    fn observe(&mut self, view: &CycleView<'_>);
}

impl<F: FnMut(&CycleView<'_>)> Observer for F {
    fn observe(&mut self, view: &CycleView<'_>) {
        self(view)
    }
}

/// The observer that looks at nothing (tracing off costs nothing: it compiles away).
pub struct NoObserver;

impl Observer for NoObserver {
    #[inline]
    fn observe(&mut self, _: &CycleView<'_>) {}
}

/// The clocked simulator: registers are the only state; each step evaluates, then commits.
pub struct Simulator<'a> {
    dp: &'a Datapath,
    regs: Regs,
    cycle: u64,
}

/// What a stream run did.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct StreamSummary {
    pub cycles: u64,
    pub pixels: u64,
    pub spans_done: u64,
    /// The max-cycles limit stopped the run before every span was done.
    pub truncated: bool,
}

impl<'a> Simulator<'a> {
    pub fn new(dp: &'a Datapath) -> Self {
        Simulator {
            dp,
            regs: Regs::default(),
            cycle: 0,
        }
    }

    pub fn regs(&self) -> &Regs {
        &self.regs
    }

    pub fn cycle(&self) -> u64 {
        self.cycle
    }

    /// One clock edge.
    pub fn step(&mut self, inp: &Inputs, obs: &mut impl Observer) -> Outputs {
        let (next, out) = next_state(self.dp, &self.regs, inp);
        self.regs = next;
        obs.observe(&CycleView {
            cycle: self.cycle,
            inputs: inp,
            outputs: &out,
            regs: &self.regs,
        });
        self.cycle += 1;
        out
    }

    /// Stream `spans` back to back: offer the next span whenever there is one, until every span
    /// is done or `max_cycles` edges have run. The first edge is a reset.
    pub fn run_stream(
        &mut self,
        spans: impl IntoIterator<Item = SpanInput>,
        max_cycles: u64,
        obs: &mut impl Observer,
    ) -> StreamSummary {
        let mut spans = spans.into_iter().peekable();
        let mut sum = StreamSummary::default();
        let mut accepted = 0u64;
        let reset = Inputs {
            rst: true,
            ..Inputs::default()
        };
        if max_cycles == 0 {
            sum.truncated = spans.peek().is_some();
            return sum;
        }
        self.step(&reset, obs);
        sum.cycles = 1;
        while sum.cycles < max_cycles {
            let offer = spans.peek().copied();
            let inp = Inputs {
                rst: false,
                in_valid: offer.is_some(),
                span: offer.unwrap_or_default(),
            };
            let out = self.step(&inp, obs);
            sum.cycles += 1;
            if out.accepted {
                spans.next();
                accepted += 1;
            }
            if out.done.is_some() {
                sum.spans_done += 1;
            }
            if self.regs.out_valid {
                sum.pixels += 1;
            }
            let idle = !self.regs.unit_busy();
            if spans.peek().is_none() && idle && sum.spans_done == accepted {
                return sum;
            }
        }
        sum.truncated = true;
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DatapathConfig;

    /// The documented timing: p0(s) = max(e(s) + L + 1, p0(s-1) + len(s-1)); in_ready low at a
    /// reset edge; busy low one edge after the last pixel.
    #[test]
    fn pixel_zero_follows_the_later_of_setup_and_the_previous_span() {
        for h in ["cheb2", "cheb3"] {
            let cfg = DatapathConfig {
                h: h.parse().unwrap(),
                ..DatapathConfig::default()
            };
            let dp = Datapath::new(cfg).unwrap();
            let l = dp.setup_latency() as u64;
            let lens = [1u32, 1, 2, 9, 3, 1, 20, 7, 8, 2, 40, 1];
            let spans: Vec<SpanInput> = lens
                .iter()
                .map(|&n| {
                    dp.span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], n as u64)
                        .unwrap()
                })
                .collect();
            let (mut acc, mut p0, mut last, mut busy_after) = (vec![], vec![], vec![], vec![]);
            let mut sim = Simulator::new(&dp);
            let out = sim.step(
                &Inputs {
                    rst: true,
                    in_valid: true,
                    span: spans[0],
                },
                &mut NoObserver,
            );
            assert!(!out.in_ready && !out.accepted && !sim.regs().unit_busy());
            let mut obs = |v: &CycleView<'_>| {
                if v.outputs.accepted {
                    acc.push(v.cycle);
                }
                if v.regs.out_valid && v.regs.iter.i == 0 {
                    p0.push(v.cycle);
                }
                if v.regs.out_valid && v.regs.iter.i + 1 == v.regs.iter.len {
                    last.push(v.cycle);
                }
                busy_after.push((v.cycle, v.regs.unit_busy()));
            };
            let sum = sim.run_stream(spans.iter().copied(), 10_000, &mut obs);
            assert!(!sum.truncated);
            assert_eq!(acc.len(), lens.len());
            for s in 0..lens.len() {
                let ready = acc[s] + l + 1;
                let want = if s == 0 {
                    ready
                } else {
                    ready.max(p0[s - 1] + lens[s - 1] as u64)
                };
                assert_eq!(p0[s], want, "{h} span {s}");
                assert_eq!(last[s], p0[s] + lens[s] as u64 - 1);
            }
            // the run's edges start again at 0 with its own reset; busy falls after the last pixel
            let end = *last.last().unwrap();
            let busy = |c: u64| busy_after.iter().find(|(x, _)| *x == c).unwrap().1;
            assert!(busy(end) && !busy(end + 1));
        }
    }
}
