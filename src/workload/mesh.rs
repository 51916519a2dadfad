//! `mesh:SPEC`: spans from rasterizing a mesh, and the flags that say how (image size, view).
//! The same flags serve `sweep --workload mesh:...`, `spans` and `render`.

use super::{SpanF64, Workload};
use crate::mesh::{rasterize, Camera, MeshSpec, Raster, View};
use crate::mesh::{Mesh, MeshReport};
use anyhow::{anyhow, bail};

pub const DEFAULT_SIZE: u32 = 512;
/// Largest image side. A render keeps ~21 bytes a pixel (two images, the error, the depth and
/// owner buffers): 4096² is ~350 MB, so a typo cannot ask for gigabytes.
pub const MAX_SIZE: u32 = 4096;

/// How a mesh is seen: the image size and the camera.
#[derive(clap::Args, Debug, Clone)]
pub struct ViewArgs {
    /// Image width in pixels for mesh workloads and pictures (1 to 4096).
    #[arg(long, default_value_t = DEFAULT_SIZE)]
    pub width: u32,
    /// Image height in pixels for mesh workloads and pictures (1 to 4096).
    #[arg(long, default_value_t = DEFAULT_SIZE)]
    pub height: u32,
    /// Camera of mesh workloads and pictures: azimuth and elevation around the mesh in degrees, optionally its distance in
    /// bounding radii (default: the mesh just fits), AZ,EL[,DIST].
    #[arg(
        long,
        value_name = "AZ,EL[,DIST]",
        default_value = "20,20",
        allow_hyphen_values = true
    )]
    pub view: String,
}

impl Default for ViewArgs {
    fn default() -> Self {
        ViewArgs {
            width: DEFAULT_SIZE,
            height: DEFAULT_SIZE,
            view: "20,20".into(),
        }
    }
}

/// A mesh and how it is seen (`spans`, `render`).
#[derive(clap::Args, Debug, Clone)]
pub struct MeshArgs {
    /// The mesh: scene (a sphere and a torus, embedded), sphere[:RINGS], torus[:RINGS], or a
    /// Wavefront .obj file.
    #[arg(long, value_name = "SPEC", default_value = "scene")]
    pub mesh: String,
    #[command(flatten)]
    pub view: ViewArgs,
}

impl ViewArgs {
    pub fn validate(&self) -> anyhow::Result<View> {
        for (flag, v) in [("--width", self.width), ("--height", self.height)] {
            if v == 0 || v > MAX_SIZE {
                bail!("{flag} {v}: must be 1 to {MAX_SIZE} pixels");
            }
        }
        let parts: Vec<&str> = self.view.split(',').collect();
        if !(2..=3).contains(&parts.len()) {
            bail!("--view `{}`: expected AZ,EL or AZ,EL,DIST", self.view);
        }
        let mut v = [0.0; 3];
        for (k, p) in parts.iter().enumerate() {
            v[k] = p
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| anyhow!("--view `{}`: `{p}` is not a finite number", self.view))?;
        }
        if !(v[1] > -90.0 && v[1] < 90.0) {
            bail!(
                "--view `{}`: the elevation {} must be between -90 and 90 degrees (exclusive)",
                self.view,
                v[1]
            );
        }
        let distance = if parts.len() == 3 {
            if !(v[2] > 1.0 && v[2] <= 1e6) {
                bail!("--view `{}`: the distance {} must be above 1 bounding radius (outside the mesh) and at most 1e6", self.view, v[2]);
            }
            Some(v[2])
        } else {
            None
        };
        Ok(View {
            azimuth_deg: v[0],
            elevation_deg: v[1],
            distance,
        })
    }
}

/// A mesh loaded and a camera fitted to it.
pub struct Scene {
    pub spec: MeshSpec,
    pub mesh: Mesh,
    pub report: MeshReport,
    pub camera: Camera,
}

