//! Meshes: OBJ loading (triangulation, normals, bad files), the embedded scenes, and
//! area-weighted normals against the analytic ones.

use spanshade::mesh::normals::area_weighted;
use spanshade::mesh::obj::parse;
use spanshade::mesh::scene::{default_scene, sphere, torus};
use spanshade::mesh::{Mesh, MeshSpec};
use spanshade::reference::vec3::{angle_deg, cross, dot, sub};

const QUAD: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

#[test]
fn polygons_are_triangulated_and_missing_normals_computed() {
    let (m, rep) = parse(QUAD.as_bytes(), "test").unwrap();
    assert_eq!(m.triangles.len(), 2);
    assert_eq!(rep.triangles, 2);
    assert_eq!(rep.degenerate, 0);
    assert_eq!(rep.normals_computed, 4);
    for n in &m.normals {
        assert!(angle_deg(*n, [0.0, 0.0, 1.0]) < 1e-9, "{n:?}");
    }
}

#[test]
fn every_object_of_a_file_is_merged() {
    let text = "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n";
    let (m, rep) = parse(text.as_bytes(), "test").unwrap();
    assert_eq!(rep.triangles, 2);
    assert_eq!(m.positions.len(), 6);
    // The second object's triangle indexes its own vertices (at z = 1).
    let t = m.triangles[1];
    assert!(
        t.iter().all(|&i| m.positions[i as usize][2] == 1.0),
        "{t:?}"
    );
}

#[test]
fn file_normals_are_kept_normalised() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nvn 0 3 4\nvn 1 0 0\nf 1//1 2//2 3//3\n";
    let (m, rep) = parse(text.as_bytes(), "test").unwrap();
    assert_eq!(rep.normals_computed, 0);
    assert_eq!(m.normals[0], [0.0, 0.0, 1.0]);
    assert!((m.normals[1][1] - 0.6).abs() < 1e-15 && (m.normals[1][2] - 0.8).abs() < 1e-15);
    // A zero normal in the file is replaced by the computed one, and counted.
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n";
    let (m, rep) = parse(text.as_bytes(), "test").unwrap();
    assert_eq!(rep.normals_computed, 3);
    assert!(angle_deg(m.normals[0], [0.0, 0.0, 1.0]) < 1e-9);
}

#[test]
fn area_weighting_favours_the_large_face() {
    // Vertex 0 is shared by a big face in z = 0 and a small face tilted 90 degrees (in x = 0).
    let text = "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 -1\nv 0 1 0\nf 1 2 3\nf 1 5 4\n";
    let (m, _) = parse(text.as_bytes(), "test").unwrap();
    let n0 = m.normals[0];
    // Areas 50 and 0.5: the normal leans 0.57 degrees (atan(0.5/50)) off +z.
    let want = (0.5f64 / 50.0).atan().to_degrees();
    assert!(
        (angle_deg(n0, [0.0, 0.0, 1.0]) - want).abs() < 1e-9,
        "{n0:?}"
    );
}

#[test]
fn degenerate_faces_are_dropped_and_counted() {
    let text = format!("{QUAD}v 2 2 2\nf 1 2 2\nf 1 2 5\nf 1 1 1\n");
    // 1 2 5: (0,0,0) (1,0,0) (2,2,2) has area; 1 2 2 and 1 1 1 do not.
    let (m, rep) = parse(text.as_bytes(), "test").unwrap();
    assert_eq!(rep.degenerate, 2);
    assert_eq!(m.triangles.len(), 3);
    // Collinear but distinct vertices: zero area too.
    let (_, rep) = parse(format!("{QUAD}v 2 0 0\nf 1 2 5\n").as_bytes(), "test").unwrap();
    assert_eq!(rep.degenerate, 1);
}

fn err(text: &str) -> String {
    format!(
        "{:#}",
        parse(text.as_bytes(), "--mesh bad.obj").unwrap_err()
    )
}

#[test]
fn bad_files_are_clear_errors() {
    let e = err("v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    assert!(
        e.contains("--mesh bad.obj") && e.contains("no faces"),
        "{e}"
    );
    let e = err("v 0 0 0\nv 1 1 1\nf 1 2 1\n");
    assert!(e.contains("zero area"), "{e}");
    let e = err("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
    assert!(
        e.contains("vertex 2") && e.contains("not a finite number"),
        "{e}"
    );
    let e = err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    assert!(e.contains("not a valid OBJ"), "{e}");
    let e = err("v 0 zero 0\nf 1 1 1\n");
    assert!(e.contains("not a valid OBJ"), "{e}");
    let e = format!(
        "{:#}",
        MeshSpec::File("/nonexistent/x.obj".into())
            .load("--mesh")
            .unwrap_err()
    );
    assert!(
        e.contains("--mesh /nonexistent/x.obj") && e.contains("cannot read"),
        "{e}"
    );
}

#[test]
fn mesh_specs_parse() {
    assert_eq!("scene".parse::<MeshSpec>().unwrap(), MeshSpec::Scene);
    assert_eq!(
        "sphere:40".parse::<MeshSpec>().unwrap(),
        MeshSpec::Sphere(40)
    );
    assert_eq!("torus".parse::<MeshSpec>().unwrap(), MeshSpec::Torus(16));
    assert_eq!(
        "models/bunny.obj".parse::<MeshSpec>().unwrap(),
        MeshSpec::File("models/bunny.obj".into())
    );
    for bad in ["sphere:2", "sphere:x", "torus:99999", ""] {
        assert!(bad.parse::<MeshSpec>().is_err(), "{bad}");
    }
}

/// Every face of a closed embedded mesh winds counter-clockwise seen from outside (its
/// geometric normal agrees with the analytic vertex normals), and none has zero area.
fn check_outward(m: &Mesh) {
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        let g = cross(sub(b, a), sub(c, a));
        assert!(dot(g, g) > 0.0);
        for &i in t {
            assert!(
                dot(g, m.normals[i as usize]) > 0.0,
                "triangle {t:?} winds inward"
            );
        }
    }
    let mut copy = m.clone();
    assert_eq!(copy.drop_degenerate(), 0);
}

#[test]
fn embedded_meshes_are_closed_and_outward() {
    for m in [sphere(3), sphere(12), torus(3), torus(16), default_scene()] {
        check_outward(&m);
    }
    // Sizes: 2·rings segments, fans at the poles.
    assert_eq!(sphere(12).triangles.len(), 4 * 12 * 11);
    assert_eq!(torus(16).triangles.len(), 2 * 32 * 16);
}

fn worst_normal_deg(m: &Mesh) -> f64 {
    area_weighted(m)
        .iter()
        .zip(&m.normals)
        .map(|(c, n)| angle_deg(c.unwrap(), *n))
        .fold(0.0, f64::max)
}

#[test]
fn area_weighted_normals_converge_to_the_analytic_ones() {
    // Measured: sphere 0.945 / 0.470 degrees at 32 / 64 rings (first order: the quads' diagonal
    // split is not symmetric), torus 0.173 / 0.0435 (second order).
    let (s32, s64) = (worst_normal_deg(&sphere(32)), worst_normal_deg(&sphere(64)));
    let (t32, t64) = (worst_normal_deg(&torus(32)), worst_normal_deg(&torus(64)));
    assert!(s64 < 0.5 && s64 < 0.55 * s32, "sphere {s32} -> {s64}");
    assert!(t64 < 0.05 && t64 < 0.3 * t32, "torus {t32} -> {t64}");
}
