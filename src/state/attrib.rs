//! Attribute stacks (GL 1.5 §6.1.14, table 6.3): `glPushAttrib` saves the
//! state groups its mask names, `glPopAttrib` restores exactly those; the
//! client stack does the same for pixel-store and vertex-array state.
//!
//! Reads and writes: the state groups themselves. Texture objects' own
//! parameters and images are not saved (texture units' enables, bindings,
//! environments and coordinate generation are).

use super::{Dirty, GlResult, State};
use crate::ffi::enums::*;
use crate::ffi::types::GLbitfield;

/// `GL_MAX_ATTRIB_STACK_DEPTH` and `GL_MAX_CLIENT_ATTRIB_STACK_DEPTH`.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// What one `glPushAttrib` saved: the groups its mask names, as copies of
/// the state structures that hold them.
#[derive(Clone, Debug)]
pub struct AttribEntry {
    mask: GLbitfield,
    current: super::current::CurrentState,
    rasterization: super::rasterization::RasterizationState,
    per_fragment: super::per_fragment::PerFragmentState,
    lighting: super::lighting::LightingState,
    fog: super::fog::FogState,
    hints: super::hints::HintState,
    transform: TransformPart,
    units: Vec<super::texture::TextureUnit>,
    active_texture: usize,
    /// `GL_LIST_BIT`: `GL_LIST_BASE`.
    list_base: u32,
    /// `GL_PIXEL_MODE_BIT`: the transfer modes (the maps are not saved;
    /// table 6.17 gives them no attribute group).
    pixel_transfer: super::pixel_transfer::PixelTransferState,
    /// `GL_EVAL_BIT`: the enables and the grids (not the maps).
    eval: (super::eval::EvalEnables, super::eval::Grid, super::eval::Grid),
}

/// The parts of the transform state the groups name (not the matrices).
#[derive(Clone, Debug)]
struct TransformPart {
    matrix_mode: u32,
    viewport: super::transform::Viewport,
    depth_range: [f64; 2],
    normalize: bool,
    rescale_normal: bool,
    clip_planes: [[f64; 4]; super::transform::MAX_CLIP_PLANES],
    clip_plane_enabled: [bool; super::transform::MAX_CLIP_PLANES],
}

#[derive(Clone, Debug)]
pub struct ClientAttribEntry {
    mask: GLbitfield,
    pixel_store: super::pixel_store::PixelStoreState,
    arrays: super::arrays::ArrayState,
}

#[derive(Clone, Debug, Default)]
pub struct AttribStacks {
    pub server: Vec<AttribEntry>,
    pub client: Vec<ClientAttribEntry>,
}

