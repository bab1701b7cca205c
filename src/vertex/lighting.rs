//! The lighting equation (GL 1.5 §2.14.1): per-vertex colours from the
//! lights, the material and the light model, for the front face and, with
//! two-sided lighting, the back face; with `GL_SEPARATE_SPECULAR_COLOR` the
//! specular term goes to the secondary colour (§2.14.1, GL 1.2).
//!
//! Takes: a vertex's eye coordinates, its eye-space normal and the current
//! colour (for `GL_COLOR_MATERIAL`, §2.14.3). Hands on: unclamped colours;
//! the vertex stage clamps and converts them (§2.14.6, §2.14.9). Evaluated
//! in `f64`.

use glam::{DVec3, DVec4};

use crate::ffi::enums::*;
use crate::state::lighting::{LightingState, Material};

/// The lit colours of one vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitColors {
    /// `[front, back]` primary colours.
    pub primary: [[f64; 4]; 2],
    /// `[front, back]` secondary colours (the specular term with separate
    /// specular colour; zero otherwise).
    pub secondary: [[f64; 4]; 2],
}

fn v4(c: [f32; 4]) -> DVec4 {
    DVec4::new(c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64)
}

/// The material of face `f` with colour material applied.
fn material(l: &LightingState, f: usize, color: [f32; 4]) -> Material {
    let mut m = l.material[f];
    let applies = match l.color_material_face {
        GL_FRONT => f == 0,
        GL_BACK => f == 1,
        _ => true,
    };
    if l.color_material && applies {
        match l.color_material_mode {
            GL_EMISSION => m.emission = color,
            GL_AMBIENT => m.ambient = color,
            GL_DIFFUSE => m.diffuse = color,
            GL_SPECULAR => m.specular = color,
            _ => {
                m.ambient = color;
                m.diffuse = color;
            }
        }
    }
    m
}

/// `x^y` with the conventions of the lighting equation: 0⁰ = 1.
fn power(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        1.0
    } else {
        x.powf(y)
    }
}

/// The colour of one face: `n` already points out of that face.
fn face_color(l: &LightingState, m: &Material, eye: DVec4, n: DVec3) -> (DVec4, DVec4) {
    // The vertex position, with w divided out.
    let pv = if eye.w != 0.0 { eye.truncate() / eye.w } else { eye.truncate() };
    let mut c = v4(m.emission) + v4(m.ambient) * v4(l.model_ambient);
    let mut spec = DVec4::ZERO;
    for light in l.lights.iter().filter(|li| li.enabled) {
        let p = v4(light.position);
        // VP_pli: the unit vector from the vertex to the light.
        let (vp, distance) = if p.w != 0.0 {
            let d = p.truncate() / p.w - pv;
            (d.normalize_or_zero(), d.length())
        } else {
            (p.truncate().normalize_or_zero(), 0.0)
        };
        let [k0, k1, k2] = light.attenuation.map(|k| k as f64);
        let att = if p.w != 0.0 {
            let a = k0 + k1 * distance + k2 * distance * distance;
            if a > 0.0 {
                1.0 / a
            } else {
                0.0
            }
        } else {
            1.0
        };
        let spot = if light.spot_cutoff == 180.0 || p.w == 0.0 {
            1.0
        } else {
            let sd = DVec3::new(light.spot_direction[0] as f64, light.spot_direction[1] as f64, light.spot_direction[2] as f64)
                .normalize_or_zero();
            let cos = (-vp).dot(sd);
            if cos >= (light.spot_cutoff as f64).to_radians().cos() {
                power(cos.max(0.0), light.spot_exponent as f64)
            } else {
                0.0
            }
        };
        let k = att * spot;
        if k == 0.0 {
            continue;
        }
        let ndotl = n.dot(vp).max(0.0);
        let ambient = v4(m.ambient) * v4(light.ambient);
        let diffuse = v4(m.diffuse) * v4(light.diffuse) * ndotl;
        c += k * (ambient + diffuse);
        if ndotl != 0.0 {
            let to_eye = if l.local_viewer { (-pv).normalize_or_zero() } else { DVec3::Z };
            let h = (vp + to_eye).normalize_or_zero();
            let s = power(n.dot(h).max(0.0), m.shininess as f64);
            spec += k * s * v4(m.specular) * v4(light.specular);
        }
    }
    // The colour's alpha is the diffuse material's (§2.14.1).
    c.w = m.diffuse[3] as f64;
    spec.w = 0.0;
    (c, spec)
}

/// The lighting equation for one vertex.
pub fn light_vertex(l: &LightingState, eye: DVec4, n: DVec3, color: [f32; 4]) -> LitColors {
    let separate = l.color_control == GL_SEPARATE_SPECULAR_COLOR;
    let mut out = LitColors { primary: [[0.0; 4]; 2], secondary: [[0.0; 4]; 2] };
    let faces = if l.two_side { 2 } else { 1 };
    for f in 0..faces {
        let m = material(l, f, color);
        let (mut c, spec) = face_color(l, &m, eye, if f == 0 { n } else { -n });
        if !separate {
            c += spec;
            c.w = m.diffuse[3] as f64;
        }
        out.primary[f] = c.to_array();
        out.secondary[f] = if separate { spec.to_array() } else { [0.0; 4] };
    }
    if faces == 1 {
        out.primary[1] = out.primary[0];
        out.secondary[1] = out.secondary[0];
    }
    out
}
