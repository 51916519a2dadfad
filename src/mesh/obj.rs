//! Wavefront OBJ through `tobj`: polygons triangulated, all objects of the file merged into one
//! mesh, materials ignored (the renderer has one material). A statement tobj would skip
//! silently (a typo, free-form geometry) is an error naming its line ([`check_statements`]).

use super::{normals, Mesh, MeshReport};
use crate::reference::V3;
use anyhow::{anyhow, bail, Context};
use std::path::Path;

/// Load `path` (named as `what` in errors, e.g. `--mesh scene.obj`). Missing or malformed files
/// and non-finite coordinates are errors; zero-area faces are dropped and counted; a file left
/// with no faces is an error.
pub fn load(path: &Path, what: &str) -> anyhow::Result<(Mesh, MeshReport)> {
    let bytes = std::fs::read(path).with_context(|| format!("{what}: cannot read"))?;
    parse(&bytes, what)
}

/// The statements read (`v`, `vn`, `f`) and those skipped because they do not change the
/// shape: texture coordinates, parameter-space vertices, object and group names, smoothing and
/// merging groups, materials, points and lines.
const STATEMENTS: &[&str] = &[
    "v", "vn", "f", "vt", "vp", "o", "g", "s", "mg", "mtllib", "usemtl", "l", "p",
];

/// Every statement of the file is one of [`STATEMENTS`] (or a comment): tobj skips any other
/// without a word, and a typo (`vv 1 0 0`) or a free-form surface (`curv`, `surf`) would
/// silently change the mesh.
pub fn check_statements(bytes: &[u8], what: &str) -> anyhow::Result<()> {
    for (i, line) in bytes.split(|&b| b == b'\n').enumerate() {
        let line = String::from_utf8_lossy(line);
        let Some(word) = line.split_whitespace().next() else {
            continue;
        };
        if !word.starts_with('#') && !STATEMENTS.contains(&word) {
            bail!(
                "{what}:{}: unknown OBJ statement `{word}` (read: v, vn, f; skipped: vt, vp, o, g, s, mg, mtllib, usemtl, l, p)",
                i + 1
            );
        }
    }
    Ok(())
}

/// Parse OBJ text already in memory.
pub fn parse(bytes: &[u8], what: &str) -> anyhow::Result<(Mesh, MeshReport)> {
    check_statements(bytes, what)?;
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = std::io::BufReader::new(bytes);
    let (models, _materials) =
        tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::GenericFailure))
            .map_err(|e| anyhow!("{what}: not a valid OBJ file ({e})"))?;
    let mut mesh = Mesh::default();
    let mut given: Vec<V3> = Vec::new();
    let mut any_normals = false;
    for m in &models {
        let base = mesh.positions.len();
        let p = &m.mesh.positions;
        for (k, v) in p.chunks_exact(3).enumerate() {
            if v.iter().any(|x| !x.is_finite()) {
                bail!(
                    "{what}: vertex {} of object `{}` has a coordinate that is not a finite number ({} {} {})",
                    k + 1,
                    m.name,
                    v[0],
                    v[1],
                    v[2]
                );
            }
            mesh.positions.push([v[0], v[1], v[2]]);
        }
        let n = &m.mesh.normals;
        if n.len() == p.len() {
            any_normals = true;
            given.extend(n.chunks_exact(3).map(|v| [v[0], v[1], v[2]]));
        } else {
            // A missing normal: marked unusable, computed below.
            given.extend(std::iter::repeat_n([0.0; 3], p.len() / 3));
        }
        for t in m.mesh.indices.chunks_exact(3) {
            mesh.triangles
                .push([t[0], t[1], t[2]].map(|i| i + base as u32));
        }
    }
    if mesh.triangles.is_empty() {
        bail!("{what}: the file has no faces");
    }
    let degenerate = mesh.drop_degenerate();
    if mesh.triangles.is_empty() {
        bail!("{what}: every face ({degenerate}) has zero area; nothing to draw");
    }
    if !any_normals {
        given.clear();
    }
    let normals_computed = normals::complete(&mut mesh, &given);
    let report = MeshReport {
        triangles: mesh.triangles.len(),
        degenerate,
        normals_computed,
    };
    Ok((mesh, report))
}
