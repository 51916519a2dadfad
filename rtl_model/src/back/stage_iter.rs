//! The iteration stage's arithmetic (`spanshade_iter.v`): what a load computes (pixel 0 from
//! the shadow bank) and what each further pixel computes, by the design's iteration method.

use super::net::Nets;
use super::verilog::{lit, Design, Stage, AXES};
use crate::config::{IterMethod, Method, RegId};
use crate::fixed_point::Format;
use std::fmt::Write;

impl Design<'_> {
    /// The iteration stage's nets, its load and advance arms and their overflow flags. Its
    /// text reads the setup bank as `s_<word>`; [`super::bank::ports`] makes those ports.
    pub(super) fn iter_stage(&self) -> Stage {
        let cfg = self.dp.config();
        let horner = cfg.iter == IterMethod::Horner;
        let mut nets = Nets::default();
        let mut flags_of: Vec<(String, Vec<(RegId, String)>)> = Vec::new();
        // ---- iteration stage
        let cb = self.counter_bits();
        let mut load_arm = String::new();
        let mut adv_arm = String::new();
        let (pix0_flags, adv_flags);
        if cfg.method != Method::Quadratic {
            // nlerp's and the recurrence's pixels: back/method/
            let m = super::method::iteration(self, &mut nets);
            for (reg, value) in &m.load.writes {
                writeln!(load_arm, "            {reg} <= {value};").unwrap();
            }
            for (reg, value) in &m.advance.writes {
                writeln!(adv_arm, "            {reg} <= {value};").unwrap();
            }
            pix0_flags = m.load.flags;
            adv_flags = m.advance.flags;
        } else if horner {
            // one Horner datapath: on a load it sees the shadow bank and i = 0
            let mux = |nets: &mut Nets, name: &str, w: u32| {
                nets.bits(
                    &format!("hx_{name}"),
                    w,
                    &format!("load ? s_{name} : it_{name}"),
                    "",
                )
            };
            let hdt = mux(&mut nets, "dt", self.w(RegId::Dt));
            let hi = nets.bits("hx_i", cb, &format!("load ? {} : i_inc", lit(cb, 0)), "");
            let iv = nets.view(&hi, Format::unsigned(cb, 0));
            let dtv = nets.view(&hdt, self.f(RegId::Dt));
            let te = nets.mul("te", &iv, &dtv, "t exact");
            let qt = self.q(&mut nets, "q_t", &te, RegId::T);
            let tv = nets.view(&qt.bits, self.f(RegId::T));
            let mut fl = vec![(RegId::T, qt.ovf.clone())];
            for a in AXES {
                let g = mux(&mut nets, &format!("g_{a}"), self.w(RegId::G));
                let p = mux(&mut nets, &format!("p_{a}"), self.w(RegId::P));
                let q = mux(&mut nets, &format!("q_{a}"), self.w(RegId::Q));
                let gv = nets.view(&g, self.f(RegId::G));
                let pv = nets.view(&p, self.f(RegId::P));
                let qv = nets.view(&q, self.f(RegId::Q));
                let gt = nets.mul(&format!("gt_{a}"), &gv, &tv, "G·t");
                let ae = nets.add(&format!("ae_{a}"), &gt, &pv, false, "A exact");
                let qa = self.q(&mut nets, &format!("q_a_{a}"), &ae, RegId::A);
                let av = nets.view(&qa.bits, self.f(RegId::A));
                let at = nets.mul(&format!("at_{a}"), &av, &tv, "A·t");
                let ne = nets.add(&format!("ne_{a}"), &at, &qv, false, "N exact");
                let qn = self.q(&mut nets, &format!("q_n_{a}"), &ne, RegId::N);
                fl.push((RegId::A, qa.ovf));
                fl.push((RegId::N, qn.ovf));
                writeln!(load_arm, "            it_g_{a} <= s_g_{a};").unwrap();
                writeln!(load_arm, "            it_p_{a} <= s_p_{a};").unwrap();
                writeln!(load_arm, "            it_q_{a} <= s_q_{a};").unwrap();
                writeln!(load_arm, "            it_n_{a} <= {};", qn.bits).unwrap();
                writeln!(adv_arm, "            it_n_{a} <= {};", qn.bits).unwrap();
            }
            writeln!(load_arm, "            it_dt <= s_dt;").unwrap();
            pix0_flags = fl.clone();
            adv_flags = fl;
        } else {
            let mut f0 = Vec::new();
            let mut fa = Vec::new();
            for a in AXES {
                let q = nets.view(&format!("s_q_{a}"), self.f(RegId::Q));
                let qn0 = self.q(&mut nets, &format!("q_n0_{a}"), &q, RegId::N);
                let n = nets.view(&format!("it_n_{a}"), self.f(RegId::N));
                let w = nets.view(&format!("it_w_{a}"), self.f(RegId::W));
                let d = nets.view(&format!("it_d_{a}"), self.f(RegId::D));
                let nw = nets.add(&format!("nw_{a}"), &n, &w, false, "N + W");
                let wd = nets.add(&format!("wd_{a}"), &w, &d, false, "W + D");
                let qnw = self.q(&mut nets, &format!("q_nw_{a}"), &nw, RegId::N);
                let qwd = self.q(&mut nets, &format!("q_wd_{a}"), &wd, RegId::W);
                writeln!(load_arm, "            it_n_{a} <= {};", qn0.bits).unwrap();
                writeln!(load_arm, "            it_w_{a} <= s_w0_{a};").unwrap();
                writeln!(load_arm, "            it_d_{a} <= s_d_{a};").unwrap();
                writeln!(adv_arm, "            it_n_{a} <= {};", qnw.bits).unwrap();
                writeln!(adv_arm, "            it_w_{a} <= {};", qwd.bits).unwrap();
                f0.push((RegId::N, qn0.ovf));
                fa.push((RegId::N, qnw.ovf));
                fa.push((RegId::W, qwd.ovf));
            }
            pix0_flags = f0;
            adv_flags = fa;
        }
        flags_of.push(("f_pix0".into(), pix0_flags));
        flags_of.push(("f_pix".into(), adv_flags));

        Stage {
            nets,
            arms: load_arm,
            adv: adv_arm,
            flags: flags_of,
        }
    }
}
