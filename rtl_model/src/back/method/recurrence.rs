//! The recurrence's RTL (`crate::datapath`'s recurrence page): setup prep, sin2/V, isin, sinp,
//! the vectoring and rotation CORDIC passes (one shared x, y, z adder-subtractor set, a
//! variable shift by the iteration index and the arctangent ROM), th, cos/sin, k and N1; per
//! pixel the two-vector state `ra`, `rb` with `rb = q_Rn(2c·rb − ra)`.

use super::{add_sub, dot_r, dt_rom, either, signed, views, word, Arm, Emitter, IterArms, AXES};
use crate::back::net::{Net, Nets};
use crate::config::{RegId, Sized};
use crate::datapath::{Cordic, SetupStep};
use crate::fixed_point::Format;
use std::fmt::Write;

fn bit(b: bool) -> &'static str {
    if b {
        "1'b1"
    } else {
        "1'b0"
    }
}

/// The sign bit of a net (high: negative).
fn neg(n: &Net) -> String {
    format!("{}[{}]", n.name, n.size.width - 1)
}

/// Bits of a counter holding 0 ..= n.
fn bits_for(n: u32) -> u32 {
    (32 - n.leading_zeros()).max(1)
}

pub(super) fn setup_step(e: &impl Emitter, nets: &mut Nets, k: usize, step: SetupStep) -> Arm {
    let mut arm = Arm::default();
    // the model's own constants (atan(2^-i), π/2, 1/K_n and their overflow flags)
    let cs = e.dp().cordic();
    let f = |r| e.fmt(r);
    match step {
        SetupStep::RecPrep => {
            dot_r(e, nets, &mut arm);
            dt_rom(e, &mut arm);
        }
        SetupStep::RecSin2 => {
            let r = nets.view("s_r", f(RegId::R));
            let rr = nets.mul("rr", &r, &r, "r·r");
            let one = nets.constant("one", 1, 0);
            let s2e = nets.add("s2e", &one, &rr, true, "sin2 exact");
            let qs = e.quant(nets, "q_sin2", &s2e, RegId::Sin2);
            arm.write("s_sin2", qs.bits);
            arm.flag(RegId::Sin2, qs.ovf);
            let nl = views(e, nets, "s", "nl", RegId::In);
            let np = views(e, nets, "s", "np", RegId::In);
            for c in 0..3 {
                let a = AXES[c];
                let rn = nets.mul(&format!("rnl_{a}"), &r, &nl[c], "r·Nl");
                let ve = nets.add(&format!("ve_{a}"), &np[c], &rn, true, "V exact");
                let qv = e.quant(nets, &format!("q_v_{a}"), &ve, RegId::VecV);
                arm.write(format!("s_v_{a}"), qv.bits);
                arm.flag(RegId::VecV, qv.ovf);
            }
        }
        SetupStep::RecIsin(j) => {
            // isin = rsqrt(sin2) by the setup unit, 0 where sin2 <= 0 (a zero detect gates the
            // unit's input: no overflow counted)
            let s2 = nets.view("s_sin2", f(RegId::Sin2));
            let pos = nets.bits(
                "isin_pos",
                1,
                &format!("~{} & (|{})", neg(&s2), s2.name),
                "sin2 > 0",
            );
            let u = e
                .dp()
                .rsqrt_unit()
                .expect("the recurrence has the setup rsqrt unit");
            let seed_step = (k - j as usize) as u64 + 1;
            arm = super::rsqrt::setup_clock(e, nets, u, &s2, Some(&pos), seed_step, j, RegId::Isin);
        }
        SetupStep::RecSinp => {
            let s2 = nets.view("s_sin2", f(RegId::Sin2));
            let is = nets.view("s_isin", f(RegId::Isin));
            let spe = nets.mul("spe", &s2, &is, "sinp exact");
            let qsp = e.quant(nets, "q_sinp", &spe, RegId::Sinp);
            arm.write("s_sinp", qsp.bits.clone());
            arm.flag(RegId::Sinp, qsp.ovf);
            // the vectoring CORDIC's start: (r, sinψ, 0), or for r < 0 (sinψ, −r, π/2)
            let sp = nets.view(&qsp.bits, f(RegId::Sinp));
            let r = nets.view("s_r", f(RegId::R));
            let rneg = neg(&r);
            let zero = nets.constant("zero", 0, 0);
            let nr = nets.add("negr", &zero, &r, true, "-r");
            let cx_r = e.quant(nets, "q_cx_r", &r, RegId::Cx);
            let cy_sp = e.quant(nets, "q_cy_sp", &sp, RegId::Cy);
            let cx_sp = e.quant(nets, "q_cx_sp", &sp, RegId::Cx);
            let cy_nr = e.quant(nets, "q_cy_nr", &nr, RegId::Cy);
            arm.write("s_cx", either(&rneg, &cx_sp.bits, &cx_r.bits));
            arm.write("s_cy", either(&rneg, &cy_nr.bits, &cy_sp.bits));
            let fz = f(RegId::Cz);
            arm.write("s_cz", either(&rneg, &word(fz, cs.half_pi), &word(fz, 0)));
            arm.flag(RegId::Cx, either(&rneg, &cx_sp.ovf, &cx_r.ovf));
            arm.flag(RegId::Cy, either(&rneg, &cy_nr.ovf, &cy_sp.ovf));
            arm.flag(RegId::Cz, format!("{rneg} & {}", bit(cs.ovf_z)));
        }
        SetupStep::Vector(_) | SetupStep::Rotate(_) => cordic(e, nets, cs, &mut arm),
        SetupStep::RecTheta => {
            let z = nets.view("s_cz", f(RegId::Cz));
            let dt = nets.view("s_dt", f(RegId::Dt));
            let the = nets.mul("the", &z, &dt, "th exact");
            let qth = e.quant(nets, "q_th", &the, RegId::Th);
            arm.write("s_th", qth.bits.clone());
            arm.flag(RegId::Th, qth.ovf);
            // the rotation CORDIC's start: (1/K, 0, z), or above π/2, (0, 1/K, z − π/2)
            let thv = nets.view(&qth.bits, f(RegId::Th));
            let qz = e.quant(nets, "q_thz", &thv, RegId::Cz);
            let zv = nets.view(&qz.bits, f(RegId::Cz));
            let hp = nets.constant("half_pi", cs.half_pi, f(RegId::Cz).frac());
            let cw = zv.size.width.max(hp.size.width);
            let (za, ha) = (nets.extend(&zv, cw, 0), nets.extend(&hp, cw, 0));
            let big = nets.bits(
                "th_big",
                1,
                &format!("{} > {}", za.name, ha.name),
                "z > π/2",
            );
            let zm = nets.add("thzm", &zv, &hp, true, "z - π/2");
            let qzm = e.quant(nets, "q_thzm", &zm, RegId::Cz);
            let (fx, fy) = (f(RegId::Cx), f(RegId::Cy));
            arm.write("s_cz", either(&big, &qzm.bits, &qz.bits));
            arm.write("s_cx", either(&big, &word(fx, 0), &word(fx, cs.inv_gain_x)));
            arm.write("s_cy", either(&big, &word(fy, cs.inv_gain_y), &word(fy, 0)));
            arm.flag(
                RegId::Cz,
                format!("{} | {} | ({big} & {})", qz.ovf, bit(cs.ovf_z), qzm.ovf),
            );
            arm.flag(RegId::Cy, format!("{big} & {}", bit(cs.ovf_y)));
            arm.flag(RegId::Cx, format!("~{big} & {}", bit(cs.ovf_x)));
        }
        SetupStep::RecCosSin => {
            let x = nets.view("s_cx", f(RegId::Cx));
            let y = nets.view("s_cy", f(RegId::Cy));
            let qc = e.quant(nets, "q_cos", &x, RegId::Cos);
            let qs = e.quant(nets, "q_sin", &y, RegId::Sin);
            arm.write("s_cos", qc.bits);
            arm.write("s_sin", qs.bits);
            arm.flag(RegId::Cos, qc.ovf);
            arm.flag(RegId::Sin, qs.ovf);
        }
        SetupStep::RecK => {
            let s = nets.view("s_sin", f(RegId::Sin));
            let is = nets.view("s_isin", f(RegId::Isin));
            let ke = nets.mul("ke", &s, &is, "k exact");
            let qk = e.quant(nets, "q_k", &ke, RegId::Ratio);
            arm.write("s_k", qk.bits);
            arm.flag(RegId::Ratio, qk.ovf);
        }
        SetupStep::RecN1 => {
            let cos = nets.view("s_cos", f(RegId::Cos));
            let kk = nets.view("s_k", f(RegId::Ratio));
            let nl = views(e, nets, "s", "nl", RegId::In);
            let v = views(e, nets, "s", "v", RegId::VecV);
            for c in 0..3 {
                let a = AXES[c];
                let cn = nets.mul(&format!("cnl_{a}"), &cos, &nl[c], "cos·Nl");
                let kv = nets.mul(&format!("kv_{a}"), &kk, &v[c], "k·V");
                let ne = nets.add(&format!("n1e_{a}"), &cn, &kv, false, "N1 exact");
                let qn = e.quant(nets, &format!("q_n1_{a}"), &ne, RegId::N1);
                arm.write(format!("s_n1_{a}"), qn.bits);
                arm.flag(RegId::N1, qn.ovf);
            }
        }
        other => unreachable!("not a recurrence step: {other:?} (step {k})"),
    }
    arm
}

