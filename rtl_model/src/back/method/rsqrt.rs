//! One clock of the reciprocal square root unit (`crate::units::rsqrt`, whose page this follows
//! step for step) as combinational nets: the domain test, the normaliser (leading-one position →
//! even shift and j), the seed ROM, Newton datapaths, and the output y·2^-j at a fixed binary
//! point. Every rounding is the unit's rows' quantizer ([`Emitter::quant`]).
//!
//! The recurrence's setup uses it iteratively (one Newton datapath, reading the `s_rs_y`
//! register each clock); nlerp per pixel unrolls its I Newton steps into I datapaths.

use super::Emitter;
use crate::back::net::{Net, Nets, Quantized};
use crate::config::Sized;
use crate::fixed_point::Format;
use crate::units::RsqrtUnit;
use std::fmt::Write;

/// The nets of one evaluation of the unit.
pub(super) struct UnitNets {
    /// x > 0 (the domain); outside it the outputs below are meaningless and their flags 0.
    pub ok: String,
    /// The seed ROM word (in the y0 row) and its overflow flag (gated by `ok`).
    pub y0: Quantized,
    /// The seed rounded into the y row.
    pub ys: Quantized,
    /// Each Newton datapath's y², m·y² and y, in order (flags gated by `ok`).
    pub newton: Vec<[Quantized; 3]>,
    /// The last y (the seed's when there is no Newton datapath) times 2^-j, exact.
    pub out: Net,
}

/// Bits of a counter holding 0 ..= n.
fn bits_for(n: u32) -> u32 {
    (32 - n.leading_zeros()).max(1)
}

/// Gate a flag by `ok`.
fn gated(ok: &str, q: Quantized) -> Quantized {
    Quantized {
        ovf: format!("{ok} & {}", q.ovf),
        ..q
    }
}

