//! The setup stage's arithmetic (`spanshade_setup.v`): one case arm per step of the model's
//! schedule ([`crate::datapath::SetupStep`]), each computing its registers from the bank and
//! the overflow flags of its quantizations.

use super::net::{Net, Nets};
use super::verilog::{lit, zeros, Design, Stage, AXES};
use crate::config::{RegId, Sized};
use crate::datapath::SetupStep;
use std::fmt::Write;

impl Design<'_> {
    /// The setup stage's nets, its case arms (one per step) and each step's overflow flags.
    pub(super) fn setup_stage(&self) -> Stage {
        let mut nets = Nets::default();
        let mut seq = String::new(); // the setup stage's case arms
        let mut flags_of: Vec<(String, Vec<(RegId, String)>)> = Vec::new();

        // ---- setup stage: one arm per step, from the model's schedule
        let (coef, coef_overflows) = self.dp.coefficients();
        let n_coef = coef.len().saturating_sub(1);
        let cf = self.f(RegId::Coef);
        let coef_net = |nets: &mut Nets, k: usize| -> Net {
            let raw = cf.from_bit_pattern(cf.bit_pattern(coef[k]));
            let name = format!("c{k}");
            let size = Sized::of(cf);
            nets.bits(
                &format!("{name}_bits"),
                cf.width(),
                &format!("{}'h{}", cf.width(), cf.hex(raw)),
                &format!("coefficient c{k} in {cf}"),
            );
            nets.view(&format!("{name}_bits"), cf);
            Net {
                name: format!("v_{name}_bits"),
                size,
            }
        };
        for (k, step) in self.dp.schedule().iter().enumerate() {
            let mut arm = String::new();
            let mut fl: Vec<(RegId, String)> = Vec::new();
            match step {
                SetupStep::Prep => {
                    let nl: Vec<Net> = AXES
                        .iter()
                        .map(|a| nets.view(&format!("s_nl_{a}"), self.f(RegId::In)))
                        .collect();
                    let np: Vec<Net> = AXES
                        .iter()
                        .map(|a| nets.view(&format!("s_np_{a}"), self.f(RegId::In)))
                        .collect();
                    let rp: Vec<Net> = (0..3)
                        .map(|c| nets.mul(&format!("rp_{}", AXES[c]), &nl[c], &np[c], "Nl.c·Np.c"))
                        .collect();
                    let rs2 = nets.add("rs2", &rp[0], &rp[1], false, "");
                    let rs3 = nets.add("rs3", &rs2, &rp[2], false, "r exact");
                    let qr = self.q(&mut nets, "q_r", &rs3, RegId::R);
                    writeln!(arm, "                s_r <= {};", qr.bits).unwrap();
                    fl.push((RegId::R, qr.ovf));
                    for c in 0..3 {
                        let a = AXES[c];
                        let se = nets.add(&format!("se_{a}"), &nl[c], &np[c], false, "S exact");
                        let qs = self.q(&mut nets, &format!("q_s_{a}"), &se, RegId::S);
                        writeln!(arm, "                s_s_{a} <= {};", qs.bits).unwrap();
                        fl.push((RegId::S, qs.ovf));
                    }
                    let dtw = self.w(RegId::Dt);
                    writeln!(arm, "                s_dt <= dt_rom[{}:0];", dtw - 1).unwrap();
                    fl.push((RegId::Dt, format!("dt_rom[{dtw}]")));
                }
                SetupStep::H(j) if super::rsqrt_h(self.dp.config()).is_some() => {
                    self.rsqrt_step(&mut nets, *j, k as u64 + 1, &mut arm, &mut fl);
                }
                SetupStep::H(j) => {
                    let j = *j;
                    let r = nets.view("s_r", self.f(RegId::R));
                    let acc = if j == 0 {
                        coef_net(&mut nets, n_coef)
                    } else {
                        nets.view("s_h", self.f(RegId::H))
                    };
                    let m = nets.mul(&format!("hm{j}"), &acc, &r, "");
                    let c = coef_net(&mut nets, n_coef - 1 - j);
                    let hs = nets.add(&format!("hs{j}"), &m, &c, false, "h exact");
                    let qh = self.q(&mut nets, &format!("q_h{j}"), &hs, RegId::H);
                    writeln!(arm, "                s_h <= {};", qh.bits).unwrap();
                    fl.push((RegId::H, qh.ovf));
                    if j == 0 && coef_overflows > 0 {
                        fl.push((RegId::Coef, "1'b1".into()));
                    }
                }
                SetupStep::G => {
                    let two = nets.constant("two", 2, 0);
                    let h = nets.view("s_h", self.f(RegId::H));
                    let four_h = Net {
                        name: h.name.clone(),
                        size: h.size.scale_pow2(2),
                    };
                    let k2 = nets.add("k2", &two, &four_h, true, "2 - 4h");
                    for a in AXES {
                        let s = nets.view(&format!("s_s_{a}"), self.f(RegId::S));
                        let ge = nets.mul(&format!("ge_{a}"), &k2, &s, "G exact");
                        let qg = self.q(&mut nets, &format!("q_g_{a}"), &ge, RegId::G);
                        writeln!(arm, "                s_g_{a} <= {};", qg.bits).unwrap();
                        fl.push((RegId::G, qg.ovf));
                    }
                }
                SetupStep::PQ => {
                    for a in AXES {
                        let nl = nets.view(&format!("s_nl_{a}"), self.f(RegId::In));
                        let np = nets.view(&format!("s_np_{a}"), self.f(RegId::In));
                        let g = nets.view(&format!("s_g_{a}"), self.f(RegId::G));
                        let pd = nets.add(&format!("pd_{a}"), &np, &nl, true, "Np - Nl");
                        let pe = nets.add(&format!("pe_{a}"), &pd, &g, true, "P exact");
                        let qp = self.q(&mut nets, &format!("q_p_{a}"), &pe, RegId::P);
                        let qq = self.q(&mut nets, &format!("q_q_{a}"), &nl, RegId::Q);
                        writeln!(arm, "                s_p_{a} <= {};", qp.bits).unwrap();
                        writeln!(arm, "                s_q_{a} <= {};", qq.bits).unwrap();
                        fl.push((RegId::P, qp.ovf));
                        fl.push((RegId::Q, qq.ovf));
                    }
                }
                SetupStep::Diff => {
                    let dt = nets.view("s_dt", self.f(RegId::Dt));
                    for a in AXES {
                        let g = nets.view(&format!("s_g_{a}"), self.f(RegId::G));
                        let p = nets.view(&format!("s_p_{a}"), self.f(RegId::P));
                        let gdt = nets.mul(&format!("gdt_{a}"), &g, &dt, "G·dt");
                        let w0a = nets.add(&format!("w0a_{a}"), &gdt, &p, false, "G·dt + P");
                        let w0e = nets.mul(&format!("w0e_{a}"), &w0a, &dt, "W0 exact");
                        let de = nets.mul(&format!("de_{a}"), &gdt, &dt, "G·dt·dt");
                        let de2 = Net {
                            name: de.name.clone(),
                            size: de.size.scale_pow2(1),
                        };
                        let qw = self.q(&mut nets, &format!("q_w0_{a}"), &w0e, RegId::W);
                        let qd = self.q(&mut nets, &format!("q_d_{a}"), &de2, RegId::D);
                        writeln!(arm, "                s_w0_{a} <= {};", qw.bits).unwrap();
                        writeln!(arm, "                s_d_{a} <= {};", qd.bits).unwrap();
                        fl.push((RegId::W, qw.ovf));
                        fl.push((RegId::D, qd.ovf));
                    }
                }
                other => {
                    // nlerp's and the recurrence's steps: back/method/
                    let m = super::method::setup_step(self, &mut nets, k, *other);
                    for (reg, value) in m.writes {
                        writeln!(arm, "                {reg} <= {value};").unwrap();
                    }
                    fl = m.flags;
                }
            }
            let fname = format!("f_step{}", k + 1);
            writeln!(
                seq,
                "            {}: begin  // {}\n{arm}                s_ovf <= s_ovf | {fname};\n            end",
                lit(self.step_bits(), k as u64 + 1),
                step.name()
            )
            .unwrap();
            flags_of.push((fname, fl));
        }

        Stage {
            nets,
            arms: seq,
            adv: String::new(),
            flags: flags_of,
        }
    }

    /// Step `j` of h by the rsqrt unit (`crate::units::rsqrt`), at step number `step`: j = 0
    /// rounds x = 2 + 2r into rs_x, reads the seed; j >= 1 is Newton step j; the last (j = I)
    /// also writes h = q_h(y·2^-j), or h's largest word (counted) outside the unit's domain.
    fn rsqrt_step(
        &self,
        nets: &mut Nets,
        j: usize,
        step: u64,
        arm: &mut String,
        fl: &mut Vec<(RegId, String)>,
    ) {
        let u = self.rsqrt().expect("an rsqrt h");
        if j == 0 {
            let r = nets.view("s_r", self.f(RegId::R));
            let two = nets.constant("two", 2, 0);
            let r2 = Net {
                name: r.name.clone(),
                size: r.size.scale_pow2(1),
            };
            let x = nets.add("rsqx", &two, &r2, false, "2 + 2r: the rsqrt unit's x exact");
            let qx = self.q(nets, "q_rs_x", &x, RegId::RsX);
            // the unit (a sibling module: see Design::rsqrt_ports) reads the fresh x on this
            // step, rs_x on its Newton steps
            nets.bits(
                "rsq_xin",
                self.w(RegId::RsX),
                &format!(
                    "(step == {}) ? {} : s_rs_x",
                    lit(self.step_bits(), step),
                    qx.bits
                ),
                "the rsqrt unit's x",
            );
            writeln!(arm, "                s_rs_x <= {};", qx.bits).unwrap();
            writeln!(arm, "                s_rs_y0 <= rsq_y0;").unwrap();
            writeln!(arm, "                s_rs_y <= rsq_ys;").unwrap();
            if u.newton() {
                // outside the domain the unit's registers are cleared
                for (reg, fmt) in [("s_rs_y2", RegId::RsY2), ("s_rs_xy2", RegId::RsXy2)] {
                    writeln!(
                        arm,
                        "                {reg} <= rsq_ok ? {reg} : {};",
                        zeros(self.w(fmt))
                    )
                    .unwrap();
                }
            }
            fl.push((RegId::RsX, format!("{} | ~rsq_ok", qx.ovf)));
            fl.push((RegId::RsY0, "rsq_o_y0".into()));
            fl.push((RegId::RsY, "rsq_o_ys".into()));
        } else {
            writeln!(arm, "                s_rs_y2 <= rsq_y2;").unwrap();
            writeln!(arm, "                s_rs_xy2 <= rsq_xy2;").unwrap();
            writeln!(arm, "                s_rs_y <= rsq_yn;").unwrap();
            fl.push((RegId::RsY2, "rsq_o_y2".into()));
            fl.push((RegId::RsXy2, "rsq_o_xy2".into()));
            fl.push((RegId::RsY, "rsq_o_yn".into()));
        }
        if j == u.spec.iters as usize {
            let yo = nets.view("rsq_yo", u.output_format());
            let qh = self.q(nets, "q_h_rsq", &yo, RegId::H);
            let h = self.f(RegId::H);
            writeln!(
                arm,
                "                s_h <= rsq_ok ? {} : {}'h{};  // +inf: h's largest word",
                qh.bits,
                h.width(),
                h.hex(h.max_raw())
            )
            .unwrap();
            fl.push((RegId::H, format!("~rsq_ok | {}", qh.ovf)));
        }
    }
}