/// One CORDIC iteration, for both passes: with `plus` (vectoring: y >= 0; rotation: z < 0),
/// `x = q_cx(x + y·2^-i)`, `y = q_cy(y − x·2^-i)`, `z = q_cz(z + atan_i)`, else the opposite
/// signs. i is the step counter's distance from the pass's first step; y·2^-i is exact as y
/// shifted left by n − 1 − i at n − 1 more fraction bits.
fn cordic(e: &impl Emitter, nets: &mut Nets, cs: &Cordic, arm: &mut Arm) {
    let dp = e.dp();
    let at = |want: fn(&SetupStep) -> bool| {
        dp.schedule().iter().position(want).expect("a CORDIC pass") as u64 + 1
    };
    let v0 = at(|s| *s == SetupStep::Vector(0));
    let r0 = at(|s| *s == SetupStep::Rotate(0));
    let sb = e.step_bits();
    let n = cs.iters;
    let ib = bits_for(n - 1);
    let (fx, fy, fz) = (e.fmt(RegId::Cx), e.fmt(RegId::Cy), e.fmt(RegId::Cz));
    let x = nets.view("s_cx", fx);
    let y = nets.view("s_cy", fy);
    let z = nets.view("s_cz", fz);
    let rot = nets.bits(
        "cord_rot",
        1,
        &format!("step >= {sb}'d{r0}"),
        "the rotation pass",
    );
    let vi = nets.bits("cord_vi", sb, &format!("step - {sb}'d{v0}"), "");
    let ri = nets.bits("cord_ri", sb, &format!("step - {sb}'d{r0}"), "");
    let ci = nets.bits(
        "cord_i",
        ib,
        &format!("{rot} ? {ri}[{}:0] : {vi}[{}:0]", ib - 1, ib - 1),
        "the iteration index i",
    );
    let plus = nets.bits(
        "cord_plus",
        1,
        &format!("{rot} ? {} : ~{}", neg(&z), neg(&y)),
        "d: add y·2^-i to x",
    );
    // the arctangent ROM, addressed by i (declared once: every CORDIC step shares it)
    if !nets.text.contains(" atan_rom;") {
        atan_rom(nets, cs, fz, &ci, ib);
    }
    let a = nets.view("atan_rom", fz);
    let shifted = |nets: &mut Nets, name: &str, v: &Net| -> Net {
        let size = Sized {
            width: v.size.width + n - 1,
            frac: v.size.frac + n as i32 - 1,
        };
        if n == 1 {
            return v.clone();
        }
        let sh = nets.bits(
            &format!("{name}_sh"),
            ib,
            &format!("{ib}'d{} - {ci}", n - 1),
            "",
        );
        signed(
            nets,
            name,
            size,
            &format!("{{{{{}{{{}}}}}, {}}} << {sh}", n - 1, neg(v), v.name),
            "·2^-i",
        )
    };
    let ys = shifted(nets, "cord_ys", &y);
    let xs = shifted(nets, "cord_xs", &x);
    let cxe = add_sub(nets, "cxe", &x, &ys, &plus, "x ± y·2^-i");
    let cye = add_sub(nets, "cye", &y, &xs, &format!("~{plus}"), "y ∓ x·2^-i");
    let cze = add_sub(nets, "cze", &z, &a, &plus, "z ± atan(2^-i)");
    let qx = e.quant(nets, "q_cxe", &cxe, RegId::Cx);
    let qy = e.quant(nets, "q_cye", &cye, RegId::Cy);
    let qz = e.quant(nets, "q_cze", &cze, RegId::Cz);
    arm.write("s_cx", qx.bits);
    arm.write("s_cy", qy.bits);
    arm.write("s_cz", qz.bits);
    arm.flag(RegId::Cx, qx.ovf);
    arm.flag(RegId::Cy, qy.ovf);
    arm.flag(RegId::Cz, format!("{} | {}", qz.ovf, bit(cs.ovf_z)));
}