/// The unit on the x word `x` (a wire of the x row's width), with `newtons` Newton datapaths:
/// the first reads `y_in` (a y-row word; `None`: the seed), each next one the previous one's y;
/// the output is the last datapath's y, or the seed's where there is none.
/// Names start with `p`.
pub(super) fn unit(
    e: &impl Emitter,
    nets: &mut Nets,
    p: &str,
    u: &RsqrtUnit,
    x: &str,
    y_in: Option<&str>,
    newtons: u32,
) -> UnitNets {
    let rows = u.rows();
    let spec = u.spec();
    let (fx, fy0, fy) = (e.fmt(rows.x), e.fmt(rows.y0), e.fmt(rows.y));
    let w = fx.width();
    let f = fx.frac();
    // domain: a positive word
    let ok = if fx.is_signed() {
        format!("~{x}[{}] & (|{x})", w - 1)
    } else {
        format!("|{x}")
    };
    let ok = nets.bits(&format!("{p}_ok"), 1, &ok, "x > 0");
    // the leading one's position (0 for x = 0), by a priority chain
    let pb = bits_for(w - 1);
    let mut lead = format!("{pb}'d0");
    for b in 1..w {
        lead = format!("{x}[{b}] ? {pb}'d{b} : ({lead})");
    }
    let lead = nets.bits(&format!("{p}_lead"), pb, &lead, "leading one");
    // j = floor((lead - F)/2), m = x·4^-j = x << (W - 1 - F - 2j) read as u(W+1)f(W-1)
    let j_of = |b: i32| (b - f).div_euclid(2);
    let (j_lo, j_hi) = (j_of(0), j_of(w as i32 - 1));
    let jspan = (j_hi - j_lo) as u32;
    let jb = bits_for(jspan);
    let sb = bits_for(w);
    let (sh, jo) = (format!("{p}_shift"), format!("{p}_joff"));
    let rom = format!("{p}_rom");
    // a unit built again (the next clock of an iterative one) declares its tables once
    let tables = !nets.text.contains(&format!("] {rom};"));
    if tables {
        writeln!(
            nets.text,
            "    reg [{}:0] {sh};  // W - 1 - F - 2j\n    reg [{}:0] {jo};  // j - ({j_lo})\n    \
         always @(*) begin\n        case ({lead})",
            sb - 1,
            jb - 1
        )
        .expect("string");
        for b in 0..w as i32 {
            let j = j_of(b);
            writeln!(
                nets.text,
                "            {pb}'d{b}: begin {sh} = {sb}'d{}; {jo} = {jb}'d{}; end",
                w as i32 - 1 - f - 2 * j,
                j - j_lo
            )
            .expect("string");
        }
        writeln!(
        nets.text,
        "            default: begin {sh} = {sb}'d0; {jo} = {jb}'d0; end\n        endcase\n    end"
    )
        .expect("string");
    }
    let m = nets.bits(
        &format!("{p}_m"),
        w + 1,
        &format!("{{1'b0, {x}}} << {sh}"),
        "m = x·4^-j in [1, 4)",
    );
    let mv = nets.view(&m, Format::unsigned(w + 1, w as i32 - 1));
    // the seed ROM, addressed by m's top S bits
    let s = spec.seed_bits;
    let idx = if w + 1 >= s {
        format!("{m}[{}:{}]", w, w + 1 - s)
    } else {
        format!("{{{m}, {}'d0}}", s - w - 1)
    };
    let idx = nets.bits(&format!("{p}_idx"), s, &idx, "seed ROM address");
    let rw = fy0.width();
    if tables {
        writeln!(
            nets.text,
            "    reg [{rw}:0] {rom};  // {{overflow, y0 = 2/(sqrt(a) + sqrt(b))}} in {fy0}\n    \
         always @(*) begin\n        case ({idx})"
        )
        .expect("string");
        for (k, (word, o)) in u.rom().iter().enumerate() {
            let i = spec.first_index() as usize + k;
            let v = ((*o as u128) << rw) | fy0.bit_pattern(*word);
            writeln!(
                nets.text,
                "            {s}'d{i}: {rom} = {}'h{v:x};",
                rw + 1
            )
            .expect("string");
        }
        writeln!(
            nets.text,
            "            default: {rom} = {}'d0;\n        endcase\n    end",
            rw + 1
        )
        .expect("string");
    }
    let y0b = nets.bits(
        &format!("{p}_y0"),
        rw,
        &format!("{rom}[{}:0]", rw - 1),
        "seed",
    );
    let y0 = Quantized {
        bits: y0b.clone(),
        ovf: format!("{ok} & {rom}[{rw}]"),
    };
    let y0v = nets.view(&y0b, fy0);
    let ys = gated(&ok, e.quant(nets, &format!("{p}_ys"), &y0v, rows.y));
    // Newton: y ← y(3 − m·y²)/2
    let three = nets.constant(&format!("{p}_three"), 3, 0);
    // the output reads the seed where there is no Newton datapath
    let mut y = match (y_in, newtons) {
        (Some(y), 1..) => y.to_string(),
        _ => ys.bits.clone(),
    };
    let mut newton = Vec::new();
    for k in 0..newtons {
        let q = format!("{p}_n{k}");
        let yv = nets.view(&y, fy);
        let yy = nets.mul(&format!("{q}_yy"), &yv, &yv, "y·y");
        let y2 = gated(&ok, e.quant(nets, &format!("{q}_y2"), &yy, rows.y2));
        let y2v = nets.view(&y2.bits, e.fmt(rows.y2));
        let xy = nets.mul(&format!("{q}_xy"), &mv, &y2v, "m·y2");
        let xy2 = gated(&ok, e.quant(nets, &format!("{q}_xy2"), &xy, rows.xy2));
        let xy2v = nets.view(&xy2.bits, e.fmt(rows.xy2));
        let t = nets.add(&format!("{q}_t"), &three, &xy2v, true, "3 - m·y2");
        let ty = nets.mul(&format!("{q}_ty"), &t, &yv, "(3 - m·y2)·y");
        let half = Net {
            name: ty.name.clone(),
            size: ty.size.scale_pow2(-1),
        };
        let yn = gated(&ok, e.quant(nets, &format!("{q}_yn"), &half, rows.y));
        y = yn.bits.clone();
        newton.push([y2, xy2, yn]);
    }
    // the output y·2^-j at the binary point of j's largest value: y << (j_hi - j)
    let yv = nets.view(&y, fy);
    let size = Sized {
        width: yv.size.width + jspan,
        frac: yv.size.frac + j_hi,
    };
    let pad = if jspan > 0 {
        format!(
            "{{{{{jspan}{{{}[{}]}}}}, {}}}",
            yv.name,
            yv.size.width - 1,
            yv.name
        )
    } else {
        yv.name.clone()
    };
    let out = super::signed(
        nets,
        &format!("{p}_out"),
        size,
        &format!("{pad} << ({jb}'d{jspan} - {jo})"),
        "y·2^-j",
    );
    UnitNets {
        ok,
        y0,
        ys,
        newton,
        out,
    }
}

