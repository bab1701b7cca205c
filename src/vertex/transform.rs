//! The vertex transformation (GL 1.5 §2.11) and the matrix commands that
//! set it up: object coordinates → clip coordinates by
//! projection · modelview, with the current attributes copied into the
//! vertex's slots and the colours lit (§2.14), one vertex at a time or,
//! where the lighting cannot change between vertices, eight at a time
//! ([`LitLater`]).
//!
//! Reads: [`super::derived::Derived::mvp`], the current attributes, the
//! prepared lighting.

use glam::{DMat4, DVec3, DVec4, Mat4, Vec4};

use super::derived::Derived;
use super::lighting::{self, LightBlock, Lighting, LitColors};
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
    let mut eye = None;
    let mut eye_and_normal = || *eye.get_or_insert_with(|| (d.modelview * o, texgen::eye_normal(d, cur.normal)));
    let colors = if lighting.enabled {
        let (e, n) = eye_and_normal();
        lighting::light_vertex(lighting, e, n, cur.color)
    } else {
        let (c, s) = (wide(cur.color).to_array(), wide(cur.secondary_color).to_array());
        LitColors { primary: [c, c], secondary: [s, s] }
    };
    store_colors(v, &colors, d, lighting);
    transform_uncolored(d, o, cur, eye_and_normal, v);
}

/// Appends the vertex [`transform_vertex`] would make, but with its
/// colours left for a [`LightBlock`] to light (with others) and
/// [`store_colors`] to store; returns the eye coordinates and eye-space
/// normal the block takes. For a draw with lighting enabled.
fn push_unlit_vertex(out: &mut Vec<Vertex>, d: &Derived, obj: [f32; 4], cur: &CurrentState) -> (DVec4, DVec3) {
    let o = wide(obj);
    let eye = (d.modelview * o, texgen::eye_normal(d, cur.normal));
    out.push(unwritten());
    if let Some(v) = out.last_mut() {
        transform_uncolored(d, o, cur, || eye, v);
    }
    eye
}

/// Stores a vertex's colours as they leave the per-vertex stage: clamped
/// and converted ([`final_color`]); the back ones copies of the front ones
/// unless two-sided lighting lit them apart.
#[inline]
fn store_colors(v: &mut Vertex, colors: &LitColors, d: &Derived, lighting: &Lighting) {
    let color_scale = d.color_scale;
    let finals = |f: usize| (final_color(colors.primary[f], color_scale), final_color(colors.secondary[f], color_scale));
    let front = finals(0);
    let back = if lighting.enabled && lighting.two_side { finals(1) } else { front };
    for (base, (primary, secondary)) in [(slot::COLOR, front), (slot::BACK_COLOR, back)] {
        v.attrs[base..base + 4].copy_from_slice(&primary);
        v.attrs[base + 4..base + 8].copy_from_slice(&secondary);
    }
}

/// Everything of [`transform_vertex_into`] but the colours: clip
/// coordinates, texture coordinates, fog and eye distance, edge flag.
/// `eye_and_normal` is asked only where they are read.
#[inline(always)]
fn transform_uncolored(d: &Derived, o: DVec4, cur: &CurrentState, mut eye_and_normal: impl FnMut() -> (DVec4, DVec3), v: &mut Vertex) {
    let clip = d.mvp * o;
    let attrs = &mut v.attrs;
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

/// Vertices of a draw whose colours are lit eight at a time
/// ([`lighting::light_lanes`]): each is stored without them
/// ([`Self::push_vertex`]) and gets them at its position in the store
/// when the block fills, or when the store is to be drawn
/// ([`Self::flush`]). For a draw whose lighting state cannot change
/// between its vertices (an array draw, a recorded block), or up to where
/// it changes (a `glBegin`/`glEnd` block, up to a `glMaterial`).
#[derive(Debug)]
pub struct LitLater {
    block: LightBlock,
    at: [usize; lighting::LANES],
    lit: [LitColors; lighting::LANES],
}

impl Default for LitLater {
    fn default() -> Self {
        let unlit = LitColors { primary: [[0.0; 4]; 2], secondary: [[0.0; 4]; 2] };
        LitLater { block: LightBlock::default(), at: [0; lighting::LANES], lit: [unlit; lighting::LANES] }
    }
}

impl LitLater {
    /// Appends [`transform_vertex`]'s vertex to `store` (as
    /// [`push_transformed_vertex`] does); with lighting enabled its colours
    /// wait for the block, which is lit when full.
    #[inline]
    pub fn push_vertex(&mut self, store: &mut Vec<Vertex>, d: &Derived, obj: [f32; 4], cur: &CurrentState, lighting: &Lighting) {
        if !lighting.enabled {
            push_transformed_vertex(store, d, obj, cur, lighting);
            return;
        }
        let (eye, normal) = push_unlit_vertex(store, d, obj, cur);
        self.at[self.block.len()] = store.len() - 1;
        self.block.push(eye, normal, cur.color);
        if self.block.is_full() {
            self.flush(store, d, lighting);
        }
    }

    /// Lights the vertices waiting and stores their colours.
    pub fn flush(&mut self, store: &mut [Vertex], d: &Derived, lighting: &Lighting) {
        if self.block.is_empty() {
            return;
        }
        lighting::light_lanes(lighting, &self.block, &mut self.lit);
        for (&at, colors) in self.at.iter().zip(&self.lit).take(self.block.len()) {
            if let Some(v) = store.get_mut(at) {
                store_colors(v, colors, d, lighting);
            }
        }
        self.block.clear();
    }

    /// Forgets the vertices waiting (their store was emptied).
    pub fn clear(&mut self) {
        self.block.clear();
    }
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
