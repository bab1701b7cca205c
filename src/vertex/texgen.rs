//! Texture coordinate generation (GL 1.5 §2.11.4): `glTexGen` state per
//! unit and coordinate, and the per-vertex functions OBJECT_LINEAR,
//! EYE_LINEAR, SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP.
//!
//! Takes: a vertex's object and eye coordinates and its eye-space normal.
//! Hands on: the generated coordinates, which replace the enabled
//! components of the current texture coordinates before the texture matrix.

use glam::{DVec3, DVec4, Vec4};

use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::{Dirty, GlResult};

/// Generation state of one texture unit (table 6.16): per coordinate
/// s, t, r, q.
#[derive(Clone, Debug, PartialEq)]
pub struct TexGen {
    pub enabled: [bool; 4],
    pub mode: [GLenum; 4],
    pub object_plane: [[f32; 4]; 4],
    /// Stored transformed by the inverse modelview of their specification.
    pub eye_plane: [[f32; 4]; 4],
}

impl Default for TexGen {
    fn default() -> Self {
        let planes = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        TexGen { enabled: [false; 4], mode: [GL_EYE_LINEAR; 4], object_plane: planes, eye_plane: planes }
    }
}

impl TexGen {
    pub fn any(&self) -> bool {
        self.enabled.iter().any(|&e| e)
    }

    /// Whether any enabled coordinate needs the eye-space normal.
    pub fn needs_normal(&self) -> bool {
        (0..4).any(|c| self.enabled[c] && matches!(self.mode[c], GL_SPHERE_MAP | GL_REFLECTION_MAP | GL_NORMAL_MAP))
    }
}

/// The index of `GL_S`, `GL_T`, `GL_R` or `GL_Q`.
fn coord_index(coord: GLenum) -> GlResult<usize> {
    match coord {
        GL_S => Ok(0),
        GL_T => Ok(1),
        GL_R => Ok(2),
        GL_Q => Ok(3),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// The generated coordinates of one vertex for one unit: `tc` with its
/// enabled components replaced.
pub fn generate(g: &TexGen, tc: [f32; 4], obj: DVec4, eye: DVec4, normal: DVec3) -> DVec4 {
    let mut out = Vec4::from_array(tc).as_dvec4();
    // Reflection vector and sphere-map coordinates (equations 2.5–2.6).
    let u = eye.truncate().normalize_or_zero();
    let r = u - 2.0 * normal * normal.dot(u);
    for c in 0..4 {
        if !g.enabled[c] {
            continue;
        }
        out[c] = match g.mode[c] {
            GL_OBJECT_LINEAR => Vec4::from_array(g.object_plane[c]).as_dvec4().dot(obj),
            GL_EYE_LINEAR => Vec4::from_array(g.eye_plane[c]).as_dvec4().dot(eye),
            GL_SPHERE_MAP => {
                let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
                let v = if c == 0 { r.x } else { r.y };
                if m > 0.0 {
                    v / m + 0.5
                } else {
                    0.5
                }
            }
            GL_REFLECTION_MAP => r[c.min(2)],
            _ => normal[c.min(2)],
        };
    }
    out
}

impl Context {
    /// `glTexGen{ifd}[v](coord, pname, params)` on the active unit: one
    /// value for `GL_TEXTURE_GEN_MODE`, four for the planes (vector forms).
    pub fn tex_gen(&mut self, coord: GLenum, pname: GLenum, params: &[f64]) -> GlResult {
        let c = coord_index(coord)?;
        let unit = self.state.transform.active_texture;
        let mv = *self.state.transform.modelview.top();
        let g = &mut self.state.texture.units[unit].gen;
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let m = params[0] as GLenum;
                let ok = match m {
                    GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                    GL_SPHERE_MAP => c < 2,
                    GL_REFLECTION_MAP | GL_NORMAL_MAP => c < 3,
                    _ => false,
                };
                if !ok || params[0].fract() != 0.0 {
                    return Err(GL_INVALID_ENUM);
                }
                g.mode[c] = m;
            }
            GL_OBJECT_PLANE | GL_EYE_PLANE => {
                let Some(p) = params.get(..4) else { return Err(GL_INVALID_ENUM) };
                let p = [p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32];
                if pname == GL_OBJECT_PLANE {
                    g.object_plane[c] = p;
                } else {
                    // (p1 p2 p3 p4) M⁻¹ with M the modelview at this call.
                    let inv = mv.inverse();
                    g.eye_plane[c] = (inv.transpose() * Vec4::from_array(p)).to_array();
                }
            }
            _ => return Err(GL_INVALID_ENUM),
        }
        self.mark_dirty(Dirty::FRAGMENT);
        Ok(())
    }

    /// `glGetTexGen*v` on the active unit.
    pub fn get_tex_gen(&self, coord: GLenum, pname: GLenum) -> GlResult<Vec<f64>> {
        let c = coord_index(coord)?;
        let g = &self.state.texture.units[self.state.transform.active_texture].gen;
        Ok(match pname {
            GL_TEXTURE_GEN_MODE => vec![g.mode[c] as f64],
            GL_OBJECT_PLANE => g.object_plane[c].iter().map(|&v| v as f64).collect(),
            GL_EYE_PLANE => g.eye_plane[c].iter().map(|&v| v as f64).collect(),
            _ => return Err(GL_INVALID_ENUM),
        })
    }
}

/// The eye-space normal of §2.11.3: `n M⁻¹` (the inverse transpose of the
/// modelview's upper 3 × 3), normalised under `GL_NORMALIZE`, scaled under
/// `GL_RESCALE_NORMAL`.
///
/// Inlined into the vertex stage, where it was a call per lit vertex
/// (lit mesh, one thread, tenth-fastest of 120 alternating frames: 16.65
/// → 16.02 ms and 16.84 → 16.27 in two runs, a third within 1 %: about
/// the size of the build-to-build noise of code placement).
#[inline]
pub fn eye_normal(d: &crate::vertex::derived::Derived, n: [f32; 3]) -> DVec3 {
    let v = d.normal_matrix * glam::Vec3::from_array(n).as_dvec3();
    if d.normalize {
        v.normalize_or_zero()
    } else if d.rescale_normal {
        v * d.rescale
    } else {
        v
    }
}
