//! Which mesh (`--mesh SPEC`, `--workload mesh:SPEC`): an embedded one by name, or an OBJ file.

use super::scene::{self, MAX_LEVEL, MIN_LEVEL};
use super::{obj, Mesh, MeshReport};
use anyhow::bail;
use std::path::PathBuf;

/// `scene` (the default), `sphere[:RINGS]`, `torus[:RINGS]`, or a path to a `.obj` file.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum MeshSpec {
    #[default]
    Scene,
    Sphere(u32),
    Torus(u32),
    File(PathBuf),
}

impl std::str::FromStr for MeshSpec {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> anyhow::Result<MeshSpec> {
        let (name, level) = match s.split_once(':') {
            Some((n, l)) => (n, Some(l)),
            None => (s, None),
        };
        let rings = |default: u32| -> anyhow::Result<u32> {
            let Some(l) = level else { return Ok(default) };
            match l.parse::<u32>() {
                Ok(v) if (MIN_LEVEL..=MAX_LEVEL).contains(&v) => Ok(v),
                _ => bail!("mesh `{s}`: the level `{l}` must be a whole number of rings, {MIN_LEVEL} to {MAX_LEVEL}"),
            }
        };
        Ok(match name {
            "scene" if level.is_none() => MeshSpec::Scene,
            "sphere" => MeshSpec::Sphere(rings(scene::DEFAULT_SPHERE_LEVEL)?),
            "torus" => MeshSpec::Torus(rings(scene::DEFAULT_TORUS_LEVEL)?),
            "" => {
                bail!("mesh ``: name a mesh (scene, sphere[:RINGS], torus[:RINGS]) or an OBJ file")
            }
            _ => MeshSpec::File(PathBuf::from(s)),
        })
    }
}

impl std::fmt::Display for MeshSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshSpec::Scene => write!(f, "scene"),
            MeshSpec::Sphere(l) => write!(f, "sphere:{l}"),
            MeshSpec::Torus(l) => write!(f, "torus:{l}"),
            MeshSpec::File(p) => write!(f, "{}", p.display()),
        }
    }
}

impl MeshSpec {
    /// Build or load the mesh; `flag` names the flag in errors (`--mesh`, `--workload`).
    pub fn load(&self, flag: &str) -> anyhow::Result<(Mesh, MeshReport)> {
        let built = |m: Mesh| {
            let r = MeshReport {
                triangles: m.triangles.len(),
                ..MeshReport::default()
            };
            (m, r)
        };
        Ok(match self {
            MeshSpec::Scene => built(scene::default_scene()),
            MeshSpec::Sphere(l) => built(scene::sphere(*l)),
            MeshSpec::Torus(l) => built(scene::torus(*l)),
            MeshSpec::File(p) => obj::load(p, &format!("{flag} {}", p.display()))?,
        })
    }
}
