//! Derived state (DESIGN "skip what a scene doesn't need"): values computed
//! from the GL state only when what they depend on is dirty, at draw time.
//!
//! Reads: the matrix stacks, viewport, depth range, per-fragment state and
//! the framebuffer. Hands on: the combined matrix to [`super::transform`],
//! the viewport mapping to [`crate::clip`]/[`crate::raster`], and the
//! per-fragment snapshot to [`crate::fragment`].

use std::sync::Arc;

use glam::{DMat3, DMat4, Mat4};

use crate::context::Context;
use crate::fragment::FragmentState;
use crate::framebuffer::clear::PixelRect;
use crate::state::transform::MAX_TEXTURE_UNITS;
use crate::state::Dirty;
use crate::vertex::texgen::TexGen;

/// The viewport transformation of §2.11.1 as scale and offset per axis:
/// window = ndc · scale + offset.
#[derive(Clone, Copy, Debug, Default)]
pub struct ViewportMap {
    pub scale: [f64; 3],
    pub offset: [f64; 3],
    /// The viewport as a pixel rectangle (triangles never leave it).
    pub rect: PixelRect,
}

impl ViewportMap {
    pub fn to_window(&self, ndc: [f64; 3]) -> [f64; 3] {
        [
            ndc[0] * self.scale[0] + self.offset[0],
            ndc[1] * self.scale[1] + self.offset[1],
            ndc[2] * self.scale[2] + self.offset[2],
        ]
    }
}

#[derive(Clone, Debug, Default)]
pub struct Derived {
    /// projection · modelview, formed in `f64` from the stacks' `f32`
    /// matrices (the vertex stage computes in `f64` throughout).
    pub mvp: DMat4,
    pub viewport: ViewportMap,
    /// Framebuffer ∩ scissor box: the pixels any primitive may write.
    pub draw_rect: PixelRect,
    pub fragment: Option<Arc<FragmentState>>,
    /// Vertex colours travel as fixed-point values of the colour buffer's
    /// precision, `k` for `k / (2ⁿ − 1)` (§2.14.9 converts them per vertex):
    /// `Some(2ⁿ − 1)`, or `None` (normalised) for float buffers.
    pub color_scale: Option<f64>,
    /// The texture matrix of each unit, `None` where it is the identity.
    pub texture_matrices: [Option<DMat4>; MAX_TEXTURE_UNITS],
    pub modelview: DMat4,
    /// The inverse transpose of the modelview's upper 3 × 3 (normals, §2.11.3).
    pub normal_matrix: DMat3,
    /// Texture coordinate generation of each unit where any is enabled.
    pub texgen: [Option<TexGen>; MAX_TEXTURE_UNITS],
    pub normalize: bool,
    /// Fog is on with `GL_FOG_COORD_SRC = GL_FRAGMENT_DEPTH`: the fog slot
    /// carries `|z_e|` rather than the fog coordinate ([`super::fog`]).
    pub fog_from_depth: bool,
    pub rescale_normal: bool,
    /// Point sizes depend on eye distance: each vertex carries it in
    /// [`slot::EYE_DISTANCE`](super::slot::EYE_DISTANCE).
    pub point_attenuation: bool,
    /// The `GL_RESCALE_NORMAL` factor of the current modelview.
    pub rescale: f64,
}

/// The normal matrix of §2.11.3, (M⁻¹)ᵀ of the modelview's upper 3 × 3,
/// formed in `f64` from the cofactors (M⁻¹ = adj(M)/det M): for a singular
/// or nearly singular matrix the cofactors alone still give the right
/// directions, where a plain inverse would give infinities.
pub fn normal_matrix(mv: &DMat4) -> DMat3 {
    let m = DMat3::from_mat4(*mv);
    let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
    // Columns of the cofactor matrix: cross products of the columns.
    let cof = DMat3::from_cols(b.cross(c), c.cross(a), a.cross(b));
    let det = a.dot(b.cross(c));
    if det != 0.0 && det.is_finite() && (cof * (1.0 / det)).is_finite() {
        cof * (1.0 / det)
    } else {
        cof
    }
}

impl Context {
    /// Brings the derived state up to date and returns it.
    pub fn validate(&mut self) -> &Derived {
        let dirty = self.state.dirty;
        if dirty.0 == 0 {
            return &self.derived;
        }
        let s = &self.state;
        if dirty.contains(Dirty::MATRIX) {
            self.derived.modelview = s.transform.modelview.top().as_dmat4();
            self.derived.mvp = s.transform.projection.top().as_dmat4() * self.derived.modelview;
            self.derived.normal_matrix = normal_matrix(&self.derived.modelview);
            // §2.11.3: f = 1/√(m31² + m32² + m33²) over the inverse's third row.
            let c = self.derived.normal_matrix.z_axis;
            let len = (c.x * c.x + c.y * c.y + c.z * c.z).sqrt();
            self.derived.rescale = if len > 0.0 && len.is_finite() { 1.0 / len } else { 1.0 };
            for (u, m) in self.derived.texture_matrices.iter_mut().enumerate() {
                let t = *s.transform.texture[u].top();
                *m = (t != Mat4::IDENTITY).then_some(t.as_dmat4());
            }
        }
        if dirty.contains(Dirty::VIEWPORT) {
            let v = s.transform.viewport;
            let [n, f] = s.transform.depth_range;
            let (hw, hh) = (v.width as f64 / 2.0, v.height as f64 / 2.0);
            self.derived.viewport = ViewportMap {
                scale: [hw, hh, (f - n) / 2.0],
                offset: [v.x as f64 + hw, v.y as f64 + hh, (n + f) / 2.0],
                rect: PixelRect::from_origin_size(v.x, v.y, v.width, v.height),
            };
        }
        if dirty.contains(Dirty::FRAGMENT) {
            let fb = PixelRect { x0: 0, y0: 0, x1: self.framebuffer.width, y1: self.framebuffer.height };
            let pf = &s.per_fragment;
            self.derived.draw_rect = if pf.scissor_test {
                fb.intersect(&PixelRect::from_origin_size(pf.scissor.x, pf.scissor.y, pf.scissor.width, pf.scissor.height))
            } else {
                fb
            };
            self.derived.fragment = Some(Arc::new(FragmentState::new(&self.state, &self.framebuffer)));
            self.derived.color_scale = self.framebuffer.color.as_ref().and_then(|c| c.ty.max_value());
            for (u, g) in self.derived.texgen.iter_mut().enumerate() {
                let gen = &s.texture.units[u].gen;
                *g = gen.any().then(|| gen.clone());
            }
            self.derived.normalize = s.transform.normalize;
            self.derived.fog_from_depth = s.fog.enabled && s.fog.coord_src == crate::ffi::ext_enums::GL_FRAGMENT_DEPTH;
            self.derived.rescale_normal = s.transform.rescale_normal;
            self.derived.point_attenuation = s.rasterization.point_attenuation();
        }
        self.state.dirty = Dirty(0);
        &self.derived
    }
}
