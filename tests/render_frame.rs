//! Rendering one frame: every pixel's colour is the shading of the datapath's own raw output
//! for the span that owns it (bits, not floats, decide), the reference is slerp's, the result
//! is the same at any thread count, and the sRGB encoding is exact.

use rtl_model::config::RegId;
use rtl_model::{Datapath, DatapathConfig};
use spanshade::mesh::scene::default_scene;
use spanshade::mesh::{rasterize, Camera, View};
use spanshade::reference::slerp;
use spanshade::render::frame::{visibility, BACKGROUND};
use spanshade::render::shade::{default_lights, srgb_encode};
use spanshade::render::{render_frame, Shader};
use spanshade::workload::t_of;

fn setup(w: u32, h: u32) -> (spanshade::mesh::Raster, Shader) {
    let m = default_scene();
    let cam = Camera::fit(&m.positions, &View::default(), w, h);
    (
        rasterize(&m, &cam, 256),
        Shader::new(default_lights(), 48.0),
    )
}

#[test]
fn pixels_are_the_shaded_raw_datapath_outputs_of_their_owner_span() {
    let (r, shader) = setup(160, 100);
    let dp = Datapath::new(DatapathConfig::from_frac(10, None, None, 256).unwrap()).unwrap();
    let f = render_frame(&dp, &r, &shader).unwrap();
    let owner = visibility(&r);
    let lsb = dp.format(RegId::N).lsb();
    let mut checked = 0;
    for (k, s) in r.spans.iter().enumerate() {
        let input = dp.span_from_f64(s.nl, s.np, s.len as u64).unwrap();
        let mut out = Vec::new();
        dp.run_span(&input, &mut out);
        assert_eq!(out.len(), s.len as usize);
        for (i, raw) in out.iter().enumerate() {
            let p = (s.y * r.width + s.x0) as usize + i;
            if owner[p] != k as u32 + 1 {
                continue;
            }
            let want = shader.shade(raw.map(|x| x as f64 * lsb));
            let want_ref = shader.shade(slerp(s.nl, s.np, t_of(i as u32, s.len)));
            assert_eq!(f.fixed[3 * p..3 * p + 3], want);
            assert_eq!(f.reference[3 * p..3 * p + 3], want_ref);
            let e = (0..3).map(|c| want[c].abs_diff(want_ref[c])).max().unwrap();
            assert_eq!(f.error[p], Some(e));
            checked += 1;
        }
    }
    assert_eq!(checked as u64, f.stats.covered);
    // Uncovered pixels are background in both images and carry no error.
    for (p, e) in f.error.iter().enumerate() {
        if owner[p] == 0 {
            assert!(e.is_none());
            assert_eq!(f.fixed[3 * p..3 * p + 3], BACKGROUND);
            assert_eq!(f.reference[3 * p..3 * p + 3], BACKGROUND);
        }
    }
    let s = &f.stats;
    assert!(s.covered > 1000 && s.differing <= s.covered);
    assert!(s.p999_levels <= s.max_levels && s.mean_levels <= s.max_levels as f64);
    assert_eq!(s.spans, r.spans.len() as u64);
}

#[test]
fn a_frame_is_the_same_at_any_thread_count() {
    let (r, shader) = setup(200, 120);
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| render_frame(&dp, &r, &shader).unwrap())
    };
    let (a, b) = (run(1), run(3));
    assert!(a.fixed == b.fixed && a.reference == b.reference && a.error == b.error);
    assert_eq!(a.stats, b.stats);
}

#[test]
fn narrower_words_err_more() {
    let (r, shader) = setup(200, 120);
    let levels = |frac: u32| {
        let mut cfg = DatapathConfig::from_frac(frac, None, None, 256).unwrap();
        cfg.h = rtl_model::config::HMethod::Exact;
        let f = render_frame(&Datapath::new(cfg).unwrap(), &r, &shader).unwrap();
        (
            f.stats.max_levels,
            f.stats.differing,
            f.stats.floor_max_levels,
        )
    };
    let (wide, narrow) = (levels(20), levels(7));
    assert!(wide.0 <= 2, "{wide:?}");
    assert!(
        narrow.0 > 4 * wide.0.max(1) && narrow.1 > 4 * wide.1,
        "{wide:?} {narrow:?}"
    );
    // The floor (nothing quantized) does not depend on the widths.
    assert_eq!(wide.2, narrow.2);
}

#[test]
fn srgb_levels_are_exact() {
    let shader = Shader::new(default_lights(), 48.0);
    for k in 0..=200_000u32 {
        let l = k as f64 / 200_000.0;
        let want = (255.0 * srgb_encode(l)).round() as u8;
        assert_eq!(shader.to_srgb8(l), want, "linear {l}");
    }
    assert_eq!(shader.to_srgb8(-0.5), 0);
    assert_eq!(shader.to_srgb8(7.0), 255);
}
