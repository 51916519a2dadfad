//! Shading a normal into an 8-bit sRGB colour: ambient + Lambert diffuse + Blinn–Phong specular
//! from directional lights, with an infinitely distant viewer on +z (camera space), so the half
//! vector of each light is one constant.
//!
//! The normal is used as given: the datapath does not renormalise, and neither does the shader
//! (an error in |N| is an error in brightness, which is what the heatmap shows).

use crate::reference::vec3::{add, dot, normalize};
use crate::reference::V3;

/// One directional light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Unit vector towards the light, camera space (x right, y up, z towards the viewer).
    pub dir: V3,
    pub intensity: f64,
}

impl Light {
    pub fn new(dir: V3, intensity: f64) -> Light {
        Light {
            dir: normalize(dir),
            intensity,
        }
    }
}

/// The default lights: a key light above-left and in front, a weaker fill from the right.
pub fn default_lights() -> Vec<Light> {
    vec![
        Light::new([-0.5, 0.6, 0.8], 0.85),
        Light::new([0.8, 0.1, 0.45], 0.3),
    ]
}

pub const DEFAULT_SPECULAR_EXP: f64 = 48.0;

#[derive(Clone, Debug)]
pub struct Shader {
    lights: Vec<(Light, V3)>,
    exponent: f64,
    albedo: V3,
    ambient: f64,
    specular: f64,
    /// thresholds[k]: the smallest linear value that encodes to sRGB level k + 1.
    thresholds: [f64; 255],
}

/// sRGB transfer function (IEC 61966-2-1), linear [0, 1] to encoded [0, 1].
pub fn srgb_encode(l: f64) -> f64 {
    if l <= 0.003_130_8 {
        12.92 * l
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

fn srgb_decode(e: f64) -> f64 {
    if e <= 0.040_45 {
        e / 12.92
    } else {
        ((e + 0.055) / 1.055).powf(2.4)
    }
}

impl Shader {
    pub fn new(lights: Vec<Light>, exponent: f64) -> Shader {
        let view = [0.0, 0.0, 1.0];
        let mut thresholds = [0.0; 255];
        for (k, t) in thresholds.iter_mut().enumerate() {
            *t = srgb_decode((k as f64 + 0.5) / 255.0);
        }
        Shader {
            lights: lights
                .into_iter()
                .map(|l| (l, normalize(add(l.dir, view))))
                .collect(),
            exponent,
            albedo: [0.80, 0.52, 0.32],
            ambient: 0.05,
            specular: 0.45,
            thresholds,
        }
    }

    /// Linear [0, 1] to an 8-bit sRGB level: round(255·encode(l)), found among the 255 level
    /// boundaries (exact to the boundary's float, and no powf per pixel).
    #[inline]
    pub fn to_srgb8(&self, l: f64) -> u8 {
        self.thresholds.partition_point(|&t| t <= l) as u8
    }

    /// The colour of a surface with normal `n`.
    #[inline]
    pub fn shade(&self, n: V3) -> [u8; 3] {
        let (mut diffuse, mut spec) = (self.ambient, 0.0);
        for (l, half) in &self.lights {
            let ndl = dot(n, l.dir);
            if ndl > 0.0 {
                diffuse += l.intensity * ndl;
                let ndh = dot(n, *half);
                if ndh > 0.0 {
                    spec += l.intensity * ndh.powf(self.exponent);
                }
            }
        }
        let s = self.specular * spec;
        self.albedo.map(|a| self.to_srgb8(a * diffuse + s))
    }
}
