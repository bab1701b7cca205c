//! The vertex transformation (GL 1.5 §2.11) and the matrix commands that
//! set it up: object coordinates → clip coordinates by
//! projection · modelview, with the current attributes copied into the
//! vertex's slots.
//!
//! Reads: [`super::derived::Derived::mvp`], the current attributes.

use glam::{DMat4, DVec3, DVec4, Mat4, Vec4};

use super::derived::Derived;
use super::lighting::{self, Lighting};
use super::texgen;
use super::{slot, Vertex};
use crate::context::Context;
use crate::ffi::enums::*;
use crate::state::current::CurrentState;
use crate::framebuffer::color::clamp01;
use crate::state::transform::{self, TransformState};
use crate::state::{Dirty, GlResult};

/// A colour as it leaves the per-vertex stage (§2.14.6, §2.14.9): clamped to
/// [0, 1], then converted to the fixed point `k` of `k / scale` when the
/// colour buffer is fixed point (`scale` = 2ⁿ − 1), by rounding to nearest.
#[inline]
pub fn final_color(c: [f64; 4], scale: Option<f64>) -> [f64; 4] {
    match scale {
        // The sum is positive and finite (below 2³² for any colour
        // buffer), where truncation is the floor: no library call.
        Some(s) => c.map(|v| {
            let k = clamp01(v) * s + 0.5;
            // SAFETY: k lies in [0.5, s + 0.5] (clamp01 maps NaN to 0), far
            // inside i64; without the saturating conversion's range checks
            // the four channels convert together.
            unsafe { k.to_int_unchecked::<i64>() as f64 }
        }),
        None => c.map(clamp01),
    }
}

/// Widens a stored `f32` four-vector (current attributes are `f32`, as the
/// state tables allow; the vertex stage takes them as exact).
#[inline]
fn wide(v: [f32; 4]) -> DVec4 {
    Vec4::from_array(v).as_dvec4()
}

/// Builds a vertex from object coordinates and the current attributes, with
/// the derived matrices (texture coordinates through each unit's texture
/// matrix, §2.11.4). Every product is formed in `f64` from the stored
/// `f32` inputs and kept unrounded in the vertex.
pub fn transform_vertex(d: &Derived, obj: [f32; 4], cur: &CurrentState, lighting: &Lighting) -> Vertex {
    let mut v = unwritten();
    transform_vertex_into(d, obj, cur, lighting, &mut v);
    v
}

/// The vertex [`transform_vertex_into`] starts from (it writes every
/// field): zeros, which are stored as a fill rather than copied from a
/// constant.
#[inline(always)]
fn unwritten() -> Vertex {
    Vertex { clip: [0.0; 4], attrs: [0.0; slot::COUNT], edge: true, inside: None }
}

/// Appends [`transform_vertex`]'s vertex to `out`, built where it is
/// stored: a vertex is a few hundred bytes, and one returned by value is
/// copied twice on its way into the vector.
pub fn push_transformed_vertex(out: &mut Vec<Vertex>, d: &Derived, obj: [f32; 4], cur: &CurrentState, lighting: &Lighting) {
    out.push(unwritten());
    if let Some(v) = out.last_mut() {
        transform_vertex_into(d, obj, cur, lighting, v);
    }
}

/// [`transform_vertex`] into `v`, whose every field it writes.
#[inline]
fn transform_vertex_into(d: &Derived, obj: [f32; 4], cur: &CurrentState, lighting: &Lighting, v: &mut Vertex) {
    let o = wide(obj);
    let clip = d.mvp * o;
    let attrs = &mut v.attrs;
    let mut eye = None;
    let mut eye_and_normal = || *eye.get_or_insert_with(|| (d.modelview * o, texgen::eye_normal(d, cur.normal)));
    let (front, back) = if lighting.enabled {
        let (e, n) = eye_and_normal();
        let lit = lighting::light_vertex(lighting, e, n, cur.color);
        ((lit.primary[0], lit.secondary[0]), (lit.primary[1], lit.secondary[1]))
    } else {
        let (c, s) = (wide(cur.color).to_array(), wide(cur.secondary_color).to_array());
        ((c, s), (c, s))
    };
    let color_scale = d.color_scale;
    let finals = |(primary, secondary): ([f64; 4], [f64; 4])| (final_color(primary, color_scale), final_color(secondary, color_scale));
    let front = finals(front);
    // The back colours differ from the front ones only with two-sided lighting.
    let back = if lighting.enabled && lighting.two_side { finals(back) } else { front };
    for (base, (primary, secondary)) in [(slot::COLOR, front), (slot::BACK_COLOR, back)] {
        attrs[base..base + 4].copy_from_slice(&primary);
        attrs[base + 4..base + 8].copy_from_slice(&secondary);
    }
    for (u, tc) in cur.tex_coords.iter().enumerate() {
        let tc = match &d.texgen[u] {
            Some(g) => {
                let (e, n) = eye_and_normal();
                texgen::generate(g, *tc, o, e, n)
            }
            None => wide(*tc),
        };
        let tc = match &d.texture_matrices[u] {
            Some(m) => *m * tc,
            None => tc,
        };
        attrs[slot::TEX + 4 * u..slot::TEX + 4 * u + 4].copy_from_slice(&tc.to_array());
    }
    attrs[slot::FOG] = super::fog::fog_coord_for_vertex(d, o, cur);
    attrs[slot::EYE_DISTANCE] = if d.point_attenuation {
        let (e, _) = eye_and_normal();
        let w = if e.w != 0.0 && e.w.is_finite() { e.w } else { 1.0 };
        (e.truncate() / w).length()
    } else {
        0.0
    };
    v.clip = clip.to_array();
    v.edge = cur.edge_flag;
    v.inside = None;
}

impl Context {
    /// Runs a change of transform state and marks what it invalidates.
    pub fn transform_state(&mut self, f: impl FnOnce(&mut TransformState) -> GlResult) -> GlResult {
        f(&mut self.state.transform)?;
        self.mark_dirty(Dirty::MATRIX);
        self.mark_dirty(Dirty::VIEWPORT);
        Ok(())
    }

    /// `C ← C · M` on the current stack (`glMultMatrix`, `glTranslate`, ...).
    pub fn mult_matrix(&mut self, m: DMat4) -> GlResult {
        self.transform_state(|t| {
            t.multiply(m);
            Ok(())
        })
    }

    pub fn load_matrix(&mut self, m: Mat4) -> GlResult {
        self.transform_state(|t| {
            t.load(m);
            Ok(())
        })
    }

    pub fn translate(&mut self, x: f64, y: f64, z: f64) -> GlResult {
        self.mult_matrix(DMat4::from_translation(DVec3::new(x, y, z)))
    }

    pub fn scale(&mut self, x: f64, y: f64, z: f64) -> GlResult {
        self.mult_matrix(DMat4::from_scale(DVec3::new(x, y, z)))
    }

    pub fn rotate(&mut self, angle: f64, x: f64, y: f64, z: f64) -> GlResult {
        self.mult_matrix(transform::rotation(angle, DVec3::new(x, y, z)))
    }

    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.mult_matrix(transform::ortho(l, r, b, t, n, f).ok_or(GL_INVALID_VALUE)?)
    }

    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.mult_matrix(transform::frustum(l, r, b, t, n, f).ok_or(GL_INVALID_VALUE)?)
    }

    pub fn push_matrix(&mut self) -> GlResult {
        self.transform_state(|t| t.current_stack().push())
    }

    pub fn pop_matrix(&mut self) -> GlResult {
        self.transform_state(|t| t.current_stack().pop())
    }
}
