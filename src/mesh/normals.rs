//! Vertex normals from the faces: each triangle adds its area-weighted normal (the unnormalised
//! cross product) to its three vertices, so large faces count more than slivers.

use super::Mesh;
use crate::reference::vec3::{add, cross, norm, normalize, sub};
use crate::reference::V3;

/// Area-weighted normals of every vertex; a vertex no face touches (or whose faces cancel) gets
/// `None`.
pub fn area_weighted(mesh: &Mesh) -> Vec<Option<V3>> {
    let mut acc = vec![[0.0; 3]; mesh.positions.len()];
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let n = cross(sub(b, a), sub(c, a));
        for &i in t {
            acc[i as usize] = add(acc[i as usize], n);
        }
    }
    acc.into_iter()
        .map(|n| {
            let l = norm(n);
            (l > 0.0 && l.is_finite()).then(|| normalize(n))
        })
        .collect()
}

/// Fill `mesh.normals`: keep the given ones that are usable (finite, non-zero; normalised), and
/// compute the rest. Returns how many were computed.
pub fn complete(mesh: &mut Mesh, given: &[V3]) -> usize {
    let computed = area_weighted(mesh);
    let mut count = 0;
    mesh.normals = (0..mesh.positions.len())
        .map(|i| {
            if let Some(&g) = given.get(i) {
                let l = norm(g);
                if l > 0.0 && l.is_finite() {
                    return normalize(g);
                }
            }
            count += 1;
            // An unreferenced vertex is never drawn; any unit vector will do.
            computed[i].unwrap_or([0.0, 0.0, 1.0])
        })
        .collect();
    count
}
