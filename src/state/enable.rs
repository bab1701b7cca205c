//! `glEnable`/`glDisable`/`glIsEnabled` (GL 1.5 §2.10 and table 6.*): the
//! boolean capabilities, each stored in the state group it belongs to.

use super::{Dirty, GlResult, State};
use crate::ffi::enums::*;
use crate::ffi::ext_enums::GL_COLOR_SUM;
use crate::ffi::types::GLenum;

/// The capabilities and where each lives, written once for both the
/// mutable and the shared lookup: `$s` is the state, `$r` turns a place into
/// a reference (`&mut` or `&`).
macro_rules! capability_table {
    ($s:expr, $cap:expr, $r:ident) => {
        Some(match $cap {
            GL_BLEND => ($r!($s.per_fragment.blend), Dirty::FRAGMENT),
            GL_DEPTH_TEST => ($r!($s.per_fragment.depth_test), Dirty::FRAGMENT),
            GL_STENCIL_TEST => ($r!($s.per_fragment.stencil_test), Dirty::FRAGMENT),
            GL_ALPHA_TEST => ($r!($s.per_fragment.alpha_test), Dirty::FRAGMENT),
            GL_SCISSOR_TEST => ($r!($s.per_fragment.scissor_test), Dirty::FRAGMENT),
            GL_DITHER => ($r!($s.per_fragment.dither), Dirty::FRAGMENT),
            GL_FOG => ($r!($s.fog.enabled), Dirty::FRAGMENT),
            GL_COLOR_SUM => ($r!($s.fog.color_sum), Dirty::FRAGMENT),
            GL_COLOR_LOGIC_OP => ($r!($s.per_fragment.color_logic_op), Dirty::FRAGMENT),
            GL_CULL_FACE => ($r!($s.rasterization.cull_face), Dirty(0)),
            GL_POINT_SMOOTH => ($r!($s.rasterization.point_smooth), Dirty(0)),
            GL_LINE_SMOOTH => ($r!($s.rasterization.line_smooth), Dirty(0)),
            GL_POLYGON_SMOOTH => ($r!($s.rasterization.polygon_smooth), Dirty(0)),
            GL_LINE_STIPPLE => ($r!($s.rasterization.line_stipple), Dirty(0)),
            GL_POLYGON_STIPPLE => ($r!($s.rasterization.polygon_stipple), Dirty(0)),
            GL_MULTISAMPLE => ($r!($s.rasterization.multisample.enabled), Dirty(0)),
            GL_SAMPLE_ALPHA_TO_COVERAGE => ($r!($s.rasterization.multisample.alpha_to_coverage), Dirty(0)),
            GL_SAMPLE_ALPHA_TO_ONE => ($r!($s.rasterization.multisample.alpha_to_one), Dirty(0)),
            GL_SAMPLE_COVERAGE => ($r!($s.rasterization.multisample.coverage), Dirty(0)),
            c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + crate::state::transform::MAX_CLIP_PLANES as GLenum).contains(&c) => {
                ($r!($s.transform.clip_plane_enabled[(c - GL_CLIP_PLANE0) as usize]), Dirty(0))
            }
            GL_POLYGON_OFFSET_POINT => ($r!($s.rasterization.polygon_offset_enabled[0]), Dirty(0)),
            GL_POLYGON_OFFSET_LINE => ($r!($s.rasterization.polygon_offset_enabled[1]), Dirty(0)),
            GL_POLYGON_OFFSET_FILL => ($r!($s.rasterization.polygon_offset_enabled[2]), Dirty(0)),
            GL_NORMALIZE => ($r!($s.transform.normalize), Dirty::FRAGMENT),
            GL_LIGHTING => ($r!($s.lighting.enabled), Dirty::FRAGMENT),
            GL_COLOR_MATERIAL => ($r!($s.lighting.color_material), Dirty::FRAGMENT),
            l if (GL_LIGHT0..GL_LIGHT0 + crate::state::lighting::MAX_LIGHTS as GLenum).contains(&l) => {
                ($r!($s.lighting.lights[(l - GL_LIGHT0) as usize].enabled), Dirty::FRAGMENT)
            }
            GL_AUTO_NORMAL => ($r!($s.eval.enables.auto_normal), Dirty(0)),
            m if crate::state::eval::map_index(m, 1).is_some() => {
                ($r!($s.eval.enables.map1[(m - GL_MAP1_COLOR_4) as usize]), Dirty(0))
            }
            m if crate::state::eval::map_index(m, 2).is_some() => {
                ($r!($s.eval.enables.map2[(m - GL_MAP2_COLOR_4) as usize]), Dirty(0))
            }
            GL_RESCALE_NORMAL => ($r!($s.transform.rescale_normal), Dirty::FRAGMENT),
            GL_TEXTURE_1D => ($r!($s.texture.units[$s.transform.active_texture].enabled[0]), Dirty::FRAGMENT),
            GL_TEXTURE_2D => ($r!($s.texture.units[$s.transform.active_texture].enabled[1]), Dirty::FRAGMENT),
            GL_TEXTURE_3D => ($r!($s.texture.units[$s.transform.active_texture].enabled[2]), Dirty::FRAGMENT),
            GL_TEXTURE_CUBE_MAP => ($r!($s.texture.units[$s.transform.active_texture].enabled[3]), Dirty::FRAGMENT),
            GL_TEXTURE_GEN_S => ($r!($s.texture.units[$s.transform.active_texture].gen.enabled[0]), Dirty::FRAGMENT),
            GL_TEXTURE_GEN_T => ($r!($s.texture.units[$s.transform.active_texture].gen.enabled[1]), Dirty::FRAGMENT),
            GL_TEXTURE_GEN_R => ($r!($s.texture.units[$s.transform.active_texture].gen.enabled[2]), Dirty::FRAGMENT),
            GL_TEXTURE_GEN_Q => ($r!($s.texture.units[$s.transform.active_texture].gen.enabled[3]), Dirty::FRAGMENT),
            _ => return None,
        })
    };
}

macro_rules! by_mut {
    ($place:expr) => {
        &mut $place
    };
}

macro_rules! by_ref {
    ($place:expr) => {
        &$place
    };
}

impl State {
    /// The flag a capability names, and what changing it invalidates.
    fn capability(&mut self, cap: GLenum) -> Option<(&mut bool, Dirty)> {
        capability_table!(self, cap, by_mut)
    }

    /// The same flag, for reading (`glIsEnabled`, `glGet`).
    fn capability_ref(&self, cap: GLenum) -> Option<(&bool, Dirty)> {
        capability_table!(self, cap, by_ref)
    }

    /// `glEnable`/`glDisable`: `GL_INVALID_ENUM` for anything else.
    pub fn set_enabled(&mut self, cap: GLenum, value: bool) -> GlResult {
        let (flag, dirty) = self.capability(cap).ok_or(GL_INVALID_ENUM)?;
        *flag = value;
        self.dirty |= dirty;
        if cap == GL_COLOR_MATERIAL && value {
            // The material starts tracking the current colour at once (§2.14.3).
            let c = self.current.color;
            self.lighting.track_color(c);
        }
        Ok(())
    }

    /// `glIsEnabled`, client-state arrays included.
    pub fn is_enabled(&self, cap: GLenum) -> GlResult<bool> {
        if let Some(kind) = self.arrays.kind_of_cap(cap) {
            return Ok(self.arrays.array(kind).enabled);
        }
        self.capability_ref(cap).map(|(f, _)| *f).ok_or(GL_INVALID_ENUM)
    }
}