/// Setup clock `j` (0 ..= I) of the iterative unit in the setup stage (rows `rs_*`), as the
/// model runs it for rsqrt h and for the recurrence's isin: clock 0 rounds the caller's exact
/// `x` into `rs_x` and reads the seed (the unit's x is that fresh word on this clock, `s_rs_x`
/// on the others); clocks 1 ..= I are Newton steps from `s_rs_y`; clock I also writes
/// `dst = q_dst(y·2^-j)`, or `dst`'s largest word with an overflow where x is outside the
/// domain. `gate` (a 1-bit expression): where low, the unit's input is gated (every `rs_*`
/// cleared, no overflow) and `dst` is 0. `seed_step` is clock 0's value of `step`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn setup_clock(
    e: &impl Emitter,
    nets: &mut Nets,
    u: &RsqrtUnit,
    x: &Net,
    gate: Option<&str>,
    seed_step: u64,
    j: u32,
    dst: crate::config::RegId,
) -> super::Arm {
    let rows = u.rows();
    let iters = u.spec().iters;
    let sb = e.step_bits();
    let qx = e.quant(nets, "rsq_qx", x, rows.x);
    let xw = e.fmt(rows.x).width();
    let ux = nets.bits(
        "rsq_x",
        xw,
        &format!("(step == {sb}'d{seed_step}) ? {} : s_rs_x", qx.bits),
        "the unit's x: the fresh word on the seed clock",
    );
    let un = unit(e, nets, "rsq", u, &ux, Some("s_rs_y"), iters.min(1));
    let ok = un.ok.clone();
    let g = gate.unwrap_or("1'b1");
    let mut arm = super::Arm::default();
    let w = |r| e.fmt(r).width();
    if j == 0 {
        let go = format!("({g} & {ok})");
        arm.write("s_rs_x", format!("{g} ? {} : {}'d0", qx.bits, xw));
        arm.write(
            "s_rs_y0",
            format!("{go} ? {} : {}'d0", un.y0.bits, w(rows.y0)),
        );
        arm.write(
            "s_rs_y",
            format!("{go} ? {} : {}'d0", un.ys.bits, w(rows.y)),
        );
        if iters >= 1 {
            arm.write("s_rs_y2", format!("{go} ? s_rs_y2 : {}'d0", w(rows.y2)));
            arm.write("s_rs_xy2", format!("{go} ? s_rs_xy2 : {}'d0", w(rows.xy2)));
        }
        arm.flag(rows.x, format!("{g} & ({} | ~{ok})", qx.ovf));
        arm.flag(rows.y0, format!("{g} & {}", un.y0.ovf));
        arm.flag(rows.y, format!("{g} & {}", un.ys.ovf));
    } else {
        let [y2, xy2, yn] = &un.newton[0];
        arm.write("s_rs_y2", format!("{ok} ? {} : s_rs_y2", y2.bits));
        arm.write("s_rs_xy2", format!("{ok} ? {} : s_rs_xy2", xy2.bits));
        arm.write("s_rs_y", format!("{ok} ? {} : s_rs_y", yn.bits));
        arm.flag(rows.y2, y2.ovf.clone());
        arm.flag(rows.xy2, xy2.ovf.clone());
        arm.flag(rows.y, yn.ovf.clone());
    }
    if j == iters {
        let fd = e.fmt(dst);
        let qd = e.quant(nets, &format!("rsq_q{}", dst.name()), &un.out, dst);
        let max = super::word(fd, fd.max_raw());
        let value = format!("{ok} ? {} : {max}", qd.bits);
        let (value, flag) = match gate {
            None => (value, format!("({ok} ? {} : 1'b1)", qd.ovf)),
            Some(g) => (
                format!("{g} ? ({value}) : {}'d0", fd.width()),
                format!("{g} & ({ok} ? {} : 1'b1)", qd.ovf),
            ),
        };
        let name = dst.reg().rtl.setup.expect("a setup register").names[0];
        arm.write(format!("s_{name}"), value);
        arm.flag(dst, flag);
    }
    arm
}