impl State {
    /// `glPushAttrib(mask)`.
    pub fn push_attrib(&mut self, mask: GLbitfield) -> GlResult {
        if self.attrib.server.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GL_STACK_OVERFLOW);
        }
        let t = &self.transform;
        let entry = AttribEntry {
            mask,
            current: self.current.clone(),
            rasterization: self.rasterization.clone(),
            per_fragment: self.per_fragment.clone(),
            lighting: self.lighting.clone(),
            fog: self.fog.clone(),
            hints: self.hints.clone(),
            transform: TransformPart {
                matrix_mode: t.matrix_mode,
                viewport: t.viewport,
                depth_range: t.depth_range,
                normalize: t.normalize,
                rescale_normal: t.rescale_normal,
                clip_planes: t.clip_planes,
                clip_plane_enabled: t.clip_plane_enabled,
            },
            units: self.texture.units.to_vec(),
            active_texture: t.active_texture,
            list_base: self.lists.base,
            pixel_transfer: super::pixel_transfer::PixelTransferState { maps: Default::default(), ..self.pixel_transfer.clone() },
            eval: (self.eval.enables, self.eval.grid1, self.eval.grid2),
        };
        self.attrib.server.push(entry);
        Ok(())
    }

    /// `glPopAttrib()`: restores the groups the matching push saved.
    pub fn pop_attrib(&mut self) -> GlResult {
        let e = self.attrib.server.pop().ok_or(GL_STACK_UNDERFLOW)?;
        let m = e.mask;
        let has = |bit: GLbitfield| m & bit != 0;
        let (r, f, l, t) = (&mut self.rasterization, &mut self.per_fragment, &mut self.lighting, &mut self.transform);
        let (er, ef, el, et) = (&e.rasterization, &e.per_fragment, &e.lighting, &e.transform);
        if has(GL_CURRENT_BIT) {
            self.current = e.current.clone();
        }
        if has(GL_POINT_BIT) {
            r.point_size = er.point_size;
            r.point_smooth = er.point_smooth;
            r.point_size_min = er.point_size_min;
            r.point_size_max = er.point_size_max;
            r.point_fade_threshold = er.point_fade_threshold;
            r.point_distance_attenuation = er.point_distance_attenuation;
        }
        if has(GL_LINE_BIT) {
            r.line_width = er.line_width;
            r.line_smooth = er.line_smooth;
            r.line_stipple = er.line_stipple;
            r.line_stipple_factor = er.line_stipple_factor;
            r.line_stipple_pattern = er.line_stipple_pattern;
        }
        if has(GL_POLYGON_BIT) {
            r.cull_face = er.cull_face;
            r.cull_face_mode = er.cull_face_mode;
            r.front_face = er.front_face;
            r.polygon_mode = er.polygon_mode;
            r.polygon_smooth = er.polygon_smooth;
            r.polygon_stipple = er.polygon_stipple;
            r.polygon_offset = er.polygon_offset;
            r.polygon_offset_enabled = er.polygon_offset_enabled;
        }
        if has(GL_POLYGON_STIPPLE_BIT) {
            r.polygon_stipple_pattern = er.polygon_stipple_pattern;
        }
        if has(GL_MULTISAMPLE_BIT) {
            r.multisample = er.multisample;
        }
        if has(GL_LIGHTING_BIT) {
            *l = el.clone();
            r.shade_model = er.shade_model;
        }
        if has(GL_FOG_BIT) {
            self.fog = e.fog.clone();
        }
        if has(GL_DEPTH_BUFFER_BIT) {
            f.depth_test = ef.depth_test;
            f.depth_func = ef.depth_func;
            f.depth_mask = ef.depth_mask;
            f.clear_depth = ef.clear_depth;
        }
        if has(GL_ACCUM_BUFFER_BIT) {
            f.clear_accum = ef.clear_accum;
        }
        if has(GL_STENCIL_BUFFER_BIT) {
            f.stencil_test = ef.stencil_test;
            f.stencil = ef.stencil;
            f.clear_stencil = ef.clear_stencil;
        }
        if has(GL_COLOR_BUFFER_BIT) {
            f.alpha_test = ef.alpha_test;
            f.alpha_func = ef.alpha_func;
            f.alpha_ref = ef.alpha_ref;
            f.blend = ef.blend;
            f.blend_state = ef.blend_state;
            f.dither = ef.dither;
            f.color_logic_op = ef.color_logic_op;
            f.logic_op = ef.logic_op;
            f.color_mask = ef.color_mask;
            f.clear_color = ef.clear_color;
            f.index_mask = ef.index_mask;
            f.clear_index = ef.clear_index;
            f.draw_buffer = ef.draw_buffer;
        }
        if has(GL_PIXEL_MODE_BIT) {
            f.read_buffer = ef.read_buffer;
            r.pixel_zoom = er.pixel_zoom;
            let maps = std::mem::take(&mut self.pixel_transfer.maps);
            self.pixel_transfer = super::pixel_transfer::PixelTransferState { maps, ..e.pixel_transfer.clone() };
        }
        if has(GL_LIST_BIT) {
            self.lists.base = e.list_base;
        }
        if has(GL_EVAL_BIT) {
            (self.eval.enables, self.eval.grid1, self.eval.grid2) = e.eval;
        }
        if has(GL_SCISSOR_BIT) {
            f.scissor_test = ef.scissor_test;
            f.scissor = ef.scissor;
        }
        if has(GL_VIEWPORT_BIT) {
            t.viewport = et.viewport;
            t.depth_range = et.depth_range;
        }
        if has(GL_TRANSFORM_BIT) {
            t.matrix_mode = et.matrix_mode;
            t.clip_planes = et.clip_planes;
            t.clip_plane_enabled = et.clip_plane_enabled;
            t.normalize = et.normalize;
            t.rescale_normal = et.rescale_normal;
        }
        if has(GL_HINT_BIT) {
            self.hints = e.hints.clone();
        }
        if has(GL_TEXTURE_BIT) {
            for (u, saved) in self.texture.units.iter_mut().zip(&e.units) {
                *u = saved.clone();
            }
            t.active_texture = e.active_texture;
        }
        if has(GL_ENABLE_BIT) {
            // Every flag glEnable sets, in whichever group holds it.
            f.alpha_test = ef.alpha_test;
            f.blend = ef.blend;
            f.color_logic_op = ef.color_logic_op;
            f.depth_test = ef.depth_test;
            f.dither = ef.dither;
            f.scissor_test = ef.scissor_test;
            f.stencil_test = ef.stencil_test;
            r.cull_face = er.cull_face;
            r.line_smooth = er.line_smooth;
            r.line_stipple = er.line_stipple;
            r.point_smooth = er.point_smooth;
            r.polygon_smooth = er.polygon_smooth;
            r.polygon_stipple = er.polygon_stipple;
            r.polygon_offset_enabled = er.polygon_offset_enabled;
            let (m, em) = (&mut r.multisample, &er.multisample);
            (m.enabled, m.alpha_to_coverage, m.alpha_to_one, m.coverage) =
                (em.enabled, em.alpha_to_coverage, em.alpha_to_one, em.coverage);
            l.enabled = el.enabled;
            l.color_material = el.color_material;
            for (light, saved) in l.lights.iter_mut().zip(&el.lights) {
                light.enabled = saved.enabled;
            }
            t.normalize = et.normalize;
            t.rescale_normal = et.rescale_normal;
            t.clip_plane_enabled = et.clip_plane_enabled;
            self.eval.enables = e.eval.0;
            self.fog.enabled = e.fog.enabled;
            self.fog.color_sum = e.fog.color_sum;
            for (u, saved) in self.texture.units.iter_mut().zip(&e.units) {
                u.enabled = saved.enabled;
                u.gen.enabled = saved.gen.enabled;
            }
        }
        self.dirty |= Dirty::ALL;
        Ok(())
    }

    /// `glPushClientAttrib(mask)`.
    pub fn push_client_attrib(&mut self, mask: GLbitfield) -> GlResult {
        if self.attrib.client.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GL_STACK_OVERFLOW);
        }
        self.attrib.client.push(ClientAttribEntry { mask, pixel_store: self.pixel_store, arrays: self.arrays.clone() });
        Ok(())
    }

    /// `glPopClientAttrib()`.
    pub fn pop_client_attrib(&mut self) -> GlResult {
        let e = self.attrib.client.pop().ok_or(GL_STACK_UNDERFLOW)?;
        if e.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.pixel_store = e.pixel_store;
        }
        if e.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.arrays = e.arrays;
        }
        Ok(())
    }
}
