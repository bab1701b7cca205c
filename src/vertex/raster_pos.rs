//! The current raster position (GL 1.5 §2.13; `glWindowPos`, GL 1.4
//! §2.13.1): `glRasterPos` sends a point through the vertex pipeline —
//! transformation, lighting, texture coordinates, clipping — and keeps its
//! window coordinates and data for `glBitmap` and `glDrawPixels`;
//! `glWindowPos` sets the window coordinates directly.

use super::primitive::{to_window, user_clip_planes};
use super::slot;
use super::transform::transform_vertex;
use crate::clip::{self, ClipPlanes};
use crate::context::Context;
use crate::state::current::RasterPos;
use crate::state::per_fragment::clamp01;
use crate::state::GlResult;

impl Context {
    /// `glRasterPos{234}{sifd}[v]`.
    pub fn raster_pos(&mut self, obj: [f32; 4]) -> GlResult {
        self.validate();
        let v = transform_vertex(&self.derived, obj, &self.state.current, &super::lighting::Lighting::new(&self.state.lighting));
        let planes = ClipPlanes::new(&self.derived.viewport, &user_clip_planes(&self.state.transform));
        let window = if v.is_finite() && clip::point_inside(&v, &planes.exact) { to_window(&v, &self.derived.viewport) } else { None };
        let r = &mut self.state.current.raster;
        let Some(w) = window else {
            r.valid = false;
            return Ok(());
        };
        // Colours leave the vertex stage in the buffer's levels; the raster
        // position keeps them normalised.
        let unscale = self.derived.color_scale.map_or(1.0, |s| 1.0 / s);
        let get4 = |base: usize| [0, 1, 2, 3].map(|k| (v.attrs[base + k] * unscale) as f32);
        *r = RasterPos {
            valid: true,
            window: [w.x, w.y, w.z],
            clip_w: v.clip[3],
            color: get4(slot::COLOR),
            secondary: get4(slot::SECONDARY),
            tex_coords: std::array::from_fn(|u| [0, 1, 2, 3].map(|k| v.attrs[slot::TEX + 4 * u + k] as f32)),
            distance: v.attrs[slot::FOG] as f32,
        };
        // A valid raster position is a selection hit (§5.2).
        if self.state.select.mode == crate::ffi::enums::GL_SELECT {
            self.select_hit([w.z]);
        }
        Ok(())
    }

    /// `glWindowPos{23}{sifd}[v]`: window x, y as given, z through the
    /// depth range, the current colour and texture coordinates, always valid.
    pub fn window_pos(&mut self, x: f64, y: f64, z: f64) -> GlResult {
        let [n, f] = self.state.transform.depth_range;
        let cur = &self.state.current;
        let z = n + z.clamp(0.0, 1.0) * (f - n);
        self.state.current.raster = RasterPos {
            valid: true,
            window: [x, y, z],
            clip_w: 1.0,
            color: cur.color.map(clamp01),
            secondary: cur.secondary_color.map(clamp01),
            tex_coords: cur.tex_coords,
            distance: cur.fog_coord,
        };
        Ok(())
    }
}