impl Scene {
    /// Load `spec` (errors name `flag`) and place the camera.
    pub fn load(spec: &str, flag: &str, view: &ViewArgs) -> anyhow::Result<Scene> {
        let v = view.validate()?;
        let spec: MeshSpec = spec.parse().map_err(|e| anyhow!("{flag}: {e}"))?;
        let (mesh, report) = spec.load(flag)?;
        let camera = Camera::fit(&mesh.positions, &v, view.width, view.height);
        Ok(Scene {
            spec,
            mesh,
            report,
            camera,
        })
    }

    pub fn rasterize(&self, max_len: u32) -> Raster {
        rasterize(&self.mesh, &self.camera, max_len)
    }

    /// What a raster left out or a unit would see outside its fit, one line each (for stderr;
    /// empty when nothing is worth saying).
    pub fn raster_notes(raster: &Raster) -> Vec<String> {
        let st = &raster.stats;
        let mut notes = Vec::new();
        if st.behind_near > 0 {
            notes.push(format!(
                "note: {} triangles reach behind the camera and were dropped (move it back: --view AZ,EL,DIST)",
                st.behind_near
            ));
        }
        if st.zero_normal > 0 {
            notes.push(format!(
                "note: {} spans were dropped: their interpolated end normal is zero (opposite vertex normals)",
                st.zero_normal
            ));
        }
        let wide = raster
            .spans
            .iter()
            .filter(|s| crate::reference::vec3::dot(s.nl, s.np) < 0.0)
            .count();
        if wide > 0 {
            notes.push(format!(
                "warning: {wide} spans are wider than 90 degrees, outside the Chebyshev fit of h (r in [0, 1])"
            ));
        }
        notes
    }

    /// One line: the mesh, what was dropped, the image.
    pub fn describe(&self) -> String {
        format!(
            "mesh {}: {} triangles{}{}, {}x{} px",
            self.spec,
            self.report.triangles,
            if self.report.degenerate > 0 {
                format!(" ({} zero-area dropped)", self.report.degenerate)
            } else {
                String::new()
            },
            if self.report.normals_computed > 0 {
                format!(", {} vertex normals computed", self.report.normals_computed)
            } else {
                String::new()
            },
            self.camera.width,
            self.camera.height
        )
    }
}

/// The spans of a rasterized mesh as a sweep workload (every front-facing span, hidden or not:
/// the unit shades them all before the depth test).
pub struct MeshWorkload {
    description: String,
    spans: Vec<SpanF64>,
    max_angle_deg: f64,
    max_len: u32,
}

impl MeshWorkload {
    pub fn new(spec: &str, view: &ViewArgs, max_len: u32) -> anyhow::Result<MeshWorkload> {
        let scene = Scene::load(spec, "--workload", view)?;
        let raster = scene.rasterize(max_len);
        for n in Scene::raster_notes(&raster) {
            crate::output::stdout::note(&n);
        }
        if raster.spans.is_empty() {
            bail!(
                "--workload mesh:{spec}: no span is visible from --view {}",
                view.view
            );
        }
        let spans: Vec<SpanF64> = raster
            .spans
            .iter()
            .map(|s| SpanF64 {
                nl: s.nl,
                np: s.np,
                len: s.len,
            })
            .collect();
        let max_angle_deg = spans
            .iter()
            .map(|s| crate::reference::vec3::angle_deg(s.nl, s.np))
            .fold(0.0, f64::max);
        let longest = spans.iter().map(|s| s.len).max().unwrap_or(1);
        Ok(MeshWorkload {
            description: format!("{}, {} spans", scene.describe(), spans.len()),
            spans,
            max_angle_deg,
            max_len: longest.max(2).min(max_len.max(2)),
        })
    }
}

impl Workload for MeshWorkload {
    fn describe(&self) -> String {
        self.description.clone()
    }
    fn max_angle_deg(&self) -> f64 {
        self.max_angle_deg
    }
    fn max_len(&self) -> u32 {
        self.max_len
    }
    fn spans(&self) -> Vec<SpanF64> {
        self.spans.clone()
    }
    fn stream(&self) -> Box<dyn Iterator<Item = SpanF64> + Send + '_> {
        Box::new(self.spans.iter().copied())
    }
    fn span_count(&self) -> Option<u64> {
        Some(self.spans.len() as u64)
    }
}
