//! nlerp's RTL (`crate::datapath`'s nlerp page): setup `dt = ROM(len)`, `Dl = q_Dl((Np −
//! Nl)·dt)`; per pixel `L = q_L(L + Dl)` (pixel 0: `q_L(Nl)`), then one normaliser the load and
//! the advance share: `m = q_m(|L|²)`, `ny = rsqrt(m)`, `N = q_N(L·ny)`, all combinational
//! within the pixel's clock (one pixel per clock, as the model).

use super::{dt_rom, either, views, Arm, Emitter, IterArms, AXES};
use crate::back::net::Nets;
use crate::config::RegId;
use crate::datapath::SetupStep;

pub(super) fn setup_step(e: &impl Emitter, nets: &mut Nets, step: SetupStep) -> Arm {
    let mut arm = Arm::default();
    match step {
        SetupStep::NlerpDt => dt_rom(e, &mut arm),
        SetupStep::NlerpDelta => {
            let dt = nets.view("s_dt", e.fmt(RegId::Dt));
            let nl = views(e, nets, "s", "nl", RegId::In);
            let np = views(e, nets, "s", "np", RegId::In);
            for c in 0..3 {
                let a = AXES[c];
                let dd = nets.add(&format!("dd_{a}"), &np[c], &nl[c], true, "Np - Nl");
                let dle = nets.mul(&format!("dle_{a}"), &dd, &dt, "Dl exact");
                let q = e.quant(nets, &format!("q_dl_{a}"), &dle, RegId::Dl);
                arm.write(format!("s_dl_{a}"), q.bits);
                arm.flag(RegId::Dl, q.ovf);
            }
        }
        other => unreachable!("not an nlerp step: {other:?}"),
    }
    arm
}

pub(super) fn iteration(e: &impl Emitter, nets: &mut Nets) -> IterArms {
    let mut arms = IterArms::default();
    let f = |r| e.fmt(r);
    let nl = views(e, nets, "s", "nl", RegId::In);
    let l = views(e, nets, "it", "l", RegId::Lerp);
    let dl = views(e, nets, "it", "dl", RegId::Dl);
    let wl = f(RegId::Lerp).width();
    // the L this clock normalises: pixel 0's on a load, else the stepped one
    let mut lv = Vec::new();
    for c in 0..3 {
        let a = AXES[c];
        let q0 = e.quant(nets, &format!("q_l0_{a}"), &nl[c], RegId::Lerp);
        let lde = nets.add(&format!("lde_{a}"), &l[c], &dl[c], false, "L exact");
        let ql = e.quant(nets, &format!("q_lde_{a}"), &lde, RegId::Lerp);
        let sel = nets.bits(
            &format!("lsel_{a}"),
            wl,
            &format!("load ? {} : {}", q0.bits, ql.bits),
            "L of this pixel",
        );
        arms.load.write(format!("it_l_{a}"), sel.clone());
        arms.load.write(format!("it_dl_{a}"), format!("s_dl_{a}"));
        arms.advance.write(format!("it_l_{a}"), sel.clone());
        arms.load.flag(RegId::Lerp, q0.ovf);
        arms.advance.flag(RegId::Lerp, ql.ovf);
        lv.push(nets.view(&sel, f(RegId::Lerp)));
    }
    let sq: Vec<_> = (0..3)
        .map(|c| nets.mul(&format!("lsq_{}", AXES[c]), &lv[c], &lv[c], "L.c²"))
        .collect();
    let ls2 = nets.add("ls2", &sq[0], &sq[1], false, "");
    let me = nets.add("me", &ls2, &sq[2], false, "m exact");
    // ny = q_ny(rsqrt(|L|²)) by the per-pixel unit (rows ny_*, its Newton steps unrolled);
    // x <= 0 (L = 0) has none: the unit counts ny_x, ny takes its largest word, counted
    let u = e
        .dp()
        .pixel_rsqrt_unit()
        .expect("nlerp has the per-pixel rsqrt unit");
    let rows = u.rows();
    let qx = e.quant(nets, "q_nyx", &me, rows.x);
    let un = super::rsqrt::unit(e, nets, "ny", u, &qx.bits, None, u.spec().iters);
    let qy = e.quant(nets, "q_ny", &un.out, RegId::Ny);
    let fy = f(RegId::Ny);
    let ok = un.ok.clone();
    let ny = nets.bits(
        "ny_q",
        fy.width(),
        &format!("{ok} ? {} : {}", qy.bits, super::word(fy, fy.max_raw())),
        "ny",
    );
    let nyv = nets.view(&ny, fy);
    let mut flags = vec![
        (rows.x, format!("{} | ~{ok}", qx.ovf)),
        (rows.y0, un.y0.ovf),
        (rows.y, un.ys.ovf),
        (RegId::Ny, either(&ok, &qy.ovf, "1'b1")),
    ];
    for [y2, xy2, yn] in un.newton {
        flags.push((rows.y2, y2.ovf));
        flags.push((rows.xy2, xy2.ovf));
        flags.push((rows.y, yn.ovf));
    }
    for c in 0..3 {
        let a = AXES[c];
        let ne = nets.mul(&format!("nye_{a}"), &lv[c], &nyv, "N exact");
        let qn = e.quant(nets, &format!("q_n_{a}"), &ne, RegId::N);
        arms.load.write(format!("it_n_{a}"), qn.bits.clone());
        arms.advance.write(format!("it_n_{a}"), qn.bits);
        flags.push((RegId::N, qn.ovf));
    }
    arms.load.flags.extend(flags.iter().cloned());
    arms.advance.flags.extend(flags);
    arms
}
