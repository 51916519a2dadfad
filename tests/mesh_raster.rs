//! The rasterizer: the top-left fill rule (a closed convex mesh covers each pixel once, with no
//! gaps), back-face culling, splitting at the unit's max length, unit end normals, depth.

use spanshade::mesh::scene::{placed, sphere};
use spanshade::mesh::{rasterize, Camera, Mesh, Raster, View};
use spanshade::reference::vec3::norm;
use spanshade::render::frame::visibility;

fn coverage(r: &Raster) -> Vec<u32> {
    let mut c = vec![0u32; (r.width * r.height) as usize];
    for s in &r.spans {
        for x in s.x0..s.x0 + s.len {
            c[(s.y * r.width + x) as usize] += 1;
        }
    }
    c
}

fn view(az: f64, el: f64) -> View {
    View {
        azimuth_deg: az,
        elevation_deg: el,
        distance: None,
    }
}

#[test]
fn a_closed_convex_mesh_covers_each_pixel_once_without_gaps() {
    for (rings, az, el, w, h) in [
        (7, 13.0, 27.0, 97, 89),
        (24, -40.0, 5.0, 160, 120),
        (3, 0.0, 0.0, 64, 64),
    ] {
        let m = sphere(rings);
        let cam = Camera::fit(&m.positions, &view(az, el), w, h);
        let r = rasterize(&m, &cam, 256);
        let c = coverage(&r);
        assert!(
            c.iter().all(|&k| k <= 1),
            "a pixel covered twice (rings {rings})"
        );
        // Each row's covered pixels are one run: no pixel lost on a shared edge.
        let mut covered = 0;
        for y in 0..h as usize {
            let row = &c[y * w as usize..(y + 1) * w as usize];
            let first = row.iter().position(|&k| k == 1);
            let last = row.iter().rposition(|&k| k == 1);
            if let (Some(a), Some(b)) = (first, last) {
                assert!(
                    row[a..=b].iter().all(|&k| k == 1),
                    "gap in row {y} (rings {rings})"
                );
                covered += b + 1 - a;
            }
        }
        assert!(
            covered > (w * h) as usize / 5,
            "the sphere fills the frame: {covered}"
        );
        // From ~3 radii away a camera sees a cap of a third of the sphere: about 2/3 of the
        // faces face away.
        let back = r.stats.back_facing as f64 / r.stats.triangles as f64;
        assert!((0.5..0.8).contains(&back), "back-facing share {back}");
    }
}

#[test]
fn back_faces_are_culled() {
    let m = sphere(16);
    let cam = Camera::fit(&m.positions, &view(30.0, 10.0), 128, 128);
    let front = rasterize(&m, &cam, 256);
    // Wound the other way, the sphere shows its far inside half: the other set of triangles.
    let mut inside = m.clone();
    for t in &mut inside.triangles {
        t.swap(1, 2);
    }
    let back = rasterize(&inside, &cam, 256);
    assert_eq!(
        front.stats.back_facing + back.stats.back_facing,
        m.triangles.len(),
        "every triangle faces exactly one way"
    );
    // The far half is farther: smaller 1/depth at the centre pixel.
    let at_centre = |r: &Raster| {
        r.spans
            .iter()
            .find(|s| s.y == 64 && s.x0 <= 64 && 64 < s.x0 + s.len)
            .map(|s| s.inv_depth(64 - s.x0))
            .unwrap()
    };
    assert!(at_centre(&front) > at_centre(&back));
}

#[test]
fn rows_longer_than_the_unit_are_split_into_spans() {
    let m = sphere(12);
    let cam = Camera::fit(&m.positions, &View::default(), 200, 150);
    let whole = rasterize(&m, &cam, 256);
    let split = rasterize(&m, &cam, 8);
    assert_eq!(whole.stats.split_rows, 0);
    assert!(split.stats.split_rows > 0);
    assert!(split.spans.iter().all(|s| s.len <= 8 && s.len >= 1));
    assert!(split.spans.len() > whole.spans.len());
    assert_eq!(
        coverage(&whole),
        coverage(&split),
        "the same pixels either way"
    );
}

#[test]
fn span_end_normals_are_unit_and_face_the_viewer() {
    let m = sphere(10);
    let cam = Camera::fit(&m.positions, &View::default(), 120, 120);
    let r = rasterize(&m, &cam, 256);
    assert!(!r.spans.is_empty());
    for s in &r.spans {
        for n in [s.nl, s.np] {
            assert!((norm(n) - 1.0).abs() < 1e-12);
            // Interpolated vertex normals of visible faces of a sphere point towards the camera
            // side (camera space +z), give or take the silhouette.
            assert!(n[2] > -0.35, "{n:?}");
        }
    }
}

#[test]
fn the_depth_buffer_keeps_the_nearest_surface() {
    // A small sphere in front of a big one, seen along -z: the centre pixel belongs to the
    // small sphere (first in the mesh or last, either way).
    for small_first in [true, false] {
        let big = sphere(16);
        let small = placed(sphere(16), 0.3, [0.0, 0.0, 1.5]);
        let mut m = Mesh::default();
        if small_first {
            m.append(&small);
            m.append(&big);
        } else {
            m.append(&big);
            m.append(&small);
        }
        let cam = Camera::fit(&m.positions, &view(0.0, 0.0), 101, 101);
        let r = rasterize(&m, &cam, 256);
        let owner = visibility(&r);
        let centre = owner[50 * 101 + 50];
        assert!(centre > 0);
        let s = r.spans[centre as usize - 1];
        let depth = 1.0 / s.inv_depth(50 - s.x0);
        // The small sphere's front is at z = 1.8, the big one's at z = 1.
        let want = cam.eye[2] - 1.8;
        assert!((depth - want).abs() < 0.02, "depth {depth}, want {want}");
    }
}
