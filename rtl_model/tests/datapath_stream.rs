//! The pipeline's timing: the documented latency, one pixel per clock for spans longer than the
//! setup latency, and the idle cycles a short span leaves.

use rtl_model::config::{DatapathConfig, HMethod};
use rtl_model::datapath::{CycleView, Simulator, SpanInput};
use rtl_model::Datapath;

/// A small deterministic generator (the test must not depend on the workload code).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn unit(&mut self) -> [f64; 3] {
        loop {
            let v = [0, 1, 2].map(|_| (self.next() % 2001) as f64 / 1000.0 - 1.0);
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 {
                return v.map(|x| x / n);
            }
        }
    }
}

fn random_spans(dp: &Datapath, n: usize, min_len: u32, max_len: u32, seed: u64) -> Vec<SpanInput> {
    let mut g = Lcg(seed);
    (0..n)
        .map(|_| {
            let len = min_len + (g.next() % (max_len - min_len + 1) as u64) as u32;
            dp.span_from_f64(g.unit(), g.unit(), len as u64).unwrap()
        })
        .collect()
}

/// (cycle, span, pixel) of every valid output.
fn outputs(dp: &Datapath, spans: &[SpanInput]) -> Vec<(u64, u64, u32)> {
    let mut seen = Vec::new();
    let mut obs = |v: &CycleView<'_>| {
        if v.regs.out_valid {
            seen.push((v.cycle, v.regs.iter.span, v.regs.iter.i));
        }
    };
    let sum = Simulator::new(dp).run_stream(spans.iter().copied(), u64::MAX, &mut obs);
    assert!(!sum.truncated);
    assert_eq!(sum.spans_done, spans.len() as u64);
    seen
}

#[test]
fn a_thousand_long_spans_stream_at_one_pixel_per_clock() {
    let rsqrt = HMethod::Rsqrt {
        seed_bits: 6,
        iters: 2,
    };
    for h in [HMethod::Exact, HMethod::Cheb2, HMethod::Cheb3, rsqrt] {
        let cfg = DatapathConfig {
            h,
            ..DatapathConfig::default()
        };
        let dp = Datapath::new(cfg).unwrap();
        let l = dp.setup_latency();
        assert_eq!(l, 4 + dp.config().h.steps() as u32);
        let spans = random_spans(&dp, 1000, l + 1, 64, 7);
        let seen = outputs(&dp, &spans);
        let total: u64 = spans.iter().map(|s| s.len as u64).sum();
        assert_eq!(seen.len() as u64, total);
        // edge 0 is the reset, span 0 is accepted at edge 1, its pixel 0 is in N after edge
        // 1 + latency, and then one pixel on every edge with no gap.
        let first = 1 + dp.latency() as u64;
        for (k, &(cycle, _, _)) in seen.iter().enumerate() {
            assert_eq!(cycle, first + k as u64, "pixel {k}");
        }
        // pixels come in span order, each span's counter 0..len
        let mut k = 0;
        for (sid, s) in spans.iter().enumerate() {
            for i in 0..s.len {
                assert_eq!((seen[k].1, seen[k].2), (sid as u64, i));
                k += 1;
            }
        }
    }
}

#[test]
fn short_spans_leave_the_documented_gap() {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    let l = dp.setup_latency();
    for len in 1..=l + 1 {
        let spans = random_spans(&dp, 20, len, len, 11);
        let seen = outputs(&dp, &spans);
        // start of each span: spans after the first start every max(len, L + 1) cycles
        let starts: Vec<u64> = seen.iter().filter(|s| s.2 == 0).map(|s| s.0).collect();
        for w in starts.windows(2) {
            assert_eq!(w[1] - w[0], len.max(l + 1) as u64, "len {len}");
        }
    }
}