/// `atan_rom`: atan(2^-i) raw in cz for i = 0 .. n − 1, addressed by `ci`.
fn atan_rom(nets: &mut Nets, cs: &Cordic, fz: Format, ci: &str, ib: u32) {
    let zw = fz.width();
    writeln!(
        nets.text,
        "    reg [{}:0] atan_rom;  // atan(2^-i) in {fz} (nearest-even)\n    always @(*) begin\n        case ({ci})",
        zw - 1
    )
    .expect("string");
    for (i, a) in cs.atan.iter().enumerate() {
        writeln!(
            nets.text,
            "            {ib}'d{i}: atan_rom = {};",
            word(fz, *a)
        )
        .expect("string");
    }
    writeln!(
        nets.text,
        "            default: atan_rom = {zw}'d0;\n        endcase\n    end"
    )
    .expect("string");
}

/// Per pixel: the load sets `ra = q_Rn(Nl)`, `rb = q_Rn(N1)`, `c = cos`, `N = q_N(ra)`; each
/// step `ra = rb`, `N = q_N(rb)` and, while pixel k + 2 exists, `rb = q_Rn(2c·rb − ra)`.
pub(super) fn iteration(e: &impl Emitter, nets: &mut Nets) -> IterArms {
    let mut arms = IterArms::default();
    let f = |r| e.fmt(r);
    let lw = e.len_bits();
    let more = nets.bits(
        "rec_more",
        1,
        &format!("({{1'b0, i_next}} + {}'d1) < {{1'b0, it_len}}", lw + 1),
        "pixel k + 2 exists",
    );
    let cos = nets.view("it_cos", f(RegId::Cos));
    let two_c = Net {
        name: cos.name.clone(),
        size: cos.size.scale_pow2(1),
    };
    let nl = views(e, nets, "s", "nl", RegId::In);
    let n1 = views(e, nets, "s", "n1", RegId::N1);
    let ra = views(e, nets, "it", "ra", RegId::Rn);
    let rb = views(e, nets, "it", "rb", RegId::Rn);
    let (ld, adv) = (&mut arms.load, &mut arms.advance);
    ld.write("it_cos", "s_cos");
    for c in 0..3 {
        let a = AXES[c];
        let qa = e.quant(nets, &format!("q_ra0_{a}"), &nl[c], RegId::Rn);
        let qb = e.quant(nets, &format!("q_rb0_{a}"), &n1[c], RegId::Rn);
        let av = nets.view(&qa.bits, f(RegId::Rn));
        let qn0 = e.quant(nets, &format!("q_n0_{a}"), &av, RegId::N);
        ld.write(format!("it_ra_{a}"), qa.bits);
        ld.write(format!("it_rb_{a}"), qb.bits);
        ld.write(format!("it_n_{a}"), qn0.bits);
        ld.flag(RegId::Rn, qa.ovf);
        ld.flag(RegId::Rn, qb.ovf);
        ld.flag(RegId::N, qn0.ovf);

        let cr = nets.mul(&format!("crn_{a}"), &two_c, &rb[c], "2c·Rn");
        let re = nets.add(&format!("rne_{a}"), &cr, &ra[c], true, "Rn exact");
        let qr = e.quant(nets, &format!("q_rne_{a}"), &re, RegId::Rn);
        let qn = e.quant(nets, &format!("q_nrb_{a}"), &rb[c], RegId::N);
        adv.write(format!("it_ra_{a}"), format!("it_rb_{a}"));
        adv.write(
            format!("it_rb_{a}"),
            either(&more, &qr.bits, &format!("it_rb_{a}")),
        );
        adv.write(format!("it_n_{a}"), qn.bits);
        adv.flag(RegId::Rn, format!("{more} & {}", qr.ovf));
        adv.flag(RegId::N, qn.ovf);
    }
    arms
}
