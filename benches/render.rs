//! Rendering speed: a 1024×1024 image of a ~100k-triangle mesh (a 159-ring UV sphere, 100,488
//! triangles, filling the frame) at the default design point, whole and by stage, so the
//! report can say what bounds it. Target (issue #16): the whole render under 2 s on 2 cores.

use criterion::{criterion_group, criterion_main, Criterion};
use rtl_model::{Datapath, DatapathConfig};
use spanshade::mesh::scene::sphere;
use spanshade::mesh::{rasterize, Camera, View};
use spanshade::reference::slerp;
use spanshade::render::canvas::png_bytes;
use spanshade::render::frame::visibility;
use spanshade::render::heatmap::heatmap;
use spanshade::render::shade::default_lights;
use spanshade::render::{render_frame, Shader};
use spanshade::workload::t_of;
use std::hint::black_box;

const SIDE: u32 = 1024;
const RINGS: u32 = 159;

fn render(c: &mut Criterion) {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    let shader = Shader::new(default_lights(), 48.0);
    let mesh = sphere(RINGS);
    assert!(mesh.triangles.len() >= 100_000);
    let cam = Camera::fit(&mesh.positions, &View::default(), SIDE, SIDE);
    let raster = rasterize(&mesh, &cam, dp.config().max_len);
    let mut g = c.benchmark_group("render_1024_100k");
    g.sample_size(10);
    g.bench_function("whole: mesh, raster, frame, two PNGs", |b| {
        b.iter(|| {
            let mesh = sphere(RINGS);
            let cam = Camera::fit(&mesh.positions, &View::default(), SIDE, SIDE);
            let r = rasterize(&mesh, &cam, dp.config().max_len);
            let f = render_frame(&dp, &r, &shader).unwrap();
            let a = png_bytes(f.width, f.height, &f.fixed).unwrap();
            let d = heatmap(&f).png().unwrap();
            black_box((a.len(), d.len()))
        })
    });
    g.bench_function("stage: rasterize", |b| {
        b.iter(|| black_box(rasterize(&mesh, &cam, dp.config().max_len).spans.len()))
    });
    g.bench_function("stage: depth pass", |b| {
        b.iter(|| black_box(visibility(&raster).len()))
    });
    g.bench_function("stage: frame (depth pass + shading pass)", |b| {
        b.iter(|| black_box(render_frame(&dp, &raster, &shader).unwrap().stats.covered))
    });
    // The shading pass's parts, single-threaded over every span.
    g.bench_function("part: datapath, every span (1 thread)", |b| {
        b.iter(|| {
            let mut acc = 0i128;
            for s in &raster.spans {
                let inp = dp.span_from_f64(s.nl, s.np, s.len as u64).unwrap();
                dp.run_span_with(&inp, |n| acc = acc.wrapping_add(n[0]));
            }
            black_box(acc)
        })
    });
    g.bench_function("part: slerp + shade, every pixel (1 thread)", |b| {
        b.iter(|| {
            let mut acc = 0u64;
            for s in &raster.spans {
                for i in 0..s.len {
                    acc += shader.shade(slerp(s.nl, s.np, t_of(i, s.len)))[0] as u64;
                }
            }
            black_box(acc)
        })
    });
    g.finish();
    let px: u64 = raster.spans.iter().map(|s| s.len as u64).sum();
    spanshade::output::stdout::note(&format!(
        "render bench: {} triangles, {} spans, {} span pixels, {}x{}",
        mesh.triangles.len(),
        raster.spans.len(),
        px,
        SIDE,
        SIDE
    ));
}

criterion_group!(benches, render);
criterion_main!(benches);
