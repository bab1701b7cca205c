//! `glClear` (GL 1.5 §4.2.3): fills the selected buffers within the scissor
//! box, honouring the colour mask, depth mask and stencil write mask (the
//! accumulation buffer has no mask). With no
//! mask in the way a fill is a row copy of one encoded pixel (memset speed).

use super::Framebuffer;

/// The pixel rectangle `[x0, x1) × [y0, y1)` that a clear or draw may touch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl PixelRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    pub fn intersect(&self, o: &PixelRect) -> PixelRect {
        PixelRect { x0: self.x0.max(o.x0), y0: self.y0.max(o.y0), x1: self.x1.min(o.x1), y1: self.y1.min(o.y1) }
    }

    /// A rectangle given as origin and size, with the far edge saturated.
    pub fn from_origin_size(x: i32, y: i32, w: i32, h: i32) -> PixelRect {
        PixelRect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }
    }
}

/// What to clear and how.
#[derive(Clone, Copy, Debug)]
pub struct ClearRequest {
    pub rect: PixelRect,
    pub color: Option<([f64; 4], [bool; 4])>,
    pub depth: Option<f64>,
    pub stencil: Option<(u8, u8)>,
    pub accum: Option<[f32; 4]>,
}

impl Framebuffer {
    pub fn clear(&mut self, req: &ClearRequest) {
        let r = req.rect.intersect(&PixelRect { x0: 0, y0: 0, x1: self.width, y1: self.height });
        if r.is_empty() {
            return;
        }
        let (x0, x1) = (r.x0 as usize, r.x1 as usize);
        if let (Some((rgba, mask)), Some(cb)) = (req.color, self.color.as_mut()) {
            let channels = if cb.layout.has_alpha { 4 } else { 3 };
            if mask[..channels].iter().all(|&m| m) {
                if (r.x1 - r.x0, r.y1 - r.y0) == (self.width, self.height) {
                    cb.prefault();
                }
                let px = cb.encode(rgba);
                let bpp = px.len();
                for y in r.y0..r.y1 {
                    let row = &mut cb.row_mut(y)[x0 * bpp..x1 * bpp];
                    if bpp == 4 {
                        let v = u32::from_ne_bytes([px[0], px[1], px[2], px[3]]);
                        for p in row.chunks_exact_mut(4) {
                            p.copy_from_slice(&v.to_ne_bytes());
                        }
                    } else {
                        for p in row.chunks_exact_mut(bpp) {
                            p.copy_from_slice(&px);
                        }
                    }
                }
            } else if mask.iter().any(|&m| m) {
                for y in r.y0..r.y1 {
                    for x in r.x0..r.x1 {
                        cb.write(x, y, rgba, mask);
                    }
                }
            }
        }
        if let (Some(z), Some(db)) = (req.depth, self.depth.as_mut()) {
            let v = db.to_fixed(z);
            for y in r.y0..r.y1 {
                db.row_mut(y)[x0..x1].fill(v);
            }
        }
        if let (Some(value), Some(ab)) = (req.accum, self.accum.as_mut()) {
            ab.clear(r, value);
        }
        if let (Some((value, write_mask)), Some(sb)) = (req.stencil, self.stencil.as_mut()) {
            for y in r.y0..r.y1 {
                for s in &mut sb.row_mut(y)[x0..x1] {
                    *s = (*s & !write_mask) | (value & write_mask);
                }
            }
        }
    }
}

impl crate::context::Context {
    /// `glClear(mask)`: `GL_INVALID_VALUE` for bits other than the four
    /// buffer bits; a bit whose buffer the context lacks clears nothing.
    /// In `GL_SELECT` and `GL_FEEDBACK` modes it clears nothing.
    pub fn clear(&mut self, mask: crate::ffi::types::GLbitfield) -> crate::state::GlResult {
        use crate::ffi::enums::*;
        let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !all != 0 {
            return Err(GL_INVALID_VALUE);
        }
        // Selection and feedback write no pixels (§5.2–5.3; Mesa clears
        // nothing in those modes either).
        if self.state.select.mode != GL_RENDER {
            return Ok(());
        }
        self.validate();
        let pf = &self.state.per_fragment;
        let req = ClearRequest {
            rect: self.derived.draw_rect,
            color: (mask & GL_COLOR_BUFFER_BIT != 0 && pf.draw_buffer != GL_NONE)
                .then(|| (pf.clear_color.map(|v| v as f64), pf.color_mask)),
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && pf.depth_mask).then_some(pf.clear_depth),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0)
                .then_some(((pf.clear_stencil & 0xFF) as u8, pf.stencil.write_mask as u8)),
            accum: (mask & GL_ACCUM_BUFFER_BIT != 0).then_some(pf.clear_accum),
        };
        self.framebuffer.clear(&req);
        Ok(())
    }
}
