//! `glCopyPixels` (GL 1.5 §4.3.3) and the framebuffer reads that copies
//! share with `glCopyTexImage`/`glCopyTexSubImage` (§3.8.2).
//!
//! Takes: a window rectangle and what to copy (colour, depth or stencil).
//! Reads: the colour buffer (the read buffer), depth or stencil buffer,
//! and the pixel-transfer state, which each group goes through once
//! (§3.6.5). Hands on: the groups to [`Context::draw_groups`], exactly as
//! `glDrawPixels` hands on an image it unpacked, so zoom, texturing and
//! every per-fragment operation (or, for stencil, the stencil writes)
//! apply. The whole rectangle is read before anything is drawn, so a copy
//! onto an overlapping rectangle reads the old pixels. Pixels outside the
//! framebuffer make no fragments.

use super::draw::GroupKind;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::GlResult;

impl Context {
    /// Window pixel `(x, y)` of `source` after the pixel-transfer
    /// operations: RGBA, or the depth or stencil index in the first
    /// component; `None` outside the buffer or when there is no such
    /// buffer.
    pub(crate) fn read_transferred(&self, source: GroupKind, x: i64, y: i64) -> Option<[f64; 4]> {
        let fb = &self.framebuffer;
        if x < 0 || y < 0 || x >= fb.width as i64 || y >= fb.height as i64 {
            return None;
        }
        let (x, y) = (x as i32, y as i32);
        let t = &self.state.pixel_transfer;
        match source {
            GroupKind::Color => fb.color.as_ref().map(|cb| t.color(cb.read(x, y))),
            GroupKind::Depth => fb.depth.as_ref().map(|db| {
                let z = db.data[db.index(x, y)] as f64 / db.max_value() as f64;
                [t.depth(z), 0.0, 0.0, 0.0]
            }),
            GroupKind::Stencil => fb.stencil.as_ref().map(|sb| [t.stencil(sb.data[sb.index(x, y)] as f64), 0.0, 0.0, 0.0]),
        }
    }

    /// `glCopyPixels(x, y, width, height, type)` (§4.3.3):
    /// `GL_INVALID_ENUM` for a type other than COLOR, DEPTH or STENCIL,
    /// `GL_INVALID_VALUE` for a negative size, `GL_INVALID_OPERATION` when
    /// the drawable has no buffer of that type. An invalid raster position
    /// copies nothing.
    pub fn copy_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, ty: GLenum) -> GlResult {
        let kind = match ty {
            GL_COLOR => GroupKind::Color,
            GL_DEPTH => GroupKind::Depth,
            GL_STENCIL => GroupKind::Stencil,
            _ => return Err(GL_INVALID_ENUM),
        };
        if width < 0 || height < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if !kind.has_buffer_in(&self.framebuffer) {
            return Err(GL_INVALID_OPERATION);
        }
        // In feedback and selection modes the copy is reported, not drawn.
        if !self.pixel_rectangle(GL_COPY_PIXEL_TOKEN) || !self.state.current.raster.valid || width == 0 || height == 0 {
            return Ok(());
        }
        self.flush()?;
        // Only the part of the source inside the framebuffer makes
        // fragments: columns i0..i1 and rows j0..j1 of the rectangle.
        let inside = |origin: i32, size: i32, limit: i32| {
            let lo = (-(origin as i64)).clamp(0, size as i64) as usize;
            let hi = (limit as i64 - origin as i64).clamp(0, size as i64) as usize;
            lo..hi.max(lo)
        };
        let (cols, rows) = (inside(x, width, self.framebuffer.width), inside(y, height, self.framebuffer.height));
        let w = cols.len();
        let mut groups = Vec::new();
        groups.try_reserve_exact(w * rows.len()).map_err(|_| GL_OUT_OF_MEMORY)?;
        for j in rows.clone() {
            for i in cols.clone() {
                groups.push(self.read_transferred(kind, x as i64 + i as i64, y as i64 + j as i64));
            }
        }
        let (i0, j0) = (cols.start, rows.start);
        self.draw_groups(cols, rows, kind, |i, j| groups[(j - j0) * w + (i - i0)]);
        Ok(())
    }
}
